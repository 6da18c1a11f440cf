#include "common/output_folder.h"

#include "common/errors.h"
#include "common/file_output.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <string>
#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

namespace forkbench {

namespace fs = std::filesystem;

namespace {
/// What the holder wrote into the lock file ("pid 1234, forkbench calibrate"), for the message.
std::string readHolder(int fd) {
    char text[256];
    const ssize_t n = ::pread(fd, text, sizeof text - 1, 0);
    std::string holder(text, n > 0 ? static_cast<std::size_t>(n) : 0);
    while (!holder.empty() && (holder.back() == '\n' || holder.back() == '\r')) holder.pop_back();
    return holder.empty() ? "another process" : holder;
}

void removeEntry(const fs::path& p) {
    std::error_code ec;
    fs::remove_all(p, ec);
    if (ec) throw InputError(p.string() + ": cannot remove the earlier result (" + ec.message() + ")");
}
}  // namespace

OutputFolderLock::OutputFolderLock(const std::string& folder, const std::string& command) {
    makeDirectories(folder);
    const std::string path = (fs::path(folder) / kOutputLockFile).string();
    fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0) throw InputError(path + ": cannot open the output folder's lock file (" + std::strerror(errno) + ")");
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
        const int error = errno;
        const std::string holder = error == EWOULDBLOCK ? readHolder(fd_) : "";
        ::close(fd_);
        fd_ = -1;
        if (error != EWOULDBLOCK)
            throw InputError(path + ": cannot lock the output folder (" + std::strerror(error) + ")");
        throw InputError("--out " + folder + ": the folder is in use by " + holder +
                         " (it holds " + path + "); wait until it has finished or choose another --out");
    }
    // Who holds it, for the message a second command prints; not needed for the locking.
    const std::string holder = "pid " + std::to_string(::getpid()) + ", forkbench " + command + "\n";
    if (::ftruncate(fd_, 0) == 0) {
        const ssize_t written = ::pwrite(fd_, holder.data(), holder.size(), 0);
        (void)written;
    }
}

OutputFolderLock::~OutputFolderLock() {
    // Closing the descriptor releases the lock; the file stays (removing it would race with
    // a process that has just opened it and is about to lock it).
    if (fd_ >= 0) ::close(fd_);
}

void removeEarlierResults(const std::string& folder, const std::vector<std::string>& names) {
    for (const std::string& name : names) removeEntry(fs::path(folder) / name);
}

void removeEarlierResultsWithExtension(const std::string& folder, const std::string& extension) {
    std::error_code ec;
    if (!fs::is_directory(folder, ec)) return;
    for (const auto& entry : fs::directory_iterator(folder, ec))
        if (entry.is_regular_file() && entry.path().extension() == extension) removeEntry(entry.path());
}

}  // namespace forkbench
