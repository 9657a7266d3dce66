#pragma once
// Shared by the fuzz targets: a scratch file that holds the current input for the readers that take
// a path (read_stl, ResultsReader). In /dev/shm when it exists (no disk I/O per input), else in the
// temporary directory; one per process, so parallel fuzzer jobs do not collide.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

namespace kiesel::fuzz {

inline std::filesystem::path scratch_dir() {
    std::error_code ec;
    const std::filesystem::path shm = "/dev/shm";
    if (std::filesystem::is_directory(shm, ec) && ::access(shm.c_str(), W_OK) == 0) return shm;
    return std::filesystem::temp_directory_path();
}

// Removes `path` (file or directory) when the process exits normally.
inline void remove_at_exit(const std::string& path) {
    static std::string* registered = nullptr;  // one path per process is all the targets need
    if (registered) return;
    registered = new std::string(path);
    std::atexit([] {
        std::error_code ec;
        std::filesystem::remove_all(*registered, ec);
    });
}

// Writes `data` to this process's scratch file with `suffix` and returns its path.
inline std::string write_scratch(const std::uint8_t* data, std::size_t size, const char* suffix) {
    static const std::string path = [&] {
        std::string p = (scratch_dir() / ("kiesel_fuzz_" + std::to_string(::getpid()) + suffix)).string();
        remove_at_exit(p);
        return p;
    }();
    std::FILE* f = std::fopen(path.c_str(), "wb");
    if (!f) std::abort();  // the harness itself is broken: stop loudly
    if (size > 0 && std::fwrite(data, 1, size, f) != size) std::abort();
    std::fclose(f);
    return path;
}

}  // namespace kiesel::fuzz
