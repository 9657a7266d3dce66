#include "kiesel/io/results/output_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <string>
#include <thread>
#include <utility>

#include "kiesel/core/error.hpp"

namespace kiesel::io {

namespace {

// The pid the holder wrote into the lock file; "" while it has not written it yet (it locks first,
// then writes: a few tries cover that gap).
std::string holder_pid(int fd) {
    for (int attempt = 0; attempt < 20; ++attempt) {
        char buf[32] = {};
        const ssize_t n = ::pread(fd, buf, sizeof buf - 1, 0);
        std::string pid(buf, n > 0 ? static_cast<std::size_t>(n) : 0);
        while (!pid.empty() && (pid.back() == '\n' || pid.back() == ' ')) pid.pop_back();
        if (!pid.empty()) return pid;
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return {};
}

}  // namespace

OutputLock::OutputLock(const std::string& target, const std::string& shown) : path_(lock_path(target)) {
    // The holder removes the lock file before it unlocks; a process that opened the old file just
    // before that then holds a lock on a file no longer at the path, which the inode check catches.
    for (int attempt = 0; attempt < 100; ++attempt) {
        // O_NOFOLLOW: a symlink planted at the lock's name is not followed (runs as root are common).
        const int fd = ::open(path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW, 0644);
        if (fd < 0)
            throw InputError(shown, 0, "",
                             "cannot create the lock file " + path_ + ": " + std::strerror(errno) +
                                 " (a results file is written with a lock file next to it)");
        if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
            const int err = errno;
            if (err == ENOLCK || err == ENOSYS || err == EOPNOTSUPP) {
                // A file system without locks (some network mounts): write unguarded rather than
                // not at all, as before there were locks.
                fd_ = fd;
                return;
            }
            const std::string pid = err == EWOULDBLOCK ? holder_pid(fd) : "";
            ::close(fd);
            if (err == EWOULDBLOCK)
                throw InputError(shown, 0, "",
                                 "this output is being written by another kiesel run" +
                                     (pid.empty() ? std::string() : " (pid " + pid + ")") +
                                     "; wait for it to finish, or choose another output with -o");
            throw InputError(shown, 0, "", "cannot lock " + path_ + ": " + std::strerror(err));
        }
        struct stat held {
        }, at_path{};
        if (::fstat(fd, &held) == 0 && ::lstat(path_.c_str(), &at_path) == 0 && held.st_dev == at_path.st_dev &&
            held.st_ino == at_path.st_ino) {
            const std::string pid = std::to_string(::getpid()) + "\n";
            if (::ftruncate(fd, 0) != 0 || ::pwrite(fd, pid.data(), pid.size(), 0) < 0) {
                // The lock holds without the pid; a second writer is still refused.
            }
            fd_ = fd;
            return;
        }
        ::close(fd);  // the file we locked was removed (and maybe re-created) meanwhile: again
    }
    throw InputError(shown, 0, "", "cannot lock " + path_ + ": it keeps being replaced");
}

OutputLock::OutputLock(OutputLock&& o) noexcept : fd_(std::exchange(o.fd_, -1)), path_(std::move(o.path_)) {}

OutputLock& OutputLock::operator=(OutputLock&& o) noexcept {
    if (this != &o) {
        release();
        fd_ = std::exchange(o.fd_, -1);
        path_ = std::move(o.path_);
    }
    return *this;
}

OutputLock::~OutputLock() { release(); }

void OutputLock::release() noexcept {
    if (fd_ < 0) return;
    ::unlink(path_.c_str());
    ::close(fd_);  // releases the flock
    fd_ = -1;
}

}  // namespace kiesel::io
