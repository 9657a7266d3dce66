// Frame: one saved state (kiesel/core/frame.hpp) as numpy arrays that view the C++ vectors. The
// Python object owns the C++ Frame (a shared_ptr holder); every array's base is that object, so an
// array keeps its frame alive and reading an array copies nothing.
#include <pybind11/stl.h>

#include <string>

#include "bindings.hpp"
#include "kiesel/core/frame.hpp"
#include "numpy_views.hpp"

namespace kiesel::python {

namespace {

template <class T>
py::object view_or_none(const std::vector<T>& v, py::handle base) {
    if (v.empty()) return py::none();
    return view(v, base);
}

// Pairs of ids stored flat (2 per contact) as a (contacts, 2) array.
py::array id_pairs(const std::vector<std::uint32_t>& ids, py::handle base) {
    return strided_view<std::uint32_t>(ids.data(), ids.size() / 2, 2 * sizeof(std::uint32_t), 2, base);
}

}  // namespace

void bind_frame(py::module_& m) {
    py::class_<ContactHistory>(m, "ContactHistory",
                               "The contact history of a frame (for restarts): pair contacts (particle ids i < j) "
                               "and wall contacts (particle id, triangle id), each with its tangential state.")
        .def_readonly("valid", &ContactHistory::valid, "False: the file holds no history for this frame")
        .def_readonly("skin_factor", &ContactHistory::skin_factor)
        .def_property_readonly("pair_count", &ContactHistory::pair_count)
        .def_property_readonly("wall_count", &ContactHistory::wall_count)
        .def_property_readonly(
            "pair_ids", [](py::object self) { return id_pairs(self.cast<const ContactHistory&>().pair_ids, self); })
        .def_property_readonly(
            "wall_ids", [](py::object self) { return id_pairs(self.cast<const ContactHistory&>().wall_ids, self); })
        .def_property_readonly(
            "pair_tangential",
            [](py::object self) { return view(self.cast<const ContactHistory&>().pair_tangential, self); })
        .def_property_readonly(
            "wall_tangential",
            [](py::object self) { return view(self.cast<const ContactHistory&>().wall_tangential, self); })
        .def_property_readonly(
            "pair_aux", [](py::object self) { return view_or_none(self.cast<const ContactHistory&>().pair_aux, self); })
        .def_property_readonly(
            "wall_aux", [](py::object self) { return view_or_none(self.cast<const ContactHistory&>().wall_aux, self); })
        .def_property_readonly(
            "pair_rolling",
            [](py::object self) { return view_or_none(self.cast<const ContactHistory&>().pair_rolling, self); })
        .def_property_readonly("wall_rolling", [](py::object self) {
            return view_or_none(self.cast<const ContactHistory&>().wall_rolling, self);
        });

    // The arrays of a Frame, by name: (name, getter, doc).
    auto frame = py::class_<Frame, std::shared_ptr<Frame>>(
        m, "Frame",
        "One saved state of a run. Arrays are read-only numpy views of the frame's own memory (no copy), "
        "indexed by particle id; rows of 3 are x, y, z and orientations are w, x, y, z.");
    frame.def_readonly("time", &Frame::time, "s")
        .def_readonly("step", &Frame::step)
        .def_readonly("contacts_pp", &Frame::contacts_pp)
        .def_readonly("contacts_pw", &Frame::contacts_pw)
        .def_property_readonly("particle_count", [](const Frame& f) { return f.position.size(); })
        .def_property_readonly("wall_count", [](const Frame& f) { return f.walls.size(); })
        .def_property_readonly("bond_count", [](const Frame& f) { return f.bond_state.size(); })
        .def_property_readonly("broken_bond_count", &Frame::broken_bond_count);

    using Vec3s = std::vector<Vec3> Frame::*;
    const std::pair<const char*, Vec3s> vectors[] = {
        {"positions", &Frame::position},
        {"velocities", &Frame::velocity},
        {"angular_velocities", &Frame::angular_velocity},
        {"forces", &Frame::force},
        {"torques", &Frame::torque},
        {"bond_forces", &Frame::bond_force},
    };
    for (const auto& [name, member] : vectors)
        frame.def_property_readonly(
            name, [member = member](py::object self) { return view(self.cast<const Frame&>().*member, self); });
    frame
        .def_property_readonly("orientations",
                               [](py::object self) { return view(self.cast<const Frame&>().orientation, self); })
        .def_property_readonly("active",
                               [](py::object self) {
                                   const Frame& f = self.cast<const Frame&>();
                                   return bool_view(f.active.data(), f.active.size(), 1, self);
                               })
        .def_property_readonly(
            "temperatures", [](py::object self) { return view_or_none(self.cast<const Frame&>().temperature, self); },
            "K per particle; None when the run has no thermal model")
        .def_property_readonly(
            "displacements", [](py::object self) { return view_or_none(self.cast<const Frame&>().displacement, self); },
            "m per particle, the motion with the periodic wraps left out; None without periodic faces")
        .def_property_readonly("bond_strains",
                               [](py::object self) { return view(self.cast<const Frame&>().bond_strain, self); })
        .def_property_readonly("bond_broken",
                               [](py::object self) {
                                   const auto& b = self.cast<const Frame&>().bond_state;
                                   return bool_view(b.empty() ? nullptr : &b.front().broken, b.size(),
                                                    sizeof(BondState), self);
                               })
        .def_property_readonly(
            "history", [](const Frame& f) -> const ContactHistory& { return f.history; },
            py::return_value_policy::reference_internal);

    // Members of the walls' and bonds' states as strided views (no copy).
    frame
        .def_property_readonly(
            "wall_offsets",
            [](py::object self) { return member_view(self.cast<const Frame&>().walls, &WallState::offset, self); })
        .def_property_readonly(
            "wall_rotations",
            [](py::object self) { return member_view(self.cast<const Frame&>().walls, &WallState::rotation, self); })
        .def_property_readonly(
            "wall_velocities",
            [](py::object self) { return member_view(self.cast<const Frame&>().walls, &WallState::velocity, self); })
        .def_property_readonly("wall_angular_velocities",
                               [](py::object self) {
                                   return member_view(self.cast<const Frame&>().walls, &WallState::angular_velocity,
                                                      self);
                               })
        .def_property_readonly(
            "wall_forces",
            [](py::object self) { return member_view(self.cast<const Frame&>().walls, &WallState::force, self); })
        .def_property_readonly(
            "wall_torques",
            [](py::object self) { return member_view(self.cast<const Frame&>().walls, &WallState::torque, self); })
        .def_property_readonly("wall_motion_intervals",
                               [](py::object self) {
                                   return member_view(self.cast<const Frame&>().walls, &WallState::motion_interval,
                                                      self);
                               })
        .def_property_readonly("bond_torsion_moments",
                               [](py::object self) {
                                   return member_view(self.cast<const Frame&>().bond_state, &BondState::torsion_moment,
                                                      self);
                               })
        .def_property_readonly("bond_bending_moments",
                               [](py::object self) {
                                   return member_view(self.cast<const Frame&>().bond_state, &BondState::bending_moment,
                                                      self);
                               })
        .def_property_readonly("bond_tangential_displacements",
                               [](py::object self) {
                                   return member_view(self.cast<const Frame&>().bond_state,
                                                      &BondState::tangential_displacement, self);
                               })
        .def_property_readonly(
            "bond_axes",
            [](py::object self) { return member_view(self.cast<const Frame&>().bond_state, &BondState::axis, self); })
        .def("__repr__", [](const Frame& f) {
            return "<kiesel.Frame t=" + py::repr(py::float_(f.time)).cast<std::string>() + " s, step " +
                   std::to_string(f.step) + ", " + std::to_string(f.position.size()) + " particles>";
        });
}

}  // namespace kiesel::python
