#pragma once
// The 3D view: a QOpenGLWidget (OpenGL 3.3 core) that draws what view_data.hpp packs. Particles
// are instanced sphere impostors (one quad per particle, the sphere found per fragment by a ray
// test that also writes the true depth), walls transparent triangle meshes, bonds and the domain
// box lines; the legend is painted over it with QPainter, so grabFramebuffer() (image export and
// the tests) holds all of it.
#include <QOpenGLFunctions_3_3_Core>
#include <QOpenGLWidget>
#include <QString>
#include <QTimer>
#include <memory>
#include <optional>

#include "camera.hpp"
#include "color_map.hpp"
#include "view_data.hpp"

namespace kiesel::gui {

// Everything one image shows, replaced as a whole when the frame or the colouring changes.
struct DrawData {
    Instances particles;
    WallMesh walls;
    std::vector<float> bonds;         // line ends, 3 floats each
    std::vector<float> box;           // the domain's edges between open faces
    std::vector<float> box_periodic;  // the edges of its periodic faces, dashed (scene_lines.hpp)
    std::vector<float> volumes;       // the named volumes' wireframes
    ColorMap colors;
    QString legend_title;  // "" = no legend
    CutPlane cut;
    // Walls coloured by a value (their force): one colour per wall, with a second legend at the
    // left; empty = all walls in the one plain colour.
    std::vector<Rgb> wall_colors;
    ColorMap wall_map;
    QString wall_legend_title;
};

class GlView : public QOpenGLWidget, protected QOpenGLFunctions_3_3_Core {
    Q_OBJECT
public:
    explicit GlView(QWidget* parent = nullptr);
    ~GlView() override;

    void set_data(std::shared_ptr<const DrawData> data);
    const DrawData* data() const { return data_.get(); }
    Camera& camera() { return camera_; }
    void set_standard_view(StandardView v);
    void fit(const Vec3& lo, const Vec3& hi);
    void set_wall_alpha(float a);

    // The GL context's version and renderer ("4.5 (Core Profile) Mesa 22.3.6, llvmpipe ..."), once
    // initialised; for the about box and the tests.
    QString gl_description() const { return gl_description_; }
    // Milliseconds the last paintGL took up to glFinish (the render time of a frame).
    double last_paint_ms() const { return last_paint_ms_; }
    void set_finish_each_frame(bool on) { finish_each_frame_ = on; }

    // Level of detail: while the camera moves (a drag, the wheel) at most about `budget` spheres
    // are drawn (thin_instances), all of them again 250 ms after the last move and on release.
    // 0 = always all. Unless set, the budget is kDefaultLodBudget on a software renderer
    // (llvmpipe, softpipe) and kGpuLodBudget on a GPU's driver, where millions draw at
    // interactive rates. set_interacting holds the moving state on or off (benchmark, tests).
    void set_lod_budget(std::size_t budget);
    void set_interacting(bool on);
    bool interacting() const { return interacting_; }
    std::size_t drawn_instances() const { return drawn_instances_; }  // in the last paint
    static constexpr std::size_t kDefaultLodBudget = 100000;
    static constexpr std::size_t kGpuLodBudget = 5000000;
    std::size_t lod_budget() const { return lod_budget_; }

signals:
    void picked(std::optional<kiesel::gui::Pick> pick);  // a click (press and release in place)

protected:
    void initializeGL() override;
    void resizeGL(int w, int h) override;
    void paintGL() override;
    void mousePressEvent(QMouseEvent* e) override;
    void mouseMoveEvent(QMouseEvent* e) override;
    void mouseReleaseEvent(QMouseEvent* e) override;
    void wheelEvent(QWheelEvent* e) override;

private:
    void upload();
    void paint_legend();
    void moved();  // a camera move by the mouse: the level of detail until it settles

    Camera camera_;
    std::shared_ptr<const DrawData> data_;
    bool dirty_ = true;
    float wall_alpha_ = 0.35f;
    QString gl_description_;
    double last_paint_ms_ = 0;
    bool finish_each_frame_ = false;

    unsigned sphere_program_ = 0, mesh_program_ = 0, line_program_ = 0;
    unsigned quad_vbo_ = 0, instance_vbo_ = 0, color_vbo_ = 0, sphere_vao_ = 0;
    unsigned mesh_vbo_ = 0, mesh_vao_ = 0, line_vbo_ = 0, line_vao_ = 0;
    unsigned lod_instance_vbo_ = 0, lod_color_vbo_ = 0, lod_vao_ = 0;
    std::size_t instance_count_ = 0, mesh_vertices_ = 0, bond_vertices_ = 0, box_vertices_ = 0;
    std::size_t periodic_vertices_ = 0, volume_vertices_ = 0, lod_count_ = 0, drawn_instances_ = 0;
    std::size_t lod_budget_ = kDefaultLodBudget;
    bool lod_budget_set_ = false;
    bool interacting_ = false;
    QTimer* settle_timer_ = nullptr;

    QPoint press_pos_, last_pos_;
    bool dragged_ = false;
};

}  // namespace kiesel::gui
