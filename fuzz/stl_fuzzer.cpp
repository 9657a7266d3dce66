// libFuzzer target: io::read_stl on arbitrary bytes (ASCII or binary STL). Every rejection must be
// an InputError; anything else escaping, a crash, a leak or undefined behaviour is a bug.
#include <cstddef>
#include <cstdint>

#include "fuzz_util.hpp"
#include "kiesel/core/error.hpp"
#include "kiesel/io/scene/stl_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string path = kiesel::fuzz::write_scratch(data, size, ".stl");
    // The scale is part of the input too (the last byte picks one), so that overflow after
    // scaling and degenerate triangles after scaling are reached.
    static constexpr double kScales[] = {1.0, 1e-3, 1e30, 1e-30};
    const double scale = size > 0 ? kScales[data[size - 1] % 4] : 1.0;
    try {
        const auto mesh = kiesel::io::read_stl(path, scale);
        // The reader promises a non-empty welded mesh with valid indices.
        if (mesh.triangles.empty()) __builtin_trap();
        for (const auto& t : mesh.triangles)
            for (auto i : t)
                if (i >= mesh.vertices.size()) __builtin_trap();
    } catch (const kiesel::InputError&) {
        // Rejected with a located message: fine.
    }
    return 0;
}
