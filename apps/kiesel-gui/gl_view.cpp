#include "gl_view.hpp"

#include <QMouseEvent>
#include <QPainter>
#include <QWheelEvent>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <tuple>

namespace kiesel::gui {

namespace {

// The impostor quad covers the sphere's silhouette: on the plane through the centre, normal to
// the view axis, the silhouette is an ellipse of semi-axes r d / sqrt(d^2 - r^2) across and that
// over cos(theta) along the radial direction (theta: the centre's angle off the axis); the square
// takes the larger, 2 % wider. The quad is then moved along the rays to the sphere's front plane
// (z_centre + r), so its depth is never behind the sphere's surface: the shader declares that the
// depth it writes only grows (conservative depth), which lets the rasteriser reject fragments of
// hidden spheres before shading them. The fragment shader finds the sphere along each pixel's
// ray, relative to the centre, so that the small offsets keep float precision when the eye is far
// away, and writes the hit's depth.
const char* kSphereVertex = R"(#version 330 core
layout(location = 0) in vec2 corner;
layout(location = 1) in vec4 center_radius;
layout(location = 2) in vec4 color;
uniform mat4 view;
uniform mat4 proj;
flat out vec3 v_center;
flat out float v_radius;
flat out vec3 v_color;
out vec2 v_offset;
void main() {
    vec3 c = (view * vec4(center_radius.xyz, 1.0)).xyz;
    float r = center_radius.w;
    float d2 = dot(c, c);
    float cos_theta = max(-c.z * inversesqrt(d2), 0.2);
    float s = 1.02 * r * sqrt(d2 / max(d2 - r * r, 1e-6 * d2)) / cos_theta;
    v_center = c;
    v_radius = r;
    v_color = color.rgb;
    v_offset = corner * s;
    vec3 p = c + vec3(v_offset, 0.0);
    float k = c.z + r < 0.0 ? (c.z + r) / c.z : 1.0;  // to the front plane, unless the eye is inside
    gl_Position = proj * vec4(p * k, 1.0);
}
)";

const char* kSphereFragment = R"(#version 330 core
#extension GL_ARB_conservative_depth : enable
#ifdef GL_ARB_conservative_depth
layout(depth_greater) out float gl_FragDepth;
#endif
flat in vec3 v_center;
flat in float v_radius;
flat in vec3 v_color;
in vec2 v_offset;
uniform mat4 proj;
out vec4 frag;
void main() {
    vec3 q = vec3(v_offset, 0.0);              // on this pixel's ray, relative to the centre: small and exact
    vec3 dir = normalize(v_center + q);
    vec3 m = q - dot(q, dir) * dir;            // centre to the ray's closest point
    float h2 = v_radius * v_radius - dot(m, m);
    if (h2 < 0.0) discard;
    vec3 rel = m - sqrt(h2) * dir;             // the front hit, relative to the centre
    vec3 n = rel / v_radius;
    float light = max(dot(n, -dir), 0.0);      // a headlight: the centre facing the eye shows the colour itself
    frag = vec4(v_color * (0.25 + 0.75 * light), 1.0);
    vec4 clip = proj * vec4(v_center + rel, 1.0);
    gl_FragDepth = 0.5 * clip.z / clip.w + 0.5;
}
)";

const char* kMeshVertex = R"(#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
uniform mat4 view;
uniform mat4 proj;
out vec3 v_world;
out vec3 v_normal;
out vec3 v_eye;
void main() {
    vec4 e = view * vec4(position, 1.0);
    v_world = position;
    v_normal = mat3(view) * normal;
    v_eye = e.xyz;
    gl_Position = proj * e;
}
)";

const char* kMeshFragment = R"(#version 330 core
in vec3 v_world;
in vec3 v_normal;
in vec3 v_eye;
uniform vec4 color;
uniform vec4 cut;  // normal, offset; w > 1e30 = no cut
uniform int cut_on;
out vec4 frag;
void main() {
    if (cut_on != 0 && dot(cut.xyz, v_world) > cut.w) discard;
    float light = abs(dot(normalize(v_normal), normalize(v_eye)));  // two-sided
    frag = vec4(color.rgb * (0.35 + 0.65 * light), color.a);
}
)";

const char* kLineVertex = R"(#version 330 core
layout(location = 0) in vec3 position;
uniform mat4 view;
uniform mat4 proj;
void main() { gl_Position = proj * view * vec4(position, 1.0); }
)";

const char* kLineFragment = R"(#version 330 core
uniform vec4 color;
out vec4 frag;
void main() { frag = color; }
)";

}  // namespace

GlView::GlView(QWidget* parent) : QOpenGLWidget(parent) {
    setMinimumSize(320, 240);
    setFocusPolicy(Qt::StrongFocus);
    settle_timer_ = new QTimer(this);
    settle_timer_->setSingleShot(true);
    settle_timer_->setInterval(250);
    connect(settle_timer_, &QTimer::timeout, this, [this] { set_interacting(false); });
}

GlView::~GlView() {
    if (!sphere_program_) return;
    makeCurrent();
    const unsigned buffers[] = {quad_vbo_, instance_vbo_,     color_vbo_,    mesh_vbo_,
                                line_vbo_, lod_instance_vbo_, lod_color_vbo_};
    glDeleteBuffers(7, buffers);
    const unsigned arrays[] = {sphere_vao_, mesh_vao_, line_vao_, lod_vao_};
    glDeleteVertexArrays(4, arrays);
    glDeleteProgram(sphere_program_);
    glDeleteProgram(mesh_program_);
    glDeleteProgram(line_program_);
    doneCurrent();
}

void GlView::set_data(std::shared_ptr<const DrawData> data) {
    data_ = std::move(data);
    dirty_ = true;
    update();
}

void GlView::set_standard_view(StandardView v) {
    camera_.set_view(v);
    update();
}

void GlView::fit(const Vec3& lo, const Vec3& hi) {
    camera_.fit(lo, hi);
    update();
}

void GlView::set_wall_alpha(float a) {
    wall_alpha_ = a;
    update();
}

void GlView::set_lod_budget(std::size_t budget) {
    lod_budget_ = budget;
    lod_budget_set_ = true;
    dirty_ = true;
    update();
}

void GlView::set_interacting(bool on) {
    if (on == interacting_) return;
    interacting_ = on;
    update();
}

void GlView::moved() {
    set_interacting(true);
    settle_timer_->start();  // restarted by every move: full detail once the mouse rests
}

namespace {

unsigned compile(QOpenGLFunctions_3_3_Core& gl, const char* vs, const char* fs) {
    auto stage = [&](GLenum type, const char* src) {
        const unsigned s = gl.glCreateShader(type);
        gl.glShaderSource(s, 1, &src, nullptr);
        gl.glCompileShader(s);
        int ok = 0;
        gl.glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
        if (!ok) {
            char log[2048];
            gl.glGetShaderInfoLog(s, sizeof log, nullptr, log);
            throw std::runtime_error(std::string("shader: ") + log);
        }
        return s;
    };
    const unsigned v = stage(GL_VERTEX_SHADER, vs), f = stage(GL_FRAGMENT_SHADER, fs);
    const unsigned p = gl.glCreateProgram();
    gl.glAttachShader(p, v);
    gl.glAttachShader(p, f);
    gl.glLinkProgram(p);
    gl.glDeleteShader(v);
    gl.glDeleteShader(f);
    int ok = 0;
    gl.glGetProgramiv(p, GL_LINK_STATUS, &ok);
    if (!ok) {
        char log[2048];
        gl.glGetProgramInfoLog(p, sizeof log, nullptr, log);
        throw std::runtime_error(std::string("shader link: ") + log);
    }
    return p;
}

}  // namespace

void GlView::initializeGL() {
    if (!initializeOpenGLFunctions()) throw std::runtime_error("OpenGL 3.3 core profile is not available");
    gl_description_ = QString("%1, %2")
                          .arg(reinterpret_cast<const char*>(glGetString(GL_VERSION)))
                          .arg(reinterpret_cast<const char*>(glGetString(GL_RENDERER)));
    const QString renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    if (!lod_budget_set_ && !renderer.contains("llvmpipe") && !renderer.contains("softpipe"))
        lod_budget_ = kGpuLodBudget;
    sphere_program_ = compile(*this, kSphereVertex, kSphereFragment);
    mesh_program_ = compile(*this, kMeshVertex, kMeshFragment);
    line_program_ = compile(*this, kLineVertex, kLineFragment);

    unsigned buffers[7];
    glGenBuffers(7, buffers);
    quad_vbo_ = buffers[0], instance_vbo_ = buffers[1], color_vbo_ = buffers[2], mesh_vbo_ = buffers[3],
    line_vbo_ = buffers[4], lod_instance_vbo_ = buffers[5], lod_color_vbo_ = buffers[6];
    unsigned arrays[4];
    glGenVertexArrays(4, arrays);
    sphere_vao_ = arrays[0], mesh_vao_ = arrays[1], line_vao_ = arrays[2], lod_vao_ = arrays[3];

    const float quad[] = {-1, -1, 1, -1, -1, 1, 1, 1};  // a triangle strip
    glBindBuffer(GL_ARRAY_BUFFER, quad_vbo_);
    glBufferData(GL_ARRAY_BUFFER, sizeof quad, quad, GL_STATIC_DRAW);
    // All spheres, and the subset of the level of detail: the same quad, their own instances.
    for (const auto& [vao, centers, colors] : {std::tuple{sphere_vao_, instance_vbo_, color_vbo_},
                                               std::tuple{lod_vao_, lod_instance_vbo_, lod_color_vbo_}}) {
        glBindVertexArray(vao);
        glBindBuffer(GL_ARRAY_BUFFER, quad_vbo_);
        glEnableVertexAttribArray(0);
        glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, nullptr);
        glBindBuffer(GL_ARRAY_BUFFER, centers);
        glEnableVertexAttribArray(1);
        glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, 0, nullptr);
        glVertexAttribDivisor(1, 1);
        glBindBuffer(GL_ARRAY_BUFFER, colors);
        glEnableVertexAttribArray(2);
        glVertexAttribPointer(2, 4, GL_UNSIGNED_BYTE, GL_TRUE, 0, nullptr);
        glVertexAttribDivisor(2, 1);
    }

    glBindVertexArray(mesh_vao_);
    glBindBuffer(GL_ARRAY_BUFFER, mesh_vbo_);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), reinterpret_cast<void*>(3 * sizeof(float)));

    glBindVertexArray(line_vao_);
    glBindBuffer(GL_ARRAY_BUFFER, line_vbo_);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
    glBindVertexArray(0);
    dirty_ = true;
}

void GlView::upload() {
    dirty_ = false;
    instance_count_ = mesh_vertices_ = bond_vertices_ = box_vertices_ = periodic_vertices_ = volume_vertices_ =
        lod_count_ = 0;
    if (!data_) return;
    const DrawData& d = *data_;
    glBindBuffer(GL_ARRAY_BUFFER, instance_vbo_);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(d.particles.center_radius.size() * sizeof(float)),
                 d.particles.center_radius.data(), GL_DYNAMIC_DRAW);
    glBindBuffer(GL_ARRAY_BUFFER, color_vbo_);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(d.particles.rgba.size() * 4), d.particles.rgba.data(), GL_DYNAMIC_DRAW);
    instance_count_ = d.particles.size();
    if (lod_budget_ > 0 && instance_count_ > lod_budget_) {
        const Instances few = thin_instances(d.particles, lod_budget_);
        glBindBuffer(GL_ARRAY_BUFFER, lod_instance_vbo_);
        glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(few.center_radius.size() * sizeof(float)), few.center_radius.data(),
                     GL_DYNAMIC_DRAW);
        glBindBuffer(GL_ARRAY_BUFFER, lod_color_vbo_);
        glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(few.rgba.size() * 4), few.rgba.data(), GL_DYNAMIC_DRAW);
        lod_count_ = few.size();
    }
    glBindBuffer(GL_ARRAY_BUFFER, mesh_vbo_);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(d.walls.vertices.size() * sizeof(float)), d.walls.vertices.data(),
                 GL_DYNAMIC_DRAW);
    mesh_vertices_ = d.walls.vertices.size() / 6;
    // All lines in one buffer: bonds, box, its periodic edges, volumes.
    std::vector<float> lines = d.bonds;
    for (const std::vector<float>* more : {&d.box, &d.box_periodic, &d.volumes})
        lines.insert(lines.end(), more->begin(), more->end());
    glBindBuffer(GL_ARRAY_BUFFER, line_vbo_);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(lines.size() * sizeof(float)), lines.data(), GL_DYNAMIC_DRAW);
    bond_vertices_ = d.bonds.size() / 3;
    box_vertices_ = d.box.size() / 3;
    periodic_vertices_ = d.box_periodic.size() / 3;
    volume_vertices_ = d.volumes.size() / 3;
}

void GlView::resizeGL(int, int) {}

void GlView::paintGL() {
    const auto start = std::chrono::steady_clock::now();
    if (dirty_) upload();
    const qreal dpr = devicePixelRatioF();
    const int w = int(width() * dpr), h = int(height() * dpr);
    glViewport(0, 0, w, h);
    glClearColor(0.96f, 0.96f, 0.96f, 1.0f);
    glClearDepth(1.0);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
    glDisable(GL_CULL_FACE);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    const Mat4 view = camera_.view_matrix();
    const Mat4 proj = camera_.projection_matrix(double(w) / std::max(h, 1));
    auto matrices = [&](unsigned program) {
        glUseProgram(program);
        glUniformMatrix4fv(glGetUniformLocation(program, "view"), 1, GL_FALSE, view.data());
        glUniformMatrix4fv(glGetUniformLocation(program, "proj"), 1, GL_FALSE, proj.data());
    };

    drawn_instances_ = 0;
    if (instance_count_ > 0) {
        matrices(sphere_program_);
        const bool few = interacting_ && lod_count_ > 0;
        drawn_instances_ = few ? lod_count_ : instance_count_;
        glBindVertexArray(few ? lod_vao_ : sphere_vao_);
        glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, GLsizei(drawn_instances_));
    }
    if (bond_vertices_ + box_vertices_ + periodic_vertices_ + volume_vertices_ > 0) {
        matrices(line_program_);
        glBindVertexArray(line_vao_);
        const int color = glGetUniformLocation(line_program_, "color");
        GLint first = 0;
        // Bonds brown, the box's open edges dark grey, its periodic edges blue, volumes green.
        const std::tuple<std::size_t, float, float, float> groups[] = {{bond_vertices_, 0.55f, 0.25f, 0.1f},
                                                                       {box_vertices_, 0.2f, 0.2f, 0.2f},
                                                                       {periodic_vertices_, 0.1f, 0.3f, 0.9f},
                                                                       {volume_vertices_, 0.1f, 0.6f, 0.25f}};
        for (const auto& [count, r, g, b] : groups) {
            glUniform4f(color, r, g, b, 1.0f);
            if (count) glDrawArrays(GL_LINES, first, GLsizei(count));
            first += GLint(count);
        }
    }
    if (mesh_vertices_ > 0) {
        // Transparent walls last, without writing depth, so that particles behind them show.
        matrices(mesh_program_);
        glEnable(GL_BLEND);
        // The colour blends; the framebuffer's alpha stays 1, so that exported images and the
        // window's compositing show the walls as drawn.
        glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
        glDepthMask(GL_FALSE);
        glUniform4f(glGetUniformLocation(mesh_program_, "color"), 0.45f, 0.55f, 0.7f, wall_alpha_);
        const CutPlane& cut = data_->cut;
        glUniform4f(glGetUniformLocation(mesh_program_, "cut"), float(cut.normal.x), float(cut.normal.y),
                    float(cut.normal.z), float(cut.offset));
        glUniform1i(glGetUniformLocation(mesh_program_, "cut_on"), cut.enabled ? 1 : 0);
        glBindVertexArray(mesh_vao_);
        const std::vector<Rgb>& by_wall = data_->wall_colors;
        const std::vector<std::size_t>& first = data_->walls.first_vertex;
        if (by_wall.empty()) {
            glDrawArrays(GL_TRIANGLES, 0, GLsizei(mesh_vertices_));
        } else {
            // One draw per wall, each in its colour.
            for (std::size_t w = 0; w + 1 < first.size() && w < by_wall.size(); ++w) {
                glUniform4f(glGetUniformLocation(mesh_program_, "color"), by_wall[w].r / 255.0f, by_wall[w].g / 255.0f,
                            by_wall[w].b / 255.0f, wall_alpha_);
                glDrawArrays(GL_TRIANGLES, GLint(first[w]), GLsizei(first[w + 1] - first[w]));
            }
        }
        glDepthMask(GL_TRUE);
        glDisable(GL_BLEND);
    }
    glBindVertexArray(0);
    glUseProgram(0);
    if (finish_each_frame_) glFinish();
    last_paint_ms_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    paint_legend();
}

void GlView::paint_legend() {
    if (!data_ || (data_->legend_title.isEmpty() && data_->wall_legend_title.isEmpty())) return;
    QPainter p(this);
    p.setRenderHint(QPainter::TextAntialiasing);
    QFont f = p.font();
    f.setPointSize(9);
    p.setFont(f);
    // A vertical bar, high at the top as the numbers read, its labels right of it: the particles'
    // at the right of the view, the walls' at the left.
    const int bar_w = 18, bar_h = std::min(220, height() - 60), y = 30;
    auto bar = [&](const ColorMap& map, const QString& title, int x, bool title_right) {
        for (int k = 0; k < bar_h; ++k) {
            const Rgb c = ColorMap::at(1.0 - double(k) / (bar_h - 1));
            p.fillRect(x, y + k, bar_w, 1, QColor(c.r, c.g, c.b));
        }
        p.setPen(Qt::black);
        p.drawRect(x - 1, y - 1, bar_w + 1, bar_h + 1);
        for (const ColorMap::Tick& t : map.ticks()) {
            const int ty = y + int(std::lround((1.0 - t.fraction) * (bar_h - 1)));
            p.drawLine(x + bar_w, ty, x + bar_w + 4, ty);
            p.drawText(x + bar_w + 7, ty + 4, QString::fromStdString(t.label));
        }
        if (title_right)
            p.drawText(QRect(x - 120, 4, bar_w + 190, 20), Qt::AlignRight | Qt::AlignVCenter, title);
        else
            p.drawText(QRect(x, 4, bar_w + 190, 20), Qt::AlignLeft | Qt::AlignVCenter, title);
    };
    if (!data_->legend_title.isEmpty()) bar(data_->colors, data_->legend_title, width() - bar_w - 70, true);
    if (!data_->wall_legend_title.isEmpty()) bar(data_->wall_map, data_->wall_legend_title, 12, false);
}

void GlView::mousePressEvent(QMouseEvent* e) {
    press_pos_ = last_pos_ = e->position().toPoint();
    dragged_ = false;
}

void GlView::mouseMoveEvent(QMouseEvent* e) {
    const QPoint pos = e->position().toPoint();
    const QPoint d = pos - last_pos_;
    last_pos_ = pos;
    if ((pos - press_pos_).manhattanLength() > 3) dragged_ = true;
    if (e->buttons() & Qt::LeftButton && !(e->modifiers() & Qt::ShiftModifier))
        camera_.orbit(d.x(), d.y());
    else if (e->buttons() & (Qt::RightButton | Qt::MiddleButton | Qt::LeftButton))
        camera_.pan(d.x(), d.y(), height());
    if (e->buttons() != Qt::NoButton && dragged_) moved();
    update();
}

void GlView::mouseReleaseEvent(QMouseEvent* e) {
    if (dragged_) {
        settle_timer_->stop();
        set_interacting(false);  // the full detail where the camera stopped
    }
    if (dragged_ || e->button() != Qt::LeftButton || !data_) return;
    const QPointF pos = e->position();
    const Ray ray = camera_.ray_through(pos.x(), pos.y(), width(), height());
    emit picked(pick(ray, data_->particles, data_->walls, data_->cut));
}

void GlView::wheelEvent(QWheelEvent* e) {
    camera_.zoom(std::pow(0.999, e->angleDelta().y()));
    moved();
    update();
}

}  // namespace kiesel::gui
