#pragma once
// Private to kiesel_io (pulls in hdf5.h): what identifies a results file of the
// current format, and how its strings are stored and read. Shared by the
// writer, the reader and the checker so that the three cannot drift apart.
//
// Strings are fixed-length (format 2). Format 1 stored variable-length strings,
// which live in HDF5's global heap: the global heap has no checksum, and HDF5
// 1.10.8 reads a damaged one out of bounds or loops forever
// (fuzz/hdf5_issues/README.md). A reader that never reads a variable-length
// string never reaches that code, so a damaged file gives an error instead.
#include <hdf5.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "kiesel/core/limits.hpp"
#include "kiesel/io/results/hdf5_util.hpp"

namespace kiesel::io::detail {

inline constexpr const char* kResultsFormat = "kiesel-results";
inline constexpr std::int64_t kResultsFormatVersion = 2;

// The most bytes one string attribute or dataset (all its strings together)
// may hold, written or read: a damaged type size or extent must give an error,
// not a huge allocation. Only the scene text can come near it (the scene reader
// refuses larger scene files, core/limits.hpp).
inline constexpr std::size_t kMaxStringBytes = kMaxStoredTextBytes;

// Fixed-length, nul-padded UTF-8 string type of `size` bytes; at least 1, as
// HDF5 has no zero-sized type ("" is stored as one nul byte).
Handle fixed_string_type(std::size_t size);

// Why `n` strings of file type `type` are not read ("" when they may be): not
// a string, variable-length (see above), or over kMaxStringBytes.
std::string string_type_problem(hid_t type, hssize_t n);

// Reads `n` strings of the fixed-length file type `type`, which
// string_type_problem accepted, through `read(mem_type, buffer)` (an H5Aread
// or H5Dread). Returns false when that read fails.
template <class Read>
bool read_fixed_strings(hid_t type, hssize_t n, Read read, std::vector<std::string>& out) {
    out.clear();
    if (n <= 0) return true;
    const std::size_t size = H5Tget_size(type);
    // The file's own type (cset and padding included) as the memory type: HDF5
    // converts between no two string character sets, and a copy needs no conversion.
    Handle mem = type_handle(H5Tcopy(type));
    std::vector<char> buf(size * static_cast<std::size_t>(n), '\0');
    if (!mem.valid() || read(mem.get(), buf.data()) < 0) return false;
    out.reserve(static_cast<std::size_t>(n));
    for (std::size_t i = 0; i < static_cast<std::size_t>(n); ++i) {
        const char* p = buf.data() + i * size;
        std::size_t len = 0;
        while (len < size && p[len] != '\0') ++len;
        out.emplace_back(p, len);
    }
    return true;
}

// What a file's root attributes `format` and `format_version` say.
struct FormatCheck {
    enum class Verdict {
        Current,     // a results file of kResultsFormatVersion
        NotCurrent,  // not a results file, or one of another format version
        Unreadable,  // the attributes are there but cannot be read (damaged file)
    };
    Verdict verdict = Verdict::Current;
    std::string field;  // the attribute at fault: "format" or "format_version"
    std::string why;
};

FormatCheck check_format(hid_t file);

}  // namespace kiesel::io::detail
