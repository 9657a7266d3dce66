#pragma once
// numpy arrays over C++ memory without copying: views whose `base` is the Python object that owns
// the memory (a Frame, a Results file), so the memory lives as long as any view of it, and
// arrays that take over a std::vector through a capsule. Views are read-only: they show what a
// file or a run holds.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <type_traits>
#include <vector>

#include "kiesel/core/quat.hpp"
#include "kiesel/core/vec3.hpp"

namespace kiesel::python {

namespace py = pybind11;

static_assert(sizeof(Vec3) == 3 * sizeof(double) && std::is_standard_layout_v<Vec3>, "Vec3 must be 3 doubles");
static_assert(sizeof(Quat) == 4 * sizeof(double) && std::is_standard_layout_v<Quat>, "Quat must be 4 doubles");

inline py::array read_only(py::array a) {
    a.attr("setflags")(py::arg("write") = false);
    return a;
}

// A read-only view of `count` rows of `T` starting at `data`, row stride `stride` bytes, each row
// `columns` values (0: a 1-D array), kept alive by `base`; writable only for the caller's own copies.
template <class T>
py::array strided_view(const void* data, std::size_t count, std::size_t stride, std::size_t columns, py::handle base,
                       bool writable = false) {
    std::vector<py::ssize_t> shape{static_cast<py::ssize_t>(count)};
    std::vector<py::ssize_t> strides{static_cast<py::ssize_t>(stride)};
    if (columns > 0) {
        shape.push_back(static_cast<py::ssize_t>(columns));
        strides.push_back(static_cast<py::ssize_t>(sizeof(T)));
    }
    // An empty vector may have no storage: numpy then makes its own (empty) array.
    static const T kNothing{};
    const void* ptr = count == 0 ? &kNothing : data;
    py::array a(py::dtype::of<T>(), shape, strides, ptr, base);
    return writable ? a : read_only(a);
}

template <class T>
py::array view(const std::vector<T>& v, py::handle base, bool writable = false) {
    return strided_view<T>(v.data(), v.size(), sizeof(T), 0, base, writable);
}

// Rows of 3 (Vec3) or 4 (Quat, w x y z) doubles.
inline py::array view(const std::vector<Vec3>& v, py::handle base, bool writable = false) {
    return strided_view<double>(v.data(), v.size(), sizeof(Vec3), 3, base, writable);
}
inline py::array view(const std::vector<Quat>& v, py::handle base, bool writable = false) {
    return strided_view<double>(v.data(), v.size(), sizeof(Quat), 4, base, writable);
}

// 0/1 bytes as numpy booleans (the same byte layout), so that they index arrays as masks.
inline py::array bool_view(const std::uint8_t* data, std::size_t count, std::size_t stride, py::handle base) {
    static const std::uint8_t kNothing = 0;
    return read_only(py::array(py::dtype("bool"), {static_cast<py::ssize_t>(count)}, {static_cast<py::ssize_t>(stride)},
                               count == 0 ? &kNothing : data, base));
}

// A member of an array of structs (the walls' states, the bonds' states) as a strided view: `M` is
// the member's type (double, Vec3 or Quat), `offset` its place in the struct.
template <class S, class M>
py::array member_view(const std::vector<S>& v, M S::*member, py::handle base) {
    const S* first = v.empty() ? nullptr : v.data();
    const auto* ptr = first ? reinterpret_cast<const char*>(&(first->*member)) : nullptr;
    if constexpr (std::is_same_v<M, Vec3>)
        return strided_view<double>(ptr, v.size(), sizeof(S), 3, base);
    else if constexpr (std::is_same_v<M, Quat>)
        return strided_view<double>(ptr, v.size(), sizeof(S), 4, base);
    else
        return strided_view<M>(ptr, v.size(), sizeof(S), 0, base);
}

// Takes over a vector (no copy of its elements): the array's memory is the vector's, freed with it.
// Read-only, or writable for arrays that are the caller's own copies (a Scene's columns).
template <class T>
py::array take(std::vector<T>&& v, bool writable = false) {
    auto* owned = new std::vector<T>(std::move(v));
    py::capsule owner(owned, [](void* p) { delete static_cast<std::vector<T>*>(p); });
    return view(*owned, owner, writable);
}

}  // namespace kiesel::python
