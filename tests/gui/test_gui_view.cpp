// The View panel's extras of issue 18 (docs/gui.md): the periodic box at its strained size with
// its periodic faces dashed, the named volumes' wireframes, walls coloured by force with their
// legend, the level of detail of a moving camera and the image-series export. The logic without
// a window, then the rendered image by its pixels, as test_gui.cpp does (whose main() runs these).
#include <gtest/gtest.h>

#include <QApplication>
#include <QCheckBox>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QImage>
#include <QTest>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>

#include "gl_view.hpp"
#include "gui/gui_test_util.hpp"
#include "image_series.hpp"
#include "kiesel/io/results/results_reader.hpp"
#include "kiesel/sim/box_motion.hpp"
#include "main_window.hpp"
#include "scene_lines.hpp"
#include "support/cli.hpp"
#include "support/temp_dir.hpp"
#include "view_data.hpp"

namespace {

using namespace kiesel;
using namespace kiesel::gui;
using kiesel::testing::wait_for;

Vec3 end_point(const std::vector<float>& lines, std::size_t k) {
    return {lines[3 * k], lines[3 * k + 1], lines[3 * k + 2]};
}

TEST(GuiSceneLines, ThePeriodicBoxIsTheEnginesBoxAtTheTimeShownWithItsPeriodicEdgesDashed) {
    Domain d;
    d.enabled = true;
    d.min = {0, 0, 0};
    d.max = {0.01, 0.02, 0.03};
    d.periodic = {true, false, false};
    d.strain_rate = {50, 0, 0};
    const double t = 2e-3;  // L_x = 0.01 (1 + 0.1) about the centre 0.005
    const DomainLines lines = domain_lines(d, t);
    const PeriodicBox box = sim::box_at(d, t);
    EXPECT_EQ(lines.lo.x, box.lo.x);
    EXPECT_EQ(lines.hi.x, box.lo.x + box.length.x);
    EXPECT_NEAR(lines.lo.x, -0.0005, 1e-12);
    EXPECT_NEAR(lines.hi.x, 0.0105, 1e-12);
    EXPECT_EQ(lines.hi.z, 0.03) << "an open axis keeps its size";
    // x periodic: the 8 edges of the two x faces are dashed (12 dashes each), the 4 along x solid.
    ASSERT_EQ(lines.solid.size(), 4u * 6u);
    ASSERT_EQ(lines.periodic.size(), 8u * 12u * 6u);
    for (std::size_t k = 0; k < lines.solid.size() / 3; k += 2)
        EXPECT_NE(end_point(lines.solid, k).x, end_point(lines.solid, k + 1).x) << "solid edges run along x";
    for (std::size_t k = 0; k < lines.periodic.size() / 3; ++k) {
        const double x = end_point(lines.periodic, k).x;
        EXPECT_TRUE(x == float(lines.lo.x) || x == float(lines.hi.x)) << x;
    }
    // The dashes leave gaps: the middle of an edge is between two dashes.
    const Vec3 a = end_point(lines.periodic, 0), b = end_point(lines.periodic, 1), c = end_point(lines.periodic, 2);
    EXPECT_GT(std::sqrt(dot(c - b, c - b)), 0.9 * std::sqrt(dot(b - a, b - a)));
    // Without periodic axes: the 12 edges of the scene's box, all solid, at any time.
    d.periodic = {false, false, false};
    const DomainLines open = domain_lines(d, t);
    EXPECT_EQ(open.solid, box_lines(d.min, d.max));
    EXPECT_TRUE(open.periodic.empty());
}

TEST(GuiSceneLines, VolumeWireframesLieOnTheirSurfaces) {
    VolumeSpec cyl;
    cyl.shape = VolumeShape::cylinder;
    cyl.base = {1, 2, 3};
    cyl.axis = {0, 1, 0};
    cyl.radius = 0.5;
    cyl.height = 2;
    const std::vector<float> c = volume_lines(cyl, 32);
    ASSERT_EQ(c.size(), (2u * 32u + 4u) * 6u);  // two circles, four side lines
    for (std::size_t k = 0; k < c.size() / 3; ++k) {
        const Vec3 p = end_point(c, k);
        EXPECT_NEAR(std::hypot(p.x - 1, p.z - 3), 0.5, 1e-6) << "on the mantle";
        EXPECT_TRUE(std::abs(p.y - 2) < 1e-6 || std::abs(p.y - 4) < 1e-6) << "at an end: " << p.y;
    }
    VolumeSpec sph;
    sph.shape = VolumeShape::sphere;
    sph.center = {-1, 0, 1};
    sph.radius = 0.25;
    const std::vector<float> s = volume_lines(sph, 24);
    ASSERT_EQ(s.size(), 3u * 24u * 6u);
    for (std::size_t k = 0; k < s.size() / 3; ++k) {
        const Vec3 p = end_point(s, k) - sph.center;
        EXPECT_NEAR(std::sqrt(dot(p, p)), 0.25, 1e-6);
    }
    VolumeSpec tet;  // a closed mesh: 4 triangles, 6 edges, each drawn once
    tet.shape = VolumeShape::mesh;
    tet.mesh.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    tet.mesh.triangles = {{0u, 2u, 1u}, {0u, 1u, 3u}, {0u, 3u, 2u}, {1u, 2u, 3u}};
    EXPECT_EQ(volume_lines(tet).size(), 6u * 6u);
    VolumeSpec box;
    box.min = {0, 0, 0};
    box.max = {1, 2, 3};
    EXPECT_EQ(volume_lines(box), box_lines(box.min, box.max));
}

TEST(GuiViewData, WallForcesTheLevelOfDetailSubsetAndTheImageSeries) {
    Frame f;
    f.resize(0, false);
    f.walls.resize(2);
    f.walls[0].force = {3, 0, 4};
    const auto m = wall_force_magnitudes(f, 3);
    ASSERT_EQ(m.size(), 3u);
    EXPECT_DOUBLE_EQ(m[0], 5);
    EXPECT_DOUBLE_EQ(m[1], 0);
    EXPECT_TRUE(std::isnan(m[2])) << "no state for a third wall";
    EXPECT_DOUBLE_EQ(magnitude_range(m).low, 0);
    EXPECT_DOUBLE_EQ(magnitude_range(m).high, 5);
    EXPECT_DOUBLE_EQ(magnitude_range({0, 0}).high, 1);
    // A span below the limits' rounding (equal speeds of a symmetric packing) ends with its limits.
    EXPECT_EQ(ColorMap(5.0, 5.0 + 1e-15).ticks().size(), 2u);

    Instances all;
    for (std::uint32_t i = 0; i < 100000; ++i) {
        all.center_radius.insert(all.center_radius.end(), {float(i), 0, 0, 0.5f});
        all.rgba.push_back(i);
        all.ids.push_back(i);
    }
    const Instances few = thin_instances(all, 10000);
    EXPECT_GT(few.size(), 9500u);
    EXPECT_LT(few.size(), 10500u);
    ASSERT_EQ(few.center_radius.size(), 4 * few.size());
    for (std::size_t k = 0; k < few.size(); ++k) {
        ASSERT_EQ(few.center_radius[4 * k], float(few.ids[k])) << "each kept instance keeps its own data";
        ASSERT_EQ(few.rgba[k], few.ids[k]);
    }
    // Spread through the ids (a stride of a lattice would not be): each tenth holds about a tenth.
    std::size_t first_tenth = 0;
    for (std::uint32_t id : few.ids) first_tenth += id < 10000;
    EXPECT_NEAR(double(first_tenth), few.size() / 10.0, few.size() / 40.0);
    EXPECT_EQ(thin_instances(all, 10000).ids, few.ids) << "the same subset every frame";
    EXPECT_EQ(thin_instances(all, 200000).size(), all.size());

    const std::vector<double> times = {0, 1, 2, 3, 4, 5};
    EXPECT_EQ(series_frames(times, 1, 4, 2), (std::vector<std::size_t>{1, 3}));
    EXPECT_EQ(series_frames(times, 0.5, 2.5, 0), (std::vector<std::size_t>{1, 2}));
    EXPECT_TRUE(series_frames(times, 6, 7, 1).empty());
    EXPECT_EQ(series_file_name(7), "frame_00007.png");
    const auto args = ffmpeg_arguments("/tmp/s", 25, "/tmp/s/v.mp4");
    EXPECT_EQ(args.back(), "/tmp/s/v.mp4");
    EXPECT_NE(std::find(args.begin(), args.end(), "/tmp/s/frame_%05d.png"), args.end());
}

// --- rendered ----------------------------------------------------------------------------------

std::string rgb_text(QRgb p) {
    return std::to_string(qRed(p)) + "," + std::to_string(qGreen(p)) + "," + std::to_string(qBlue(p));
}

// Whether a pixel within `r` of (x, y) passes `test`: lines are one pixel wide, and where their
// rasterisation puts them may differ by one from the projected point.
bool any_near(const QImage& img, double x, double y, const std::function<bool(QRgb)>& test, int r = 2) {
    for (int dy = -r; dy <= r; ++dy)
        for (int dx = -r; dx <= r; ++dx) {
            const int px = int(x) + dx, py = int(y) + dy;
            if (px >= 0 && py >= 0 && px < img.width() && py < img.height() && test(img.pixel(px, py))) return true;
        }
    return false;
}

bool blue(QRgb p) { return qBlue(p) > qRed(p) + 80 && qBlue(p) > qGreen(p) + 50; }
bool green(QRgb p) { return qGreen(p) > qRed(p) + 60 && qGreen(p) > qBlue(p) + 40; }

TEST(GuiRenderLod, WhileTheCameraMovesASubsetIsDrawnAndAllOnceItRests) {
    GlView view;
    view.resize(300, 200);
    view.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&view));
    auto d = std::make_shared<DrawData>();
    for (int i = 0; i < 1000; ++i) {
        d->particles.center_radius.insert(d->particles.center_radius.end(),
                                          {float(i % 10), float(i / 10 % 10), float(i / 100), 0.4f});
        d->particles.rgba.push_back(0xff2020c0u);
        d->particles.ids.push_back(std::uint32_t(i));
    }
    view.set_lod_budget(100);
    view.set_data(d);
    view.fit({0, 0, 0}, {9, 9, 9});
    (void)view.grabFramebuffer();
    EXPECT_EQ(view.drawn_instances(), 1000u) << "at rest: all";
    view.set_interacting(true);
    (void)view.grabFramebuffer();
    EXPECT_EQ(view.drawn_instances(), thin_instances(d->particles, 100).size());
    view.set_interacting(false);
    // The wheel moves the camera: the subset, then all again once it rests (250 ms).
    QWheelEvent wheel(QPointF(150, 100), view.mapToGlobal(QPointF(150, 100)), {}, {0, 120}, Qt::NoButton, {},
                      Qt::NoScrollPhase, false);
    QCoreApplication::sendEvent(&view, &wheel);
    EXPECT_TRUE(view.interacting());
    (void)view.grabFramebuffer();
    EXPECT_LT(view.drawn_instances(), 1000u);
    ASSERT_TRUE(wait_for([&] { return !view.interacting(); }, 5000));
    (void)view.grabFramebuffer();
    EXPECT_EQ(view.drawn_instances(), 1000u);
}

// 4 particles in a box periodic along x whose x length grows at 50 1/s, with a named sphere
// volume above them: two frames, at 0 and 2 ms (L_x then 1.1 times its initial 10 mm).
constexpr const char* kPeriodicScene = R"(simulation: {time_step: 5.0e-6, end_time: 2.0e-3, save_interval: 2.0e-3}
gravity: [0, 0, 0]
materials: [{name: glass, density: 2500, youngs_modulus: 5.0e7, poisson_ratio: 0.3}]
domain: {min: [0, 0, 0], max: [0.01, 0.01, 0.01], periodic: [x], strain_rate: [50, 0, 0]}
volumes:
  - {name: probe, sphere: {center: [0.005, 0.005, 0.007], radius: 0.002}}
particles:
  - lattice: {material: glass, radius: 1.0e-3, origin: [0.0025, 0.0025, 0.002], spacing: 2.5e-3, count: [2, 2, 1]}
)";

// 4 glass particles resting on a floor, each pressed in by about its weight's Hertz overlap
// (0.2 um): the floor carries them at every saved frame.
constexpr const char* kRestScene = R"(simulation: {time_step: 5.0e-6, end_time: 5.0e-3, save_interval: 1.25e-3}
materials: [{name: glass, density: 2500, youngs_modulus: 5.0e7, poisson_ratio: 0.3}]
interactions:
  default: {restitution: 0.5, sliding_friction: 0.4}
particles:
  - lattice: {material: glass, radius: 1.0e-3, origin: [0, 0, 0.9998e-3], spacing: 2.5e-3, count: [2, 2, 1]}
walls:
  - {name: floor, material: glass, plane: {center: [1.25e-3, 1.25e-3, 0], normal: [0, 0, 1], size: 0.01}}
)";

class GuiViewExtras : public kiesel::testing::TempDirTest {
protected:
    GuiViewExtras() : TempDirTest("gui_view") {}
    std::string run(const std::string& name, const std::string& text) const {
        std::ofstream(dir_ / (name + ".yaml")) << text;
        const auto r =
            kiesel::testing::run_kiesel("run " + name + ".yaml -o " + name + ".h5 --threads 1 --quiet", dir_);
        EXPECT_EQ(r.code, 0) << r.err;
        return path(name + ".h5");
    }
    void show(MainWindow& w) const {
        w.resize(1000, 650);
        w.show();
        ASSERT_TRUE(QTest::qWaitForWindowExposed(&w));
    }
};

TEST_F(GuiViewExtras, ThePeriodicBoxStrainsWithTimeAndTheVolumeIsDrawn) {
    const std::string file = run("periodic", kPeriodicScene);
    MainWindow w;
    show(w);
    ASSERT_EQ(w.open_results(QString::fromStdString(file)), "");
    w.set_slider(MainWindow::kSliderSteps);  // t = 2 ms
    ASSERT_NEAR(w.current_time(), 2e-3, 1e-12);
    w.view()->set_standard_view(StandardView::Front);  // along +y: x to the right, z up
    const QImage img = w.view()->grabFramebuffer();
    const int vw = w.view()->width(), vh = w.view()->height();
    Camera& cam = w.view()->camera();
    // The vertical edge of the +x face nearest the eye, at the middle of its 6th dash (12 dashes
    // over 23 equal parts): blue where the strained box has it, x = 10.5 mm ...
    const double z_dash = 0.01 * 10.5 / 23, z_gap = 0.01 * 11.5 / 23;
    const Vec3 dash = cam.project({0.0105, 0, z_dash}, vw, vh);
    EXPECT_TRUE(any_near(img, dash.x, dash.y, blue)) << rgb_text(img.pixel(int(dash.x), int(dash.y)));
    // ... nothing at the initial x = 10 mm, and a gap between two dashes.
    const Vec3 initial = cam.project({0.01, 0, z_dash}, vw, vh);
    ASSERT_GT(std::abs(initial.x - dash.x), 8) << "the two places are apart in the image";
    EXPECT_FALSE(any_near(img, initial.x, initial.y, blue));
    const Vec3 gap = cam.project({0.0105, 0, z_gap}, vw, vh);
    EXPECT_FALSE(any_near(img, gap.x, gap.y, blue)) << "dashed";
    // The bottom edge along x bounds two open faces: solid grey, not blue.
    const Vec3 bottom = cam.project({0.005, 0, 0}, vw, vh);
    EXPECT_TRUE(any_near(img, bottom.x, bottom.y, [](QRgb p) { return qGray(p) < 120 && !blue(p); }));
    // The volume `probe`: its xy great circle seen edge on, through (7 mm, 5 mm, 7 mm).
    const Vec3 v = cam.project({0.007, 0.005, 0.007}, vw, vh);
    EXPECT_TRUE(any_near(img, v.x, v.y, green)) << rgb_text(img.pixel(int(v.x), int(v.y)));
    w.set_show_volumes(false);
    EXPECT_FALSE(any_near(w.view()->grabFramebuffer(), v.x, v.y, green)) << "hidden by its checkbox";
    // At t = 0 the box is the scene's: the edge at x = 10 mm.
    w.set_slider(0);
    const QImage first = w.view()->grabFramebuffer();
    const Vec3 at0 = cam.project({0.01, 0, z_dash}, vw, vh);
    EXPECT_TRUE(any_near(first, at0.x, at0.y, blue));
}

TEST_F(GuiViewExtras, AWallColouredByItsForceAndTheImageSeries) {
    const std::string file = run("rest", kRestScene);
    const io::ResultsReader reader(file);
    MainWindow w;
    show(w);
    ASSERT_EQ(w.open_results(QString::fromStdString(file)), "");
    w.set_slider(MainWindow::kSliderSteps);
    const double force = std::sqrt(dot(reader.read_frame(4).walls[0].force, reader.read_frame(4).walls[0].force));
    ASSERT_GT(force, 0) << "the floor carries the particles";
    w.view()->set_wall_alpha(1.0f);
    w.view()->set_standard_view(StandardView::Top);
    w.set_wall_force_coloring(true);
    const DrawData* d = w.view()->data();
    ASSERT_EQ(d->wall_colors.size(), 1u);
    EXPECT_DOUBLE_EQ(d->wall_map.high(), force) << "the legend from 0 to the largest wall force";
    const QImage img = w.view()->grabFramebuffer();
    const int vw = w.view()->width(), vh = w.view()->height();
    // A floor point beside the particles: the map's top colour (the only wall has the largest
    // force), lit as the mesh shader lights it (0.35 + 0.65 |cos| of the view ray to the normal).
    const Vec3 p = w.view()->camera().project({-3e-3, -3e-3, 0}, vw, vh);
    const Ray ray = w.view()->camera().ray_through(p.x, p.y, vw, vh);
    const double light = 0.35 + 0.65 * std::abs(ray.direction.z);
    const Rgb top = ColorMap::at(1);
    const QRgb at = img.pixel(int(p.x), int(p.y));
    EXPECT_NEAR(qRed(at), top.r * light, 4) << rgb_text(at);
    EXPECT_NEAR(qGreen(at), top.g * light, 4) << rgb_text(at);
    EXPECT_NEAR(qBlue(at), top.b * light, 4) << rgb_text(at);
    // The walls' legend at the left: its bar's top the map's top colour.
    const QRgb bar = img.pixel(12 + 9, 31);
    EXPECT_NEAR(qRed(bar), top.r, 3) << rgb_text(bar);
    EXPECT_NEAR(qGreen(bar), top.g, 3) << rgb_text(bar);
    w.set_wall_force_coloring(false);
    EXPECT_TRUE(w.view()->data()->wall_colors.empty());

    // The series: saved frames 0, 2, 4 (every second of the five), numbered without gaps.
    const QString dir = QString::fromStdString(path("series"));
    const int slider = w.slider_value();
    EXPECT_EQ(w.export_series(dir, 0, 1, 2), "");
    for (int n = 0; n < 3; ++n) {
        const QImage image(dir + "/" + QString::fromStdString(series_file_name(n)));
        EXPECT_EQ(image.size(), w.view()->grabFramebuffer().size()) << n;
    }
    EXPECT_FALSE(QFile::exists(dir + "/" + QString::fromStdString(series_file_name(3))));
    EXPECT_EQ(w.slider_value(), slider);
    EXPECT_EQ(w.current_frame().position, reader.read_frame(4).position) << "back at the slider's frame";
    EXPECT_NE(w.export_series(dir, 1, 1.1, 1), "") << "no frame in that range";
    // The video: greyed out without ffmpeg, made by it where it is.
    auto* video = w.findChild<QCheckBox*>("series_video");
    ASSERT_NE(video, nullptr);
    EXPECT_EQ(video->isEnabled(), !MainWindow::ffmpeg_path().isEmpty());
    const QString mp4 = dir + "/series.mp4";
    const QString error = w.export_series(dir, 0, 1, 1, mp4);
    if (MainWindow::ffmpeg_path().isEmpty()) {
        EXPECT_TRUE(error.contains("ffmpeg")) << error.toStdString();
    } else {
        EXPECT_EQ(error, "");
        EXPECT_GT(QFileInfo(mp4).size(), 0);
    }
    // How ffmpeg is called, wherever it is missing or not: a stand-in first on PATH that writes
    // its arguments into the video's place.
    const QString bin = QString::fromStdString(path("bin"));
    QDir().mkpath(bin);
    {
        std::ofstream script((bin + "/ffmpeg").toStdString());
        script << "#!/bin/sh\nfor last; do :; done\necho \"$@\" > \"$last\"\n";
    }
    QFile::setPermissions(bin + "/ffmpeg", QFile::ReadOwner | QFile::WriteOwner | QFile::ExeOwner);
    const QByteArray old_path = qgetenv("PATH");
    qputenv("PATH", bin.toUtf8() + ":" + old_path);
    const QString fake = dir + "/fake.mp4";
    EXPECT_EQ(w.export_series(dir, 0, 1, 2, fake), "");
    qputenv("PATH", old_path);
    std::ifstream called(fake.toStdString());
    std::string args;
    std::getline(called, args);
    EXPECT_TRUE(kiesel::testing::contains(args, "-i " + dir.toStdString() + "/frame_%05d.png")) << args;
    EXPECT_TRUE(kiesel::testing::contains(args, "-framerate 25")) << args;
}

}  // namespace
