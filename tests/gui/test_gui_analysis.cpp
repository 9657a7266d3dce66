// The Analysis panel of kiesel-gui (docs/gui.md): its form as an analysis request and back (no
// window), the table as plot data, and the panel scripted (in the window, or alone) on a small run: a
// statistic over time whose table is analysis::analyze()'s value for value, a distribution, CSV
// export that is `kiesel analyze`'s output byte for byte, PNG export of the chart, and a bad filter
// shown with the library's text.
#include <gtest/gtest.h>

#include <QAreaSeries>
#include <QChart>
#include <QChartView>
#include <QCoreApplication>
#include <QImage>
#include <QLineSeries>
#include <QTest>
#include <QValueAxis>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include "analysis_form.hpp"
#include "analysis_panel.hpp"
#include "analysis_plot.hpp"
#include "gui/gui_test_util.hpp"
#include "kiesel/analysis/analysis.hpp"
#include "kiesel/analysis/spec_file.hpp"
#include "kiesel/analysis/table_output.hpp"
#include "kiesel/core/error.hpp"
#include "main_window.hpp"
#include "support/cli.hpp"
#include "support/temp_dir.hpp"

namespace {

using namespace kiesel;
using namespace kiesel::gui;
using analysis::Request;
using analysis::Statistic;
using analysis::Table;
using kiesel::testing::wait_for;

// --- the form and the plot data, without a window -----------------------------------------------

// The fields of two requests that an analysis reads.
void expect_same_request(const Request& a, const Request& b, const std::string& what) {
    SCOPED_TRACE(what);
    EXPECT_EQ(a.target, b.target);
    EXPECT_EQ(a.quantity, b.quantity);
    EXPECT_EQ(a.component, b.component);
    EXPECT_EQ(a.statistics, b.statistics);
    EXPECT_EQ(a.bins.bins, b.bins.bins);
    EXPECT_EQ(a.bins.lo, b.bins.lo);
    EXPECT_EQ(a.bins.hi, b.bins.hi);
    EXPECT_EQ(a.times, b.times);
    EXPECT_EQ(a.wall, b.wall);
    EXPECT_EQ(a.filter.materials, b.filter.materials);
    EXPECT_EQ(a.filter.min_diameter, b.filter.min_diameter);
    EXPECT_EQ(a.filter.max_diameter, b.filter.max_diameter);
    EXPECT_EQ(a.filter.t_begin, b.filter.t_begin);
    EXPECT_EQ(a.filter.t_end, b.filter.t_end);
    const analysis::Region &g = a.filter.volume, &h = b.filter.volume;
    EXPECT_EQ(g.shape, h.shape);
    EXPECT_EQ(g.name, h.name);
    EXPECT_EQ(g.min, h.min);
    EXPECT_EQ(g.max, h.max);
    EXPECT_EQ(g.base, h.base);
    EXPECT_EQ(g.axis, h.axis);
    EXPECT_EQ(g.center, h.center);
    EXPECT_EQ(g.radius, h.radius);
    EXPECT_EQ(g.height, h.height);
    EXPECT_EQ(a.species.by, b.species.by);
    EXPECT_EQ(a.species.size_edges, b.species.size_edges);
    EXPECT_EQ(a.cell_size, b.cell_size);
    EXPECT_EQ(a.min_per_cell, b.min_per_cell);
}

TEST(GuiAnalysisForm, TheFieldsMakeTheRequestAndBadOnesNameTheField) {
    AnalysisForm f;
    f.statistics = {Statistic::mean, Statistic::max};
    f.materials = " glass, steel ";
    f.diameter = "1e-3, 3e-3";
    f.volume_shape = "box";
    f.volume = "0,0,0,0.1,0.2,0.3";
    f.time = "0.1,inf";
    const Request r = to_request(f);
    EXPECT_EQ(r.statistics, (std::vector<Statistic>{Statistic::mean, Statistic::max}));
    EXPECT_EQ(r.filter.materials, (std::vector<std::string>{"glass", "steel"}));
    EXPECT_EQ(r.filter.min_diameter, 1e-3);
    EXPECT_EQ(r.filter.max_diameter, 3e-3);
    EXPECT_EQ(r.filter.volume.shape, "box");
    EXPECT_EQ(r.filter.volume.max, (analysis::Point{0.1, 0.2, 0.3}));
    EXPECT_EQ(r.filter.t_begin, 0.1);
    EXPECT_TRUE(std::isinf(r.filter.t_end)) << "an open end of the time window";
    f.distribution = true;
    f.range = "0,2";
    EXPECT_EQ(to_request(f).statistics, std::vector<Statistic>{Statistic::distribution});
    EXPECT_EQ(to_request(f).bins.hi, 2);

    auto field_of = [](const AnalysisForm& bad) -> std::string {
        try {
            to_request(bad);
        } catch (const InputError& e) {
            EXPECT_EQ(e.file(), "analysis panel");
            return e.field() + ": " + e.why();
        }
        return "accepted";
    };
    AnalysisForm bad = f;
    bad.diameter = "1e-3,x";
    EXPECT_EQ(field_of(bad), "diameter: 'x' is not a number");
    bad = f;
    bad.volume = "0,0,0,0.1,-1,0.3";
    EXPECT_EQ(field_of(bad), "volume: expected X0,Y0,Z0,X1,Y1,Z1 with X1 > X0, Y1 > Y0, Z1 > Z0");
    bad = f;
    bad.volume_shape = "sphere";
    EXPECT_EQ(field_of(bad), "volume: expected 4 numbers separated by commas, got 6");
    bad = f;
    bad.range = "2,1";
    EXPECT_EQ(field_of(bad), "range: expected LO,HI with HI > LO");
    bad = f;
    bad.distribution = false;
    bad.statistics.clear();
    EXPECT_EQ(field_of(bad), "statistics: tick at least one of mean, min, max, sum, count");
}

TEST(GuiAnalysisForm, ARequestOfASpecFileComesBackThroughTheForm) {
    const auto entries = analysis::parse_spec(R"(analyses:
  - {name: a, target: particles, quantity: velocity, component: z, statistics: [mean, max],
     filter: {materials: [glass], diameter: [1.0e-3, 2.5e-3], time: [0.5, 2.0],
              volume: {box: {min: [0, 0, 0], max: [0.1, 0.1, 0.05]}}}}
  - {name: b, target: particles, quantity: velocity, statistics: distribution,
     bins: {count: 30, range: [0, 2]}, times: [1.0, 1.5e-3]}
  - {name: c, target: particles, quantity: porosity,
     filter: {volume: {cylinder: {base: [0, 0, 0], axis: [0, 0, 1], radius: 0.04, height: 0.05}}}}
  - {name: d, target: particles, quantity: coordination, filter: {volume: {sphere: {center: [1, 2, 3], radius: 0.1}}}}
  - {name: e, target: mixing, quantity: lacey, species: {by: size, size_edges: [0, 1.5e-3, 3e-3]},
     cell_size: 0.01, min_per_cell: 7}
  - {name: f, target: particles, quantity: residence_time, statistics: [mean, count], filter: {volume: {named: feed}}}
  - {name: g, target: walls, quantity: force, component: x, wall: 1}
)",
                                              "spec.yaml");
    ASSERT_EQ(entries.size(), 7u);
    for (const analysis::SpecEntry& e : entries)
        expect_same_request(to_request(to_form(e.request)), e.request, "entry " + e.name);
}

TEST(GuiAnalysisForm, TheAnalysersAreTheLibrarysTable) {
    const std::vector<analysis::AnalyserInfo> all = analysis::analysers();
    EXPECT_EQ(all.size(), analysis::known_analysers().size());
    std::size_t listed = 0;
    for (const std::string& t : analysis_targets()) {
        for (const analysis::AnalyserInfo* a : analysers_of(t)) {
            ++listed;
            // What the panel offers the library takes: the unit and every component.
            EXPECT_EQ(a->unit, analysis::quantity_unit(a->target, a->quantity, ""));
            for (const std::string& c : a->components) EXPECT_NO_THROW(analysis::quantity_unit(t, a->quantity, c));
        }
    }
    EXPECT_EQ(listed, all.size());
    const analysis::AnalyserInfo* v = find_analyser("particles", "velocity");
    ASSERT_TRUE(v);
    EXPECT_EQ(v->unit, "m/s");
    EXPECT_EQ(v->components.front(), "magnitude") << "the default first";
    EXPECT_EQ(v->values, analysis::AnalyserInfo::Values::entities);
    EXPECT_EQ(find_analyser("particles", "number")->values, analysis::AnalyserInfo::Values::per_time);
    EXPECT_EQ(find_analyser("walls", "force")->values, analysis::AnalyserInfo::Values::per_wall);
    EXPECT_EQ(find_analyser("collisions_pw", "impact_velocity")->values, analysis::AnalyserInfo::Values::window);
    EXPECT_FALSE(find_analyser("particles", "colour"));
}

TEST(GuiAnalysisPlot, LinesOverTimeAndTheOutlineOfAHistogram) {
    Table t;
    t.add_column("time", "s", {0, 1, 2});
    t.add_column("velocity_magnitude_mean", "m/s", {1, std::nan(""), 3});
    t.add_column("velocity_magnitude_count", "", {4, 0, 4});
    Request r;
    const Plot p = plot_over_time(t, r);
    EXPECT_FALSE(p.histogram);
    EXPECT_EQ(p.x_title, "time [s]");
    EXPECT_EQ(p.y_title, "velocity [m/s]");
    ASSERT_EQ(p.series.size(), 2u);
    EXPECT_EQ(p.series[0].name, "velocity_magnitude_mean");
    EXPECT_EQ(p.series[0].x, (std::vector<double>{0, 2})) << "the NaN of a statistic over nothing is left out";
    EXPECT_EQ(p.series[1].y, (std::vector<double>{4, 0, 4}));
    r.component = "z";
    EXPECT_EQ(plot_over_time(t, r).y_title, "velocity z [m/s]");
    EXPECT_FALSE(is_distribution(t));

    Table d;
    d.add_column("time", "s", {0, 0, 1, 1});
    d.add_column("velocity_magnitude_bin_lo", "m/s", {0, 1, 0, 1});
    d.add_column("velocity_magnitude_bin_hi", "m/s", {1, 2, 1, 2});
    d.add_column("count", "", {3, 1, 2, 5});
    d.add_column("fraction", "-", {0.75, 0.25, 2 / 7.0, 5 / 7.0});
    d.add_column("outside", "", {0, 0, 0, 0});
    ASSERT_TRUE(is_distribution(d));
    EXPECT_EQ(table_times(d), (std::vector<double>{0, 1}));
    const Plot h = plot_distribution(d, 1);
    EXPECT_TRUE(h.histogram);
    EXPECT_EQ(h.x_title, "velocity magnitude [m/s]");
    EXPECT_EQ(h.y_title, "count");
    ASSERT_EQ(h.series.size(), 1u);
    EXPECT_EQ(h.series[0].x, (std::vector<double>{0, 0, 1, 1, 2, 2}));
    EXPECT_EQ(h.series[0].y, (std::vector<double>{0, 2, 2, 5, 5, 0}));
    std::ostringstream csv;
    analysis::write_csv(csv, d);
    EXPECT_EQ(table_csv(d), csv.str());
    EXPECT_EQ(table_csv(d).substr(0, 53), "time [s],velocity_magnitude_bin_lo [m/s],velocity_mag");
}

// --- the panel in the window ---------------------------------------------------------------------

// 8 glass particles and 4 steel ones beside them dropped onto a floor: 1000 steps, 5 frames.
constexpr const char* kTwoMaterials = R"(simulation: {time_step: 5.0e-6, end_time: 5.0e-3, save_interval: 1.25e-3}
materials:
  - {name: glass, density: 2500, youngs_modulus: 5.0e7, poisson_ratio: 0.3}
  - {name: steel, density: 7800, youngs_modulus: 5.0e7, poisson_ratio: 0.3}
interactions:
  default: {restitution: 0.5, sliding_friction: 0.4}
volumes:
  - {name: low, box: {min: [-0.01, -0.01, -0.01], max: [5.0e-3, 0.01, 2.0e-3]}}
particles:
  - lattice: {material: glass, radius: 1.0e-3, origin: [0, 0, 1.05e-3], spacing: 2.5e-3, count: [2, 2, 2],
              velocity: [0, 0, -0.5]}
  - lattice: {material: steel, radius: 0.8e-3, origin: [6.0e-3, 0, 0.9e-3], spacing: 2.5e-3, count: [2, 2, 1],
              velocity: [0.1, 0, -0.3]}
walls:
  - {name: floor, material: glass, plane: {center: [3.0e-3, 1.25e-3, 0], normal: [0, 0, 1], size: 0.03}}
)";

// The panel on its own (no 3D view to set up: the tests stay cheap); the first test has it in
// the window, which hands it the file it opens.
class GuiAnalysis : public kiesel::testing::TempDirTest {
protected:
    GuiAnalysis() : TempDirTest("gui_analysis") {}
    void SetUp() override {
        TempDirTest::SetUp();
        std::ofstream(dir_ / "drop.yaml") << kTwoMaterials;
        const auto r = kiesel::testing::run_kiesel("run drop.yaml -o drop.h5 --threads 1 --quiet", dir_);
        ASSERT_EQ(r.code, 0) << r.err;
        file_ = path("drop.h5");
        own_.resize(560, 640);
        own_.set_results(QString::fromStdString(file_));
        own_.show();
        ASSERT_TRUE(QTest::qWaitForWindowExposed(&own_));
    }
    // Computes the form's analysis as the Compute button does; whether it succeeded.
    bool compute(const AnalysisForm& f) {
        panel_->set_form(f);
        panel_->compute();
        EXPECT_TRUE(wait_for([&] { return !panel_->busy(); }, 30000));
        return panel_->ok();
    }
    std::string file_;
    AnalysisPanel own_;
    AnalysisPanel* panel_ = &own_;
};

void expect_same_table(const Table& gui, const Table& lib) {
    EXPECT_EQ(gui.names, lib.names);
    EXPECT_EQ(gui.units, lib.units);
    ASSERT_EQ(gui.columns.size(), lib.columns.size());
    for (std::size_t c = 0; c < lib.columns.size(); ++c) {
        ASSERT_EQ(gui.columns[c].size(), lib.columns[c].size()) << lib.names[c];
        for (std::size_t k = 0; k < lib.columns[c].size(); ++k) {
            if (std::isnan(gui.columns[c][k]) && std::isnan(lib.columns[c][k])) continue;
            EXPECT_EQ(gui.columns[c][k], lib.columns[c][k]) << lib.names[c] << " row " << k;
        }
    }
}

TEST_F(GuiAnalysis, AStatisticOverTimeIsTheLibrarysTableAndItsPlotCarriesTheUnits) {
    MainWindow window;
    window.resize(1100, 700);
    window.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
    ASSERT_EQ(window.open_results(QString::fromStdString(file_)), "");
    window.show_analysis_panel();
    panel_ = window.analysis_panel();
    ASSERT_EQ(panel_->results().toStdString(), file_) << "the window hands the open file to the panel";
    AnalysisForm f;
    f.statistics = {Statistic::mean, Statistic::max};
    f.materials = "glass";
    f.diameter = "1.5e-3,2.5e-3";
    AnalysisForm order = f;
    order.statistics = {Statistic::max, Statistic::mean};
    panel_->set_form(order);
    EXPECT_EQ(panel_->form().statistics, order.statistics) << "a spec's order, so its table's column order";
    panel_->set_form(f);
    panel_->compute();
    EXPECT_TRUE(panel_->busy()) << "the analysis runs on the worker thread, not in the GUI's";
    ASSERT_TRUE(wait_for([&] { return !panel_->busy(); }, 30000));
    ASSERT_TRUE(panel_->ok()) << panel_->message().toStdString();
    const Table lib = analysis::analyze(file_, to_request(f));
    ASSERT_EQ(lib.rows(), 5u);
    expect_same_table(panel_->table(), lib);
    EXPECT_EQ(panel_->table().names[1], "velocity_magnitude_mean");

    // The chart: a line per statistic, through the table's values; axis titles with the units.
    QChart* chart = panel_->chart_view()->chart();
    ASSERT_EQ(chart->series().size(), 2);
    const auto* mean = qobject_cast<QLineSeries*>(chart->series()[0]);
    ASSERT_TRUE(mean);
    ASSERT_EQ(mean->count(), 5);
    EXPECT_EQ(mean->at(4).x(), lib.columns[0][4]);
    EXPECT_EQ(mean->at(4).y(), lib.columns[1][4]);
    ASSERT_EQ(chart->axes(Qt::Horizontal).size(), 1);
    EXPECT_EQ(chart->axes(Qt::Horizontal)[0]->titleText(), "time [s]");
    EXPECT_EQ(chart->axes(Qt::Vertical)[0]->titleText(), "velocity magnitude [m/s]");

    // One value per time in a volume of the scene, by name: the particles in the lower layer.
    AnalysisForm n;
    n.quantity = "number";
    n.component = "";
    n.volume_shape = "named";
    n.volume = "low";
    ASSERT_TRUE(compute(n)) << panel_->message().toStdString();
    const Table count = analysis::analyze(file_, to_request(n));
    expect_same_table(panel_->table(), count);
    EXPECT_EQ(count.columns[1][0], 4) << "the lower glass layer at t = 0";
}

TEST_F(GuiAnalysis, ADistributionIsDrawnAsTheHistogramOfATimeAndExportsAsTheCliWritesIt) {
    std::ofstream(dir_ / "spec.yaml") << R"(analyses:
  - target: particles
    quantity: velocity
    component: z
    statistics: distribution
    bins: {count: 6, range: [-0.6, 0.0]}
    filter: {time: [0, 3.0e-3]}
)";
    ASSERT_EQ(panel_->load_spec(QString::fromStdString(path("spec.yaml"))), "");
    EXPECT_TRUE(panel_->form().distribution);
    EXPECT_EQ(panel_->form().range, "-0.6,0");
    panel_->compute();
    ASSERT_TRUE(wait_for([&] { return !panel_->busy(); }, 30000));
    ASSERT_TRUE(panel_->ok()) << panel_->message().toStdString();
    const Table& t = panel_->table();
    ASSERT_TRUE(is_distribution(t));
    const std::vector<double> times = table_times(t);
    ASSERT_EQ(times.size(), 3u) << "the frames at 0, 1.25 and 2.5 ms";

    // The histogram of the last time shown: its outline is the counts of that time's bins.
    QChart* chart = panel_->chart_view()->chart();
    ASSERT_EQ(chart->series().size(), 1);
    const auto* area = qobject_cast<QAreaSeries*>(chart->series()[0]);
    ASSERT_TRUE(area);
    const Plot last = plot_distribution(t, times.back());
    const QList<QPointF> points = area->upperSeries()->points();
    ASSERT_EQ(points.size(), qsizetype(last.series[0].x.size()));
    ASSERT_EQ(points.size(), 2 + 2 * 6);
    for (int k = 0; k < points.size(); ++k) {
        EXPECT_EQ(points[k].x(), last.series[0].x[k]);
        EXPECT_EQ(points[k].y(), last.series[0].y[k]);
    }
    EXPECT_EQ(chart->axes(Qt::Horizontal)[0]->titleText(), "velocity z [m/s]");
    // At t = 0 every particle falls at 0.5 or 0.3 m/s: all 12 in the range, none outside.
    panel_->show_time(0);
    const QList<QPointF> first = qobject_cast<QAreaSeries*>(chart->series()[0])->upperSeries()->points();
    double counted = 0;
    for (int k = 1; k + 1 < first.size(); k += 2) counted += first[k].y();
    EXPECT_EQ(counted, 12);

    // CSV export: byte for byte what `kiesel analyze` writes for the same spec.
    ASSERT_TRUE(panel_->export_csv(QString::fromStdString(path("gui.csv"))));
    const auto cli = kiesel::testing::run_kiesel("analyze drop.h5 spec.yaml -o cli.csv", dir_);
    ASSERT_EQ(cli.code, 0) << cli.err;
    const std::string gui_csv = kiesel::testing::read_text(dir_ / "gui.csv");
    EXPECT_EQ(gui_csv, kiesel::testing::read_text(dir_ / "cli.csv"));
    EXPECT_EQ(gui_csv.substr(0, gui_csv.find('\n')),
              "time [s],velocity_z_bin_lo [m/s],velocity_z_bin_hi [m/s],count,fraction [-],outside");
}

TEST_F(GuiAnalysis, PngExportWritesTheChartAtItsSize) {
    AnalysisForm f;
    f.target = "walls";
    f.quantity = "force";
    f.component = "z";
    ASSERT_TRUE(compute(f)) << panel_->message().toStdString();
    EXPECT_EQ(panel_->table().names[1], "floor_force_z");
    ASSERT_TRUE(panel_->export_png(QString::fromStdString(path("chart.png"))));
    const QImage img(QString::fromStdString(path("chart.png")));
    ASSERT_FALSE(img.isNull());
    const QSize expected = panel_->chart_view()->size() * panel_->chart_view()->devicePixelRatio();
    EXPECT_EQ(img.size(), expected);
    EXPECT_GT(img.width(), 200);
    std::set<QRgb> colours;  // a drawn chart, not a blank image: axes, labels, the line
    for (int y = 0; y < img.height(); y += 3)
        for (int x = 0; x < img.width(); x += 3) colours.insert(img.pixel(x, y));
    EXPECT_GT(colours.size(), 10u);
}

TEST_F(GuiAnalysis, ABadFilterShowsTheLibrarysErrorAndABadFieldTheFormsAtOnce) {
    AnalysisForm f;
    f.materials = "glass, unobtainium";
    EXPECT_FALSE(compute(f));
    std::string expected;
    try {
        analysis::analyze(file_, to_request(f));
    } catch (const InputError& e) {
        expected = e.what();
    }
    ASSERT_NE(expected, "");
    EXPECT_EQ(panel_->message().toStdString(), expected);
    EXPECT_TRUE(kiesel::testing::contains(expected, "'filter.materials': the file has no material 'unobtainium'"))
        << expected;

    f = AnalysisForm{};
    f.diameter = "small,large";
    bool signalled = false, result = true;
    QObject::connect(panel_, &AnalysisPanel::computed, [&](bool ok) { signalled = true, result = ok; });
    panel_->set_form(f);
    panel_->compute();
    EXPECT_FALSE(panel_->busy()) << "refused before any thread starts";
    EXPECT_TRUE(signalled);
    EXPECT_FALSE(result);
    EXPECT_EQ(panel_->message(), "analysis panel: 'diameter': 'small' is not a number");
}

}  // namespace
