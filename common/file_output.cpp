#include "common/file_output.h"

#include "common/errors.h"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fcntl.h>
#include <unistd.h>

namespace forkbench {

void makeDirectories(const std::string& path) {
    if (path.empty()) return;
    std::error_code ec;
    std::filesystem::create_directories(path, ec);
    if (ec) throw InputError(path + ": cannot create folder (" + ec.message() + ")");
}

namespace {
void writeAll(int fd, const std::string& content, const std::string& path) {
    std::size_t done = 0;
    while (done < content.size()) {
        const ssize_t n = ::write(fd, content.data() + done, content.size() - done);
        if (n < 0) {
            if (errno == EINTR) continue;
            const std::string why = std::strerror(errno);
            ::close(fd);
            throw InputError(path + ": write failed (" + why + ")");
        }
        done += static_cast<std::size_t>(n);
    }
}
}  // namespace

void writeFileAtomically(const std::string& path, const std::string& content) {
    const std::filesystem::path target(path);
    if (target.has_parent_path()) makeDirectories(target.parent_path().string());
    const std::string tmp = path + ".tmp";
    const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd < 0) throw InputError(tmp + ": cannot open for writing (" + std::strerror(errno) + ")");
    writeAll(fd, content, tmp);
    ::close(fd);
    replaceFileDurably(tmp, path);
}

void replaceFileDurably(const std::string& tmpPath, const std::string& path) {
    const int fd = ::open(tmpPath.c_str(), O_RDONLY);
    if (fd >= 0) {
        ::fsync(fd);
        ::close(fd);
    }
    if (std::rename(tmpPath.c_str(), path.c_str()) != 0)
        throw InputError(path + ": cannot rename from " + tmpPath + " (" + std::strerror(errno) + ")");
}

void writeJsonFile(const std::string& path, const nlohmann::json& value) {
    writeFileAtomically(path, value.dump(2) + "\n");
}

void appendLineDurably(const std::string& path, const std::string& line) {
    const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    if (fd < 0) throw InputError(path + ": cannot open for appending (" + std::strerror(errno) + ")");
    std::string whole = line;
    if (whole.empty() || whole.back() != '\n') whole += '\n';
    writeAll(fd, whole, path);
    ::fsync(fd);
    ::close(fd);
}


}  // namespace forkbench
