#include "common/bundled_data.h"

#include <filesystem>
#include <system_error>

namespace fs = std::filesystem;

namespace forkbench {

std::string installedDataRoot() {
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    if (ec || exe.empty()) return "";
    // FORKBENCH_DATA_FROM_BINDIR is the install's datadir/forkbench relative to its bindir
    // ("../share/forkbench" with the GNU defaults); see cmake/install.cmake.
    const fs::path root = (exe.parent_path() / FORKBENCH_DATA_FROM_BINDIR).lexically_normal();
    return fs::is_directory(root / "data", ec) ? root.string() : "";
}

std::string resolveBundledPath(const std::string& path, const std::string& dataRoot) {
    std::error_code ec;
    const fs::path given(path);
    if (path.empty() || given.is_absolute() || fs::exists(given, ec) || dataRoot.empty()) return path;
    const fs::path installed = fs::path(dataRoot) / given;
    return fs::exists(installed, ec) ? installed.string() : path;
}

std::string resolveBundledPath(const std::string& path) {
    return resolveBundledPath(path, installedDataRoot());
}

}  // namespace forkbench
