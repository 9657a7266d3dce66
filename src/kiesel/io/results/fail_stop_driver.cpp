#include "kiesel/io/results/fail_stop_driver.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <mutex>

namespace kiesel::io::detail {

namespace {

// As sec2: the largest offset an off_t holds.
constexpr haddr_t kMaxAddr = (static_cast<haddr_t>(1) << (8 * sizeof(off_t) - 1)) - 1;

struct DriverInfo {
    FailStopStatus* status;
};

struct File {
    H5FD_t pub;  // first: HDF5 sees a File* as its H5FD_t*
    int fd = -1;
    haddr_t eoa = 0;
    haddr_t eof = 0;
    dev_t device = 0;
    ino_t inode = 0;
    FailStopStatus* status = nullptr;
    int error = 0;  // the first failure's errno: from then on nothing is written
};

File* as_file(H5FD_t* f) { return reinterpret_cast<File*>(f); }
const File* as_file(const H5FD_t* f) { return reinterpret_cast<const File*>(f); }

void push(const char* function, hid_t minor, const char* what, int err) {
    H5Epush2(H5E_DEFAULT, __FILE__, function, __LINE__, H5E_ERR_CLS, H5E_VFL, minor, "%s: %s (errno %d)", what,
             std::strerror(err), err);
}

// The first failure stops all writing to the file; the writer reads the reason from its status.
herr_t failed(File* f, const char* function, hid_t minor, const char* what, int err) {
    if (f->error == 0) {
        f->error = err;
        if (f->status && f->status->error == 0) f->status->error = err;
    }
    push(function, minor, what, err);
    errno = err;
    return -1;
}

H5FD_t* open_file(const char* name, unsigned flags, hid_t fapl, haddr_t maxaddr) {
    if (!name || !*name || maxaddr == 0 || maxaddr == HADDR_UNDEF || maxaddr > kMaxAddr) return nullptr;
    int o_flags = (flags & H5F_ACC_RDWR) ? O_RDWR : O_RDONLY;
    if (flags & H5F_ACC_TRUNC) o_flags |= O_TRUNC;
    if (flags & H5F_ACC_CREAT) o_flags |= O_CREAT;
    if (flags & H5F_ACC_EXCL) o_flags |= O_EXCL;
    const int fd = ::open(name, o_flags | O_CLOEXEC, 0666);
    if (fd < 0) {
        const int err = errno;
        push("fail_stop_open", H5E_CANTOPENFILE, "unable to open file", err);
        errno = err;  // the writer names the operating system's reason
        return nullptr;
    }
    struct stat st {};
    if (::fstat(fd, &st) != 0) {
        const int err = errno;
        ::close(fd);
        push("fail_stop_open", H5E_BADFILE, "unable to fstat file", err);
        errno = err;
        return nullptr;
    }
    auto* f = new File{};
    f->fd = fd;
    f->eof = static_cast<haddr_t>(st.st_size);
    f->device = st.st_dev;
    f->inode = st.st_ino;
    if (const auto* info = static_cast<const DriverInfo*>(H5Pget_driver_info(fapl))) f->status = info->status;
    return &f->pub;
}

herr_t close_file(H5FD_t* file) {
    File* f = as_file(file);
    const int rc = ::close(f->fd);
    delete f;
    return rc == 0 ? 0 : -1;
}

int compare(const H5FD_t* a, const H5FD_t* b) {
    const File *fa = as_file(a), *fb = as_file(b);
    if (fa->device != fb->device) return fa->device < fb->device ? -1 : 1;
    if (fa->inode != fb->inode) return fa->inode < fb->inode ? -1 : 1;
    return 0;
}

herr_t query(const H5FD_t*, unsigned long* flags) {
    // sec2's features, without POSIX_COMPAT_HANDLE (the handle is not a file descriptor).
    if (flags)
        *flags = H5FD_FEAT_AGGREGATE_METADATA | H5FD_FEAT_ACCUMULATE_METADATA | H5FD_FEAT_DATA_SIEVE |
                 H5FD_FEAT_AGGREGATE_SMALLDATA | H5FD_FEAT_SUPPORTS_SWMR_IO;
    return 0;
}

haddr_t get_eoa(const H5FD_t* file, H5FD_mem_t) { return as_file(file)->eoa; }

herr_t set_eoa(H5FD_t* file, H5FD_mem_t, haddr_t addr) {
    as_file(file)->eoa = addr;
    return 0;
}

haddr_t get_eof(const H5FD_t* file, H5FD_mem_t) { return as_file(file)->eof; }

herr_t get_handle(H5FD_t* file, hid_t, void** handle) {
    if (!handle) return -1;
    *handle = &as_file(file)->fd;
    return 0;
}

herr_t read(H5FD_t* file, H5FD_mem_t, hid_t, haddr_t addr, size_t size, void* buffer) {
    File* f = as_file(file);
    if (addr == HADDR_UNDEF || addr > kMaxAddr || size > kMaxAddr - addr) {
        push("fail_stop_read", H5E_OVERFLOW, "address out of range", EINVAL);
        return -1;
    }
    auto* out = static_cast<unsigned char*>(buffer);
    while (size > 0) {
        const ssize_t n = ::pread(f->fd, out, size, static_cast<off_t>(addr));
        if (n < 0) {
            if (errno == EINTR) continue;
            push("fail_stop_read", H5E_READERROR, "file read failed", errno);
            return -1;
        }
        if (n == 0) {  // past the end of the file: zeros, as sec2
            std::memset(out, 0, size);
            break;
        }
        out += n;
        addr += static_cast<haddr_t>(n);
        size -= static_cast<size_t>(n);
    }
    return 0;
}

herr_t write(H5FD_t* file, H5FD_mem_t, hid_t, haddr_t addr, size_t size, const void* buffer) {
    File* f = as_file(file);
    if (f->error != 0) return 0;  // stopped: the file stays as it was at the first failure
    if (addr == HADDR_UNDEF || addr > kMaxAddr || size > kMaxAddr - addr) {
        push("fail_stop_write", H5E_OVERFLOW, "address out of range", EINVAL);
        return -1;
    }
    const auto* in = static_cast<const unsigned char*>(buffer);
    haddr_t at = addr;
    size_t left = size;
    while (left > 0) {
        const ssize_t n = ::pwrite(f->fd, in, left, static_cast<off_t>(at));
        if (n < 0) {
            if (errno == EINTR) continue;
            return failed(f, "fail_stop_write", H5E_WRITEERROR, "file write failed", errno);
        }
        if (n == 0) return failed(f, "fail_stop_write", H5E_WRITEERROR, "file write failed", EIO);
        in += n;
        at += static_cast<haddr_t>(n);
        left -= static_cast<size_t>(n);
    }
    f->eof = std::max(f->eof, addr + size);
    return 0;
}

herr_t truncate(H5FD_t* file, hid_t, hbool_t) {
    File* f = as_file(file);
    if (f->error != 0 || f->eoa == f->eof) return 0;
    if (::ftruncate(f->fd, static_cast<off_t>(f->eoa)) != 0)
        return failed(f, "fail_stop_truncate", H5E_SEEKERROR, "unable to extend file properly", errno);
    f->eof = f->eoa;
    return 0;
}

// HDF5's own file locking (released when the file enters SWMR write mode); file systems without
// flock are tolerated, as sec2 does when told to ignore disabled locks.
herr_t lock(H5FD_t* file, hbool_t rw) {
    if (::flock(as_file(file)->fd, (rw ? LOCK_EX : LOCK_SH) | LOCK_NB) == 0 || errno == ENOSYS) return 0;
    push("fail_stop_lock", H5E_CANTLOCKFILE, "unable to lock file", errno);
    return -1;
}

herr_t unlock(H5FD_t* file) {
    if (::flock(as_file(file)->fd, LOCK_UN) == 0 || errno == ENOSYS) return 0;
    push("fail_stop_unlock", H5E_CANTUNLOCKFILE, "unable to unlock file", errno);
    return -1;
}

H5FD_class_t make_class() {
    H5FD_class_t c{};
    c.name = "kiesel_fail_stop";
    c.maxaddr = kMaxAddr;
    c.fc_degree = H5F_CLOSE_WEAK;
    c.fapl_size = sizeof(DriverInfo);  // copied and freed by HDF5 (memcpy)
    c.open = open_file;
    c.close = close_file;
    c.cmp = compare;
    c.query = query;
    c.get_eoa = get_eoa;
    c.set_eoa = set_eoa;
    c.get_eof = get_eof;
    c.get_handle = get_handle;
    c.read = read;
    c.write = write;
    c.truncate = truncate;
    c.lock = lock;
    c.unlock = unlock;
    const H5FD_mem_t map[] = H5FD_FLMAP_DICHOTOMY;
    std::copy(std::begin(map), std::end(map), std::begin(c.fl_map));
    return c;
}

const H5FD_class_t kClass = make_class();

// Registered on first use, again if the library was closed and reopened meanwhile.
hid_t driver_id() {
    static std::mutex mutex;
    static hid_t id = H5I_INVALID_HID;
    std::lock_guard<std::mutex> guard(mutex);
    if (id < 0 || H5Iis_valid(id) <= 0) id = H5FDregister(&kClass);
    return id;
}

}  // namespace

herr_t set_fail_stop_driver(hid_t fapl, FailStopStatus* status) {
    const hid_t id = driver_id();
    if (id < 0) return -1;
    const DriverInfo info{status};
    return H5Pset_driver(fapl, id, &info);
}

}  // namespace kiesel::io::detail
