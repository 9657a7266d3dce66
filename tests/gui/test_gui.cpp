// kiesel-gui's tests (docs/gui.md), one executable run by CTest under `xvfb-run -a` with Mesa's
// software OpenGL: the view's logic without a window (camera, colour map and legend, packing,
// picking), the rendered image checked by its pixels (a sphere of a known colour where the camera
// puts it, the nearer of two in front, the legend's colours), the window scripted as a user would
// (open a file, move the slider, change the colouring, click a particle, follow a file that is
// still being written) and runs started from the Simulator panel: stopped, refused with the
// scene's file, line and field, and completed with the bits of a CLI run.
#include <gtest/gtest.h>

#include <QApplication>
#include <QImage>
#include <QTest>
#include <cmath>
#include <fstream>

#include "camera.hpp"
#include "color_map.hpp"
#include "gl_view.hpp"
#include "gui/gui_test_util.hpp"
#include "kiesel/io/results/frame_interpolation.hpp"
#include "kiesel/io/results/results_reader.hpp"
#include "kiesel/io/results/results_writer.hpp"
#include "kiesel/io/scene/scene_reader.hpp"
#include "main_window.hpp"
#include "support/cli.hpp"
#include "support/temp_dir.hpp"
#include "surface_format.hpp"
#include "view_data.hpp"

namespace {

using namespace kiesel;
using namespace kiesel::gui;
using kiesel::testing::wait_for;
namespace fs = std::filesystem;

// --- the logic, without a window ---------------------------------------------------------------

TEST(GuiCamera, TheTargetIsInTheMiddleAndARayThroughAPixelMeetsWhatProjectsThere) {
    Camera cam;
    cam.fit({0, 0, 0}, {2, 1, 1});
    const Vec3 c = cam.project(cam.target(), 800, 600);
    EXPECT_NEAR(c.x, 400, 1e-9);
    EXPECT_NEAR(c.y, 300, 1e-9);
    cam.orbit(40, -25);
    const Vec3 p{1.7, 0.2, 0.9};
    const Vec3 s = cam.project(p, 800, 600);
    ASSERT_GT(s.z, 0);
    const Ray r = cam.ray_through(s.x, s.y, 800, 600);
    const Vec3 d = p - r.origin;
    const Vec3 off = d - dot(d, r.direction) * r.direction;  // p's distance from the ray
    EXPECT_LT(std::sqrt(dot(off, off)), 1e-12);
    // The top view looks down: a point above the target projects to the middle too.
    cam.set_view(StandardView::Top);
    const Vec3 above = cam.project(cam.target() + Vec3{0, 0, 0.1}, 800, 600);
    EXPECT_NEAR(above.x, 400, 0.05);
    EXPECT_NEAR(above.y, 300, 0.05);
}

TEST(GuiColorMap, LimitsGiveTheEndsOfTheMapAndTheLegendLabelsThem) {
    const ColorMap m(2, 4);
    const Rgb lo = m.color(2), hi = m.color(4), below = m.color(-7), grey = m.color(std::nan(""));
    EXPECT_EQ(lo.r, 68);
    EXPECT_EQ(lo.g, 1);
    EXPECT_EQ(lo.b, 84);
    EXPECT_EQ(hi.r, 253);
    EXPECT_EQ(hi.g, 231);
    EXPECT_EQ(hi.b, 37);
    EXPECT_EQ(below.r, lo.r);
    EXPECT_EQ(below.b, lo.b);
    EXPECT_EQ(grey.r, 128);
    EXPECT_EQ(grey.g, 128);
    const auto ticks = m.ticks();
    ASSERT_GE(ticks.size(), 3u);
    EXPECT_EQ(ticks.front().label, "2");
    EXPECT_EQ(ticks.back().label, "4");
    EXPECT_EQ(ticks[1].label, "2.5");
    EXPECT_DOUBLE_EQ(ticks[1].fraction, 0.25);
    const ColorMap small(0, 0.002);
    EXPECT_EQ(small.ticks().back().label, "0.002");
    EXPECT_EQ(small.ticks().front().label, "0");
}

TEST(GuiViewData, QuantitiesRangesAndTheInstanceBuffer) {
    Frame f;
    f.resize(3, false);
    f.position = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
    f.velocity = {{3, 4, 0}, {0, 0, -1}, {100, 0, 0}};
    f.active = {1, 1, 0};
    const StaticParticles sp{{0.1, 0.2, 0.3}, {0, 1, 0}};
    const auto speed = particle_values(Quantity::Speed, f, sp);
    EXPECT_DOUBLE_EQ(speed[0], 5);
    EXPECT_DOUBLE_EQ(particle_values(Quantity::VelocityZ, f, sp)[1], -1);
    EXPECT_TRUE(std::isnan(particle_values(Quantity::Temperature, f, sp)[0])) << "no thermal model: no values";
    const Range r = value_range(speed, f.active);  // the inactive particle's 100 m/s does not count
    EXPECT_DOUBLE_EQ(r.low, 1);
    EXPECT_DOUBLE_EQ(r.high, 5);

    const ColorMap m(r.low, r.high);
    CutPlane cut;
    Instances in = pack_instances(f, sp, speed, m, cut);
    ASSERT_EQ(in.size(), 2u);
    EXPECT_EQ(in.ids[1], 1u);
    EXPECT_EQ(in.center_radius[4], 1.0f);
    EXPECT_EQ(in.center_radius[7], 0.2f);
    EXPECT_EQ(in.rgba[0], 253u | 231u << 8 | 37u << 16 | 0xff000000u) << "particle 0 at the high limit";
    cut.enabled = true;
    cut.normal = {1, 0, 0};
    cut.offset = 0.5;  // hides x > 0.5
    in = pack_instances(f, sp, speed, m, cut);
    ASSERT_EQ(in.size(), 1u);
    EXPECT_EQ(in.ids[0], 0u);
}

TEST(GuiViewData, WallsAtTheirPoseAndPickingTheNearestThing) {
    WallSpec w;
    w.mesh.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    w.mesh.triangles = {{0u, 1u, 2u}};
    WallState s;
    s.offset = {0, 0, 2};
    s.rotation = {std::sqrt(0.5), 0, 0, std::sqrt(0.5)};  // 90 degrees about z
    const WallMesh mesh = pack_walls({w}, {s});
    ASSERT_EQ(mesh.vertices.size(), 18u);
    EXPECT_NEAR(mesh.vertices[6], 0, 1e-7);  // (1, 0, 0) turned to (0, 1, 0), lifted by 2
    EXPECT_NEAR(mesh.vertices[7], 1, 1e-7);
    EXPECT_NEAR(mesh.vertices[8], 2, 1e-7);
    EXPECT_NEAR(mesh.vertices[5], 1, 1e-7) << "normal +z";

    Frame f;
    f.resize(2, false);
    f.position = {{0.5, 0.2, 0}, {0.5, 0.2, 1}};  // beside the wall's triangle
    f.active = {1, 1};
    const StaticParticles sp{{0.1, 0.1}, {0, 0}};
    const CutPlane none;
    const Instances in = pack_instances(f, sp, {0, 0}, ColorMap{}, none);
    // Looking down from above: the upper particle first.
    auto hit = pick({{0.5, 0.2, 5}, {0, 0, -1}}, in, mesh, none);
    ASSERT_TRUE(hit);
    EXPECT_EQ(hit->kind, Pick::Kind::Particle);
    EXPECT_EQ(hit->index, 1u);
    EXPECT_NEAR(hit->distance, 3.9, 1e-7);  // the instance buffer holds floats
    // Over the wall's triangle (now x in [-1, 0], y in [0, 1] at z = 2): the wall.
    hit = pick({{-0.1, 0.5, 5}, {0, 0, -1}}, in, mesh, none);
    ASSERT_TRUE(hit);
    EXPECT_EQ(hit->kind, Pick::Kind::Wall);
    EXPECT_NEAR(hit->distance, 3, 1e-12);
    EXPECT_FALSE(pick({{3, 3, 5}, {0, 0, -1}}, in, mesh, none));
    EXPECT_EQ(box_lines({0, 0, 0}, {1, 1, 1}).size(), 12u * 6u);
}

// --- the rendered view -------------------------------------------------------------------------

// Processes events until `done` or `ms` milliseconds have passed.
bool near_color(QRgb p, const Rgb& c, int tol = 6) {
    return std::abs(qRed(p) - c.r) <= tol && std::abs(qGreen(p) - c.g) <= tol && std::abs(qBlue(p) - c.b) <= tol;
}

std::string rgb_text(QRgb p) {
    return std::to_string(qRed(p)) + "," + std::to_string(qGreen(p)) + "," + std::to_string(qBlue(p));
}

Instances spheres(const std::vector<Vec3>& centers, double r, const std::vector<Rgb>& colors) {
    Instances in;
    for (std::size_t i = 0; i < centers.size(); ++i) {
        in.center_radius.insert(in.center_radius.end(),
                                {float(centers[i].x), float(centers[i].y), float(centers[i].z), float(r)});
        in.rgba.push_back(colors[i].r | colors[i].g << 8 | colors[i].b << 16 | 0xff000000u);
        in.ids.push_back(std::uint32_t(i));
    }
    return in;
}

TEST(GuiRender, ASphereOfAKnownColourIsWhereTheCameraPutsItAndTheNearerHidesTheFarther) {
    GlView view;
    view.resize(400, 300);
    view.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&view));
    const Rgb red{220, 30, 30}, blue{30, 30, 220}, green{30, 200, 30};
    auto d = std::make_shared<DrawData>();
    // Red at the target, blue right behind it on the view axis (hidden), green to the side.
    d->particles = spheres({{0, 0, 0}, {0, 0.5, 0}, {0.6, 0, 0.3}}, 0.1, {red, blue, green});
    d->box = box_lines({-1, -1, -1}, {1, 1, 1});
    view.set_data(d);
    view.fit({-1, -1, -1}, {1, 1, 1});
    view.set_standard_view(StandardView::Front);  // looking along +y: blue is behind red
    const QImage img = view.grabFramebuffer();
    ASSERT_EQ(img.width(), 400);
    EXPECT_TRUE(view.gl_description().contains("Core") || view.gl_description().startsWith("3.3") ||
                view.gl_description().startsWith("4."))
        << view.gl_description().toStdString();
    Camera& cam = view.camera();
    const Vec3 c0 = cam.project({0, 0, 0}, 400, 300), c2 = cam.project({0.6, 0, 0.3}, 400, 300);
    const QRgb at_red = img.pixel(int(c0.x), int(c0.y)), at_green = img.pixel(int(c2.x), int(c2.y));
    EXPECT_TRUE(near_color(at_red, red)) << rgb_text(at_red) << ": the sphere's centre faces the eye, its own colour";
    EXPECT_TRUE(near_color(at_green, green, 12)) << rgb_text(at_green);
    // The sphere's edge: 1.5 radii from the centre is background, 0.8 radii is still red (darker).
    const double px_per_m = (cam.project({0.1, 0, 0}, 400, 300).x - c0.x) / 0.1;
    const QRgb outside = img.pixel(int(c0.x + 0.15 * px_per_m), int(c0.y));
    EXPECT_TRUE(near_color(outside, {245, 245, 245}, 2)) << rgb_text(outside);
    const QRgb inside = img.pixel(int(c0.x + 0.08 * px_per_m), int(c0.y));
    EXPECT_GT(qRed(inside), 2 * qBlue(inside)) << rgb_text(inside) << ": red, not the blue one behind";
    // From behind, blue is in front.
    view.set_standard_view(StandardView::Back);
    const QImage back = view.grabFramebuffer();
    const Vec3 c1 = cam.project({0, 0.5, 0}, 400, 300);
    EXPECT_TRUE(near_color(back.pixel(int(c1.x), int(c1.y)), blue)) << rgb_text(back.pixel(int(c1.x), int(c1.y)));
}

// 8 glass particles (2 x 2 x 2) dropped onto a floor: 1000 steps, a frame every 250 and the last.
constexpr const char* kDropScene = R"(simulation: {time_step: 5.0e-6, end_time: 5.0e-3, save_interval: 1.25e-3}
materials: [{name: glass, density: 2500, youngs_modulus: 5.0e7, poisson_ratio: 0.3}]
interactions:
  default: {restitution: 0.5, sliding_friction: 0.4}
particles:
  - lattice: {material: glass, radius: 1.0e-3, origin: [0, 0, 1.05e-3], spacing: 2.5e-3, count: [2, 2, 2],
              velocity: [0, 0, -0.5]}
walls:
  - {name: floor, material: glass, plane: {center: [1.25e-3, 1.25e-3, 0], normal: [0, 0, 1], size: 0.01}}
)";

// The same for 10 s (2 million steps): only ever ended by a stop.
constexpr const char* kLongScene = R"(simulation: {time_step: 5.0e-6, end_time: 10.0, save_interval: 1.0e-3}
materials: [{name: glass, density: 2500, youngs_modulus: 5.0e7, poisson_ratio: 0.3}]
particles:
  - lattice: {material: glass, radius: 1.0e-3, origin: [0, 0, 1.05e-3], spacing: 2.5e-3, count: [2, 2, 2]}
walls:
  - {name: floor, material: glass, plane: {center: [0, 0, 0], normal: [0, 0, 1], size: 0.05}}
)";

class GuiWindow : public kiesel::testing::TempDirTest {
protected:
    GuiWindow() : TempDirTest("gui") {}
    std::string write(const std::string& name, const std::string& text) const {
        std::ofstream(dir_ / name) << text;
        return path(name);
    }
    // `kiesel run` of the scene, one thread: the reference results.
    std::string cli_run(const std::string& scene, const std::string& out) const {
        const auto r = kiesel::testing::run_kiesel("run " + scene + " -o " + out + " --threads 1 --quiet", dir_);
        EXPECT_EQ(r.code, 0) << r.err;
        return path(out);
    }
    void show(MainWindow& w) const {
        w.resize(1000, 650);
        w.show();
        ASSERT_TRUE(QTest::qWaitForWindowExposed(&w));
    }
};

TEST_F(GuiWindow, OpenAFileMoveTheSliderChangeTheColouringAndClickAParticle) {
    const std::string file = cli_run(write("drop.yaml", kDropScene), "drop.h5");
    MainWindow w;
    show(w);
    EXPECT_NE(w.open_results(QString::fromStdString(path("missing.h5"))), "")
        << "a missing file is refused with the reader's message";
    ASSERT_EQ(w.open_results(QString::fromStdString(file)), "");
    const io::ResultsReader reader(file);
    ASSERT_EQ(w.frame_count(), 5u);
    EXPECT_TRUE(w.summary_text().contains("particles")) << "the `kiesel info` summary";
    EXPECT_EQ(w.current_time(), 0.0);
    w.set_slider(MainWindow::kSliderSteps);
    EXPECT_EQ(w.current_time(), reader.times().back());
    EXPECT_EQ(w.current_frame().position, reader.read_frame(4).position) << "the last frame, bit for bit";
    // Half way through a frame interval: the interpolated state.
    w.set_slider(MainWindow::kSliderSteps * 3 / 8);  // t = 1.875 ms, between frames 1 and 2
    const Frame between = io::interpolate_frame(reader, w.current_time());
    EXPECT_NEAR(w.current_time(), 1.875e-3, 1e-12);
    EXPECT_EQ(w.current_frame().position, between.position);
    w.set_interpolate(false);
    w.set_slider(MainWindow::kSliderSteps * 4 / 10);  // t = 2 ms
    EXPECT_EQ(w.current_time(), reader.times()[2]) << "without interpolation: the nearest saved frame";

    // Colour by id with fixed limits: particle 0 gets the map's low colour, 7 its high one.
    w.view()->set_standard_view(StandardView::Top);
    w.set_quantity(Quantity::Id);
    w.set_limits(0, 7);
    QImage img = w.view()->grabFramebuffer();
    const int vw = w.view()->width(), vh = w.view()->height();
    const Frame& f = w.current_frame();
    auto pixel_of = [&](std::size_t id) {
        const Vec3 p = w.view()->camera().project(f.position[id], vw, vh);
        return QPoint(int(p.x), int(p.y));
    };
    // From the top the upper layer shows.
    std::size_t top = 0;
    for (std::size_t i = 1; i < f.position.size(); ++i)
        if (f.position[i].z > f.position[top].z) top = i;
    const QRgb at_top = img.pixel(pixel_of(top));
    EXPECT_TRUE(near_color(at_top, w.colors().color(double(top)), 10)) << rgb_text(at_top) << " particle " << top;
    // The legend: the bar's top is the high colour, its bottom the low one; the limits are labelled.
    const int bar_x = vw - 18 - 70 + 9, bar_top = 30, bar_h = std::min(220, vh - 60);
    EXPECT_TRUE(near_color(img.pixel(bar_x, bar_top + 1), ColorMap::at(1), 3))
        << rgb_text(img.pixel(bar_x, bar_top + 1));
    EXPECT_TRUE(near_color(img.pixel(bar_x, bar_top + bar_h - 2), ColorMap::at(0), 3));
    EXPECT_EQ(w.colors().ticks().front().label, "0");
    EXPECT_EQ(w.colors().ticks().back().label, "7");
    int dark = 0;  // the labels' text right of the bar
    for (int y = bar_top - 6; y < bar_top + bar_h + 6; ++y)
        for (int x = bar_x + 18; x < vw; ++x) dark += qGray(img.pixel(x, y)) < 100;
    EXPECT_GT(dark, 20) << "labels are drawn";
    // Recolour by height: the same particle now has the colour of its z in the frame's range.
    w.set_quantity(Quantity::PositionZ);
    w.set_auto_limits();
    img = w.view()->grabFramebuffer();
    EXPECT_TRUE(near_color(img.pixel(pixel_of(top)), ColorMap::at(1), 10)) << "the highest particle: the top colour";

    // A click on it names it in the pick panel.
    QTest::mouseClick(w.view(), Qt::LeftButton, {}, pixel_of(top));
    EXPECT_TRUE(w.picked_text().startsWith(QString("particle %1\n").arg(top))) << w.picked_text().toStdString();
    EXPECT_TRUE(w.picked_text().contains("material: glass"));
    // The cutting plane hides the particles beyond it.
    w.set_cut(true, 2, 0.01);  // z above the lowest 1 % of the box
    EXPECT_LT(w.view()->data()->particles.size(), f.position.size());
    // Image export writes what the view shows.
    ASSERT_TRUE(w.export_image(QString::fromStdString(path("view.png"))));
    EXPECT_EQ(QImage(QString::fromStdString(path("view.png"))).size(), w.view()->grabFramebuffer().size());
}

TEST_F(GuiWindow, FollowsAFileThatIsStillBeingWritten) {
    const Scene scene = io::parse_scene(kDropScene, "drop.yaml", dir_.string());
    io::ResultsWriter writer(path("live.h5"), scene);
    Frame f;
    f.resize(scene.particles.size(), false);
    for (std::size_t i = 0; i < f.position.size(); ++i) f.position[i] = scene.particles[i].position;
    std::fill(f.active.begin(), f.active.end(), 1);
    f.walls.resize(scene.walls.size());
    writer.write_frame(f);
    MainWindow w;
    show(w);
    ASSERT_EQ(w.open_results(QString::fromStdString(path("live.h5"))), "");
    EXPECT_EQ(w.frame_count(), 1u);
    w.set_slider(MainWindow::kSliderSteps);
    f.time = 1e-3;
    f.step = 200;
    f.position[0].z += 1e-3;
    writer.write_frame(f);
    w.follow_tick();
    EXPECT_EQ(w.frame_count(), 2u);
    EXPECT_EQ(w.current_time(), 1e-3) << "at the end the view moves on to the new frame";
    EXPECT_EQ(w.current_frame().position[0].z, f.position[0].z);
}

TEST_F(GuiWindow, ARunFromTheSimulatorPanelGivesTheBitsOfACliRun) {
    const std::string scene = write("drop.yaml", kDropScene);
    const std::string cli = cli_run(scene, "cli.h5");
    MainWindow w;
    show(w);
    int shown = 0;
    QObject::connect(&w, &MainWindow::frame_shown, [&] { ++shown; });
    bool finished = false, ok = false;
    QObject::connect(&w, &MainWindow::run_finished, [&](bool o) { finished = true, ok = o; });
    w.start_run({QString::fromStdString(scene), QString::fromStdString(path("gui.h5")), "cpu", 1});
    ASSERT_TRUE(wait_for([&] { return finished; }, 60000));
    EXPECT_TRUE(ok) << w.run_error().toStdString();
    EXPECT_EQ(w.run_status(), "completed");
    EXPECT_GE(shown, 1) << "the view followed the run";
    EXPECT_EQ(w.frame_count(), 5u) << "the run's file is opened at the end";
    const io::ResultsReader a(cli), b(path("gui.h5"));
    ASSERT_EQ(a.frame_count(), b.frame_count());
    for (std::size_t k = 0; k < a.frame_count(); ++k) {
        const Frame fa = a.read_frame(k), fb = b.read_frame(k);
        EXPECT_EQ(fa.step, fb.step);
        EXPECT_EQ(fa.position, fb.position) << "frame " << k;
        EXPECT_EQ(fa.velocity, fb.velocity) << "frame " << k;
        EXPECT_EQ(fa.angular_velocity, fb.angular_velocity) << "frame " << k;
        EXPECT_EQ(fa.force, fb.force) << "frame " << k;
        EXPECT_EQ(fa.torque, fb.torque) << "frame " << k;
        EXPECT_EQ(fa.history.pair_ids, fb.history.pair_ids) << "frame " << k;
        EXPECT_EQ(fa.history.pair_tangential, fb.history.pair_tangential) << "frame " << k;
        EXPECT_EQ(fa.history.wall_tangential, fb.history.wall_tangential) << "frame " << k;
        ASSERT_EQ(fa.walls.size(), fb.walls.size());
        for (std::size_t j = 0; j < fa.walls.size(); ++j) EXPECT_EQ(fa.walls[j].force, fb.walls[j].force);
    }
}

TEST_F(GuiWindow, StartPauseAndStopARun) {
    const std::string scene = write("long.yaml", kLongScene);
    MainWindow w;
    show(w);
    bool finished = false, ok = true;
    QObject::connect(&w, &MainWindow::run_finished, [&](bool o) { finished = true, ok = o; });
    w.start_run({QString::fromStdString(scene), QString::fromStdString(path("long.h5")), "", 1});
    EXPECT_TRUE(w.run_active());
    ASSERT_TRUE(wait_for([&] { return w.run_status() == "running"; }, 30000)) << w.run_error().toStdString();
    w.pause_run();
    QTest::qWait(100);
    w.resume_run();
    w.stop_run();
    ASSERT_TRUE(wait_for([&] { return finished; }, 30000));
    EXPECT_FALSE(ok);
    EXPECT_EQ(w.run_status(), "stopped");
    EXPECT_FALSE(w.run_active());
    EXPECT_GE(w.frame_count(), 1u) << "the stopped run's file is open";
    EXPECT_LT(w.current_time(), 10.0);
}

TEST_F(GuiWindow, ASceneErrorNamesFileLineAndFieldAsTheCliDoes) {
    std::string bad = kDropScene;
    bad.replace(bad.find("density: 2500"), 13, "density: -1");
    const std::string scene = write("bad.yaml", bad);
    MainWindow w;
    show(w);
    bool finished = false;
    QObject::connect(&w, &MainWindow::run_finished, [&](bool) { finished = true; });
    w.start_run({QString::fromStdString(scene), QString::fromStdString(path("bad.h5")), "", 1});
    ASSERT_TRUE(wait_for([&] { return finished; }, 30000));
    EXPECT_EQ(w.run_status(), "failed");
    const auto cli = kiesel::testing::run_kiesel("run bad.yaml -o cli.h5 --threads 1", dir_);
    EXPECT_EQ(cli.code, 2);
    const std::string gui = w.run_error().toStdString();
    EXPECT_TRUE(kiesel::testing::contains(gui, "bad.yaml:2:")) << gui;
    EXPECT_TRUE(kiesel::testing::contains(gui, "density")) << gui;
    // The CLI's message, word for word from the line number on (the GUI was given the scene's
    // absolute path, the CLI a relative one).
    const std::size_t from = gui.find("bad.yaml:2:");
    ASSERT_NE(from, std::string::npos);
    const std::string message = gui.substr(from, gui.find('\n', from) - from);
    EXPECT_TRUE(kiesel::testing::contains(cli.err, message)) << cli.err << "\n---\n" << gui;
}

}  // namespace

int main(int argc, char** argv) {
    ::testing::InitGoogleTest(&argc, argv);
    QSurfaceFormat::setDefaultFormat(kiesel_surface_format());
    QApplication app(argc, argv);
    return RUN_ALL_TESTS();
}
