// kiesel-gui: the desktop application (docs/gui.md).
//   kiesel-gui [results.h5 | scene.yaml]
// and, for scripts (docs screenshots, the frame-time measurement):
//   kiesel-gui --screenshot out.png [--panel view|results|simulator|scene|analysis] [--color QUANTITY] [--slider N]
//              [--view front|back|left|right|top|bottom|iso] [--cut x|y|z:FRACTION] [--select PATH] [--wall-force] FILE
//              [--panel analysis --analysis SPEC.yaml]
//   kiesel-gui --bench-frames N [--synthetic PARTICLES] [--lod BUDGET]
//   kiesel-gui --export-series DIR [--series-range T0:T1] [--series-every K] [--video PATH] FILE
#include <QApplication>
#include <QCommandLineParser>
#include <QElapsedTimer>
#include <QImage>
#include <QPainter>
#include <QSurfaceFormat>
#include <QTimer>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "analysis_panel.hpp"
#include "kiesel/core/omp_wait_policy.hpp"
#include "main_window.hpp"
#include "surface_format.hpp"

using namespace kiesel::gui;

namespace {

// A cubic lattice of n spheres coloured by height, drawn from an orbiting camera: the frame time
// of the impostor pipeline alone (no results file).
int run_benchmark(MainWindow& window, int frames, long particles, long lod) {
    const int side = std::max(1, int(std::lround(std::cbrt(double(particles)))));
    auto d = std::make_shared<DrawData>();
    const double r = 0.45, spacing = 1.0;
    ColorMap colors(0, side - 1);
    for (int i = 0; i < side; ++i)
        for (int j = 0; j < side; ++j)
            for (int k = 0; k < side; ++k) {
                d->particles.center_radius.insert(
                    d->particles.center_radius.end(),
                    {float(i * spacing), float(j * spacing), float(k * spacing), float(r)});
                const Rgb c = colors.color(k);
                d->particles.rgba.push_back(c.r | c.g << 8 | c.b << 16 | 0xff000000u);
                d->particles.ids.push_back(std::uint32_t(d->particles.ids.size()));
            }
    d->colors = colors;
    d->legend_title = "height";
    GlView* view = window.view();
    view->set_data(d);
    view->fit({0, 0, 0}, {double(side - 1), double(side - 1), double(side - 1)});
    view->set_standard_view(StandardView::Isometric);
    view->set_finish_each_frame(true);
    // --lod: the frames of a moving camera, with at most about BUDGET spheres (GlView's level of detail).
    if (lod > 0) view->set_lod_budget(std::size_t(lod));
    view->set_interacting(lod > 0);
    std::vector<double> paint, whole;
    for (int f = 0; f < frames + 1; ++f) {
        view->camera().orbit(3, 0);
        QElapsedTimer t;
        t.start();
        (void)view->grabFramebuffer();  // paintGL + read back
        if (f == 0) continue;           // the first frame uploads the buffers
        whole.push_back(t.nsecsElapsed() * 1e-6);
        paint.push_back(view->last_paint_ms());
    }
    auto median = [](std::vector<double> v) {
        std::sort(v.begin(), v.end());
        return v.empty() ? 0.0 : v[v.size() / 2];
    };
    std::printf(
        "renderer: %s\nparticles: %zu (drawn: %zu%s), viewport %dx%d, frames: %d\nmedian paintGL+glFinish: %.1f ms, "
        "median frame with read-back: %.1f ms\n",
        view->gl_description().toUtf8().constData(), d->particles.size(), view->drawn_instances(),
        lod > 0 ? ", level of detail of a moving camera" : "", view->width(), view->height(), frames, median(paint),
        median(whole));
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    // As `kiesel`: OpenMP threads that wait sleep instead of spinning (docs/cli.md, --threads), so a
    // run from the Simulator panel leaves the cores to the GUI and the rest of the machine. May run
    // the program again, so before anything else.
    kiesel::use_passive_omp_wait(argv);
    QSurfaceFormat::setDefaultFormat(kiesel_surface_format());
    QApplication app(argc, argv);
    QApplication::setApplicationName("kiesel-gui");
    QCommandLineParser parser;
    parser.setApplicationDescription("Kiesel: view results, follow and run simulations");
    parser.addHelpOption();
    parser.addPositionalArgument("file", "A results file (.h5) to open, or a scene (.yaml) for the Simulator panel");
    QCommandLineOption screenshot("screenshot", "Save an image of the window to PATH and quit", "PATH");
    QCommandLineOption panel("panel", "The panel the screenshot shows: view, results, simulator, scene or analysis",
                             "NAME", "view");
    QCommandLineOption color("color", "Colour particles by QUANTITY (the View panel's names)", "QUANTITY");
    QCommandLineOption slider("slider", "Time slider position, 0 .. 1000", "N");
    QCommandLineOption bench("bench-frames", "Render N frames of a synthetic lattice, print the frame time, quit", "N");
    QCommandLineOption synthetic("synthetic", "Particles of the --bench-frames lattice", "COUNT", "100000");
    QCommandLineOption size("size", "Window size WxH", "WxH", "1200x760");
    QCommandLineOption view_option("view", "Standard view: front, back, left, right, top, bottom or iso", "NAME");
    QCommandLineOption run_for("run-for",
                               "With a scene: start it in the Simulator panel (to --output, 1 thread), "
                               "take the screenshot after SECONDS of running, then stop it",
                               "SECONDS");
    QCommandLineOption output("output", "The results file of --run-for", "PATH");
    QCommandLineOption cut("cut", "Cutting plane normal to an axis at a fraction of the box, e.g. y:0.5", "AXIS:F");
    QCommandLineOption select("select", "The item of the Scene panel's tree to select, e.g. materials[0]", "PATH");
    QCommandLineOption analysis(
        "analysis", "Compute the first analysis of SPEC (a kiesel analyze spec) in the Analysis panel", "SPEC");
    QCommandLineOption lod("lod", "With --bench-frames: draw as while the camera moves, at most about BUDGET spheres",
                           "BUDGET");
    QCommandLineOption series("export-series", "Write the saved frames of FILE as DIR/frame_00000.png ... and quit",
                              "DIR");
    QCommandLineOption series_range("series-range", "The series' times T0:T1 in s (default: all frames)", "T0:T1");
    QCommandLineOption series_every("series-every", "Every K-th saved frame of the series", "K", "1");
    QCommandLineOption video("video", "With --export-series: also a video of the images (needs ffmpeg)", "PATH");
    QCommandLineOption wall_force("wall-force", "Colour walls by the magnitude of their force");
    parser.addOptions({screenshot, panel, color, slider, bench, synthetic, size, view_option, cut, run_for, output,
                       select, analysis, lod, series, series_range, series_every, video, wall_force});
    parser.process(app);

    MainWindow window;
    const QStringList wh = parser.value(size).split('x');
    if (wh.size() == 2) window.resize(wh[0].toInt(), wh[1].toInt());
    window.show();

    if (parser.isSet(bench)) {
        QApplication::processEvents();
        return run_benchmark(window, parser.value(bench).toInt(), parser.value(synthetic).toLong(),
                             parser.isSet(lod) ? parser.value(lod).toLong() : 0);
    }
    const QStringList files = parser.positionalArguments();
    if (!files.isEmpty()) {
        const QString& file = files.front();
        if (file.endsWith(".yaml") || file.endsWith(".yml")) {
            window.set_scene_path(file);
            window.scene_editor()->load(file);  // and in the Scene panel
            window.show_panel(2);
        } else {
            const QString error = window.open_results(file);
            if (!error.isEmpty()) {
                std::fprintf(stderr, "kiesel-gui: %s\n", error.toUtf8().constData());
                if (parser.isSet(screenshot)) return 2;
            }
        }
    }
    if (parser.isSet(color)) {
        for (const QuantityInfo& i : quantities())
            if (parser.value(color) == i.name) window.set_quantity(i.quantity);
    }
    if (parser.isSet(select)) window.scene_editor()->select(parser.value(select));
    if (parser.isSet(slider)) window.set_slider(parser.value(slider).toInt());
    if (parser.isSet(view_option)) {
        const QString v = parser.value(view_option);
        const std::pair<const char*, StandardView> names[] = {
            {"front", StandardView::Front},  {"back", StandardView::Back}, {"left", StandardView::Left},
            {"right", StandardView::Right},  {"top", StandardView::Top},   {"bottom", StandardView::Bottom},
            {"iso", StandardView::Isometric}};
        for (const auto& [name, sv] : names)
            if (v == name) window.view()->set_standard_view(sv);
    }
    if (parser.isSet(cut)) {
        const QStringList parts = parser.value(cut).split(':');
        const int axis = parts.value(0) == "x" ? 0 : parts.value(0) == "y" ? 1 : 2;
        window.set_cut(true, axis, parts.value(1, "0.5").toDouble());
    }
    if (parser.isSet(analysis)) {
        AnalysisPanel* a = window.analysis_panel();
        if (a->load_spec(parser.value(analysis)).isEmpty()) a->compute();
        while (a->busy()) QApplication::processEvents(QEventLoop::AllEvents, 50);
        if (!a->ok()) std::fprintf(stderr, "kiesel-gui: %s\n", a->message().toUtf8().constData());
    }
    if (parser.isSet(wall_force)) window.set_wall_force_coloring(true);
    if (parser.isSet(series)) {
        QApplication::processEvents();
        const QStringList range = parser.value(series_range).split(':');
        bool a = false, b = false;
        const double t0 = range.value(0).toDouble(&a), t1 = range.value(1).toDouble(&b);
        const QString error = window.export_series(parser.value(series), a ? t0 : -1e300, b ? t1 : 1e300,
                                                   parser.value(series_every).toInt(), parser.value(video));
        if (!error.isEmpty()) std::fprintf(stderr, "kiesel-gui: %s\n", error.toUtf8().constData());
        return error.isEmpty() ? 0 : 1;
    }
    const bool running = parser.isSet(run_for) && !files.isEmpty();
    if (running) {
        window.start_run({files.front(), parser.value(output), "", 1});
        QElapsedTimer t;
        t.start();
        while (window.run_active() && t.elapsed() < qint64(1000 * parser.value(run_for).toDouble()))
            QApplication::processEvents(QEventLoop::AllEvents, 50);
    }
    if (parser.isSet(screenshot)) {
        const QString p = parser.value(panel);
        if (p == "analysis")
            window.show_analysis_panel();
        else
            window.show_panel(p == "results" ? 1 : p == "simulator" ? 2 : 0);
        if (p == "scene") window.show_scene_editor();
        QApplication::processEvents();
        // The widgets, then the 3D view over them as its framebuffer holds it (QWidget::grab of
        // the window may show a GL view's image from before the last changes).
        QImage image = window.grab().toImage();
        {
            QPainter p(&image);
            const QImage view = window.view()->grabFramebuffer();
            p.drawImage(QRect(window.view()->mapTo(&window, QPoint(0, 0)), window.view()->size()), view);
        }
        const bool ok = image.save(parser.value(screenshot));
        if (running) {
            window.stop_run();
            while (window.run_active()) QApplication::processEvents(QEventLoop::AllEvents, 50);
        }
        if (!ok) std::fprintf(stderr, "kiesel-gui: cannot write %s\n", parser.value(screenshot).toUtf8().constData());
        return ok ? 0 : 1;
    }
    return QApplication::exec();
}
