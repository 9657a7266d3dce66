#include "kiesel/io/export/stl_writer.hpp"

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <iterator>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>

#include <fmt/format.h>

namespace kiesel::io {

namespace {

using File = std::unique_ptr<std::FILE, int (*)(std::FILE*)>;

File open_for_writing(const std::string& path) {
    errno = 0;
    File f(std::fopen(path.c_str(), "wb"), &std::fclose);
    if (!f) throw std::runtime_error(path + ": cannot open for writing: " + std::strerror(errno));
    return f;
}

void close_checked(File f, const std::string& path) {
    const bool bad = std::ferror(f.get()) != 0;
    if (std::fclose(f.release()) != 0 || bad)
        throw std::runtime_error(path + ": write failed: " + std::strerror(errno));
}

void put_u32_le(std::string& out, std::uint32_t v) {
    for (int k = 0; k < 4; ++k) out.push_back(static_cast<char>((v >> (8 * k)) & 0xff));
}

void put_f32_le(std::string& out, real x) {
    std::uint32_t bits;
    const float f = static_cast<float>(x);
    std::memcpy(&bits, &f, 4);
    put_u32_le(out, bits);
}

}  // namespace

void write_stl_ascii(const std::string& path, const geometry::TriangleMesh& mesh, const std::string& solid_name) {
    File f = open_for_writing(path);
    fmt::memory_buffer out;
    fmt::format_to(std::back_inserter(out), "solid {}\n", solid_name);
    for (std::size_t t = 0; t < mesh.size(); ++t) {
        const Vec3 n = geometry::triangle_normal(mesh, t);
        fmt::format_to(std::back_inserter(out), "  facet normal {:.9g} {:.9g} {:.9g}\n    outer loop\n", n.x, n.y, n.z);
        for (const auto i : mesh.triangles[t]) {
            const Vec3& v = mesh.vertices[i];
            fmt::format_to(std::back_inserter(out), "      vertex {:.17g} {:.17g} {:.17g}\n", v.x, v.y, v.z);
        }
        fmt::format_to(std::back_inserter(out), "    endloop\n  endfacet\n");
    }
    fmt::format_to(std::back_inserter(out), "endsolid {}\n", solid_name);
    std::fwrite(out.data(), 1, out.size(), f.get());
    close_checked(std::move(f), path);
}

void write_stl_binary(const std::string& path, const geometry::TriangleMesh& mesh, const std::string& header) {
    if (mesh.size() > std::numeric_limits<std::uint32_t>::max())
        throw std::runtime_error(path + ": too many triangles for binary STL");
    std::string out(80, '\0');
    header.copy(out.data(), 80);
    put_u32_le(out, static_cast<std::uint32_t>(mesh.size()));
    for (std::size_t t = 0; t < mesh.size(); ++t) {
        const Vec3 n = geometry::triangle_normal(mesh, t);
        put_f32_le(out, n.x);
        put_f32_le(out, n.y);
        put_f32_le(out, n.z);
        for (const auto i : mesh.triangles[t]) {
            const Vec3& v = mesh.vertices[i];
            put_f32_le(out, v.x);
            put_f32_le(out, v.y);
            put_f32_le(out, v.z);
        }
        out.push_back('\0');  // attribute byte count
        out.push_back('\0');
    }
    File f = open_for_writing(path);
    std::fwrite(out.data(), 1, out.size(), f.get());
    close_checked(std::move(f), path);
}

}  // namespace kiesel::io
