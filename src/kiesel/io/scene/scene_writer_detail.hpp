#pragma once
// The scene writer's parts (scene_writer.cpp: the document and the small sections;
// scene_writer_sections.cpp: particles, walls, bonds, inflows, monitors): one function per top-level key,
// each writing its key and value into the emitter, or nothing when the Scene holds only its
// default. A new scene key gets one function here and one call in write_scene_yaml.
#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <string>

#include "kiesel/core/scene.hpp"

namespace kiesel::io::writer_detail {

// A number in its shortest form that reads back to the same double (fmt's "{}": Dragonbox).
inline std::string num(double v) { return fmt::format("{}", v); }

// All bits zero: -0.0 is written, since it would read back as +0.0 when left out.
inline bool plain_zero(double v) { return v == 0 && !std::signbit(v); }
inline bool plain_zero(const Vec3& v) { return plain_zero(v.x) && plain_zero(v.y) && plain_zero(v.z); }

inline void vec(YAML::Emitter& out, const Vec3& v) {
    out << YAML::Flow << YAML::BeginSeq << num(v.x) << num(v.y) << num(v.z) << YAML::EndSeq;
}
inline void key_num(YAML::Emitter& out, const char* key, double v) { out << YAML::Key << key << YAML::Value << num(v); }
inline void key_vec(YAML::Emitter& out, const char* key, const Vec3& v) {
    out << YAML::Key << key << YAML::Value;
    vec(out, v);
}
// x, -z, ... where the unit vector is one of the axes, else the vector (the readers take both).
void axis(YAML::Emitter& out, const Vec3& a);
void mesh(YAML::Emitter& out, const TriangleMesh& m);  // {vertices: [...], triangles: [...]}

// The particles and bonds that the inflows reserved: [first_reserved_particle, end) and
// [first_reserved_bond, end); the scene's size when there is no inflow.
std::size_t first_reserved_particle(const Scene& s);
std::size_t first_reserved_bond(const Scene& s);

void write_simulation(YAML::Emitter& out, const Scene& s);
void write_gravity(YAML::Emitter& out, const Scene& s);
void write_materials(YAML::Emitter& out, const Scene& s);
void write_interactions(YAML::Emitter& out, const Scene& s);
void write_models(YAML::Emitter& out, const Scene& s);
void write_contact_detection(YAML::Emitter& out, const Scene& s);
void write_domain(YAML::Emitter& out, const Scene& s);
void write_volumes(YAML::Emitter& out, const Scene& s);
void write_mixtures(YAML::Emitter& out, const Scene& s);
void write_particles(YAML::Emitter& out, const Scene& s);
void write_walls(YAML::Emitter& out, const Scene& s);
void write_bonds(YAML::Emitter& out, const Scene& s);
void write_inflows(YAML::Emitter& out, const Scene& s);
void write_monitors(YAML::Emitter& out, const Scene& s);
void write_collisions(YAML::Emitter& out, const Scene& s);

}  // namespace kiesel::io::writer_detail
