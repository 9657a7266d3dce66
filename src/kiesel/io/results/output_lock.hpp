#pragma once
// One writer per output file: the advisory lock a ResultsWriter holds on `<target>.lock` for its
// whole life, so that a second run (or `kiesel file cut/thin/merge`) writing the same output is
// refused instead of both reporting success while the second one's rename unlinks the first one's
// file (RELIABILITY-2 D5).
#include <sys/types.h>
#include <string>

namespace kiesel::io {

class OutputLock {
public:
    // Takes the lock of `target` (the resolved output path; `shown` is the name the messages use):
    // creates `<target>.lock` if needed and holds flock(LOCK_EX) on it, with this process's id
    // written in it. flock dies with its process, so a lock file left by a killed run is simply
    // taken over. Throws InputError(shown, 0, "", "... is being written by another kiesel run
    // (pid N) ...") when another process holds it, and InputError for a lock file that cannot be
    // created (with the operating system's reason). On a file system without locks (flock fails
    // with ENOLCK, ENOSYS or EOPNOTSUPP) the writer goes on unguarded.
    OutputLock(const std::string& target, const std::string& shown);
    OutputLock(const OutputLock&) = delete;
    OutputLock& operator=(const OutputLock&) = delete;
    OutputLock(OutputLock&& o) noexcept;
    OutputLock& operator=(OutputLock&& o) noexcept;
    // Removes the lock file, then releases the lock.
    ~OutputLock();

    static std::string lock_path(const std::string& target) { return target + ".lock"; }

private:
    void release() noexcept;

    int fd_ = -1;
    std::string path_;
};

}  // namespace kiesel::io
