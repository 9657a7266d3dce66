#include "analysis_panel.hpp"

#include <QAreaSeries>
#include <QChart>
#include <QChartView>
#include <QCheckBox>
#include <QComboBox>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QLineSeries>
#include <QMetaObject>
#include <QPushButton>
#include <QScrollArea>
#include <QSpinBox>
#include <QTabWidget>
#include <QTableWidget>
#include <QThread>
#include <QVBoxLayout>
#include <QValueAxis>
#include <algorithm>
#include <cmath>
#include <memory>

#include "analysis_plot.hpp"
#include "kiesel/analysis/spec_file.hpp"
#include "kiesel/analysis/static_data.hpp"
#include "kiesel/io/results/results_reader.hpp"

namespace kiesel::gui {

namespace {

using analysis::AnalyserInfo;
using analysis::Statistic;

QString q(const std::string& s) { return QString::fromStdString(s); }
std::string s(const QString& t) { return t.trimmed().toStdString(); }

constexpr Statistic kStatistics[5] = {Statistic::mean, Statistic::min, Statistic::max, Statistic::sum,
                                      Statistic::count};
constexpr const char* kStatisticNames[5] = {"mean", "min", "max", "sum", "count"};

// A row of the form: its widgets side by side.
QWidget* row(QWidget* parent, std::initializer_list<QWidget*> widgets) {
    auto* w = new QWidget(parent);
    auto* l = new QHBoxLayout(w);
    l->setContentsMargins(0, 0, 0, 0);
    for (QWidget* x : widgets) l->addWidget(x);
    return w;
}

QLineEdit* edit(QWidget* parent, const char* placeholder) {
    auto* e = new QLineEdit(parent);
    e->setPlaceholderText(placeholder);
    return e;
}

// An axis over [lo, hi] (with room at the ends where `pad`, from 0 where the values are all
// positive and `from_zero`); a single value gets a range around it.
QValueAxis* axis(const QString& title, double lo, double hi, bool pad, bool from_zero) {
    auto* a = new QValueAxis;
    a->setTitleText(title);
    QFont font = a->titleFont();  // not bold: "velocity magnitude [m/s]" fits beside a short plot
    font.setBold(false);
    a->setTitleFont(font);
    if (!(lo <= hi)) lo = 0, hi = 1;
    if (from_zero && lo >= 0) lo = 0;
    double room = pad ? 0.05 * (hi - lo) : 0;
    if (hi == lo) room = lo != 0 ? 0.05 * std::abs(lo) : 1;
    a->setRange(from_zero && lo == 0 ? 0 : lo - room, hi + room);
    a->applyNiceNumbers();
    return a;
}

}  // namespace

AnalysisPanel::AnalysisPanel(QWidget* parent) : QWidget(parent) {
    build_ui();
    fill_quantities();
}

AnalysisPanel::~AnalysisPanel() {
    if (worker_) {
        worker_->wait();
        delete worker_;
    }
}

void AnalysisPanel::build_ui() {
    auto* form_widget = new QWidget(this);
    rows_ = new QFormLayout(form_widget);
    target_ = new QComboBox(form_widget);
    for (const std::string& t : analysis_targets()) target_->addItem(q(t));
    quantity_ = new QComboBox(form_widget);
    quantity_->setSizeAdjustPolicy(QComboBox::AdjustToContents);
    rows_->addRow("analyser", row(form_widget, {target_, quantity_}));
    component_ = new QComboBox(form_widget);
    rows_->addRow("component", component_);
    wall_ = new QSpinBox(form_widget);
    wall_->setRange(-1, 0);
    wall_->setSpecialValueText("every wall");
    wall_row_ = wall_;
    rows_->addRow("wall", wall_);
    mode_ = new QComboBox(form_widget);
    mode_->addItem("over time");
    mode_->addItem("distribution");
    rows_->addRow("plot", mode_);
    {
        auto* w = new QWidget(form_widget);
        auto* l = new QHBoxLayout(w);
        l->setContentsMargins(0, 0, 0, 0);
        for (int k = 0; k < 5; ++k) {
            stats_[k] = new QCheckBox(kStatisticNames[k], w);
            l->addWidget(stats_[k]);
        }
        stats_[0]->setChecked(true);
        stats_row_ = w;
        rows_->addRow("statistics", w);
    }
    bins_ = new QSpinBox(form_widget);
    bins_->setRange(1, 100000);
    bins_->setValue(20);
    range_ = edit(form_widget, "LO,HI; empty: the values' range");
    bins_row_ = row(form_widget, {bins_, new QLabel("range", form_widget), range_});
    rows_->addRow("bins", bins_row_);
    times_ = edit(form_widget, "every saved frame; or T,... (s, interpolated)");
    rows_->addRow("at times", times_);
    materials_ = edit(form_widget, "all");
    rows_->addRow("materials", materials_);
    diameter_ = edit(form_widget, "DMIN,DMAX (m); empty: all");
    rows_->addRow("diameter", diameter_);
    shape_ = new QComboBox(form_widget);
    shape_->addItem("anywhere", "");
    for (const char* name : {"box", "sphere", "cylinder", "named"}) shape_->addItem(name, name);
    volume_ = new QLineEdit(form_widget);
    volume_->setEnabled(false);
    rows_->addRow("volume", row(form_widget, {shape_, volume_}));
    time_ = edit(form_widget, "T0,T1 (s); empty: all");
    rows_->addRow("time window", time_);
    species_ = new QComboBox(form_widget);
    species_->addItems({"material", "size"});
    size_edges_ = edit(form_widget, "by size: D0,D1,... (m)");
    species_row_ = row(form_widget, {species_, size_edges_});
    rows_->addRow("species", species_row_);
    cell_size_ = edit(form_widget, "cell edge (m); empty: ~50 particles a cell");
    min_per_cell_ = new QSpinBox(form_widget);
    min_per_cell_->setRange(1, 1000000);
    min_per_cell_->setValue(10);
    min_per_cell_->setPrefix("min ");
    cells_row_ = row(form_widget, {cell_size_, min_per_cell_});
    rows_->addRow("samples", cells_row_);

    // The form takes the height its rows need (it scrolls in a short window), the plot the rest.
    scroll_ = new QScrollArea(this);
    scroll_->setWidget(form_widget);
    scroll_->setWidgetResizable(true);
    scroll_->setFrameShape(QFrame::NoFrame);
    scroll_->setSizePolicy(QSizePolicy::Preferred, QSizePolicy::Maximum);

    // The buttons, the message line and the result.
    auto* bottom = new QWidget(this);
    auto* bl = new QVBoxLayout(bottom);
    bl->setContentsMargins(0, 0, 0, 0);
    auto* load_button = new QPushButton("Load spec...", bottom);
    compute_button_ = new QPushButton("Compute", bottom);
    csv_button_ = new QPushButton("Export CSV...", bottom);
    png_button_ = new QPushButton("Export PNG...", bottom);
    csv_button_->setEnabled(false);
    png_button_->setEnabled(false);
    bl->addWidget(row(bottom, {load_button, compute_button_, csv_button_, png_button_}));
    message_ = new QLabel("open a results file, choose an analysis, Compute", bottom);
    message_->setWordWrap(true);
    message_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    bl->addWidget(message_);
    result_tabs_ = new QTabWidget(bottom);
    plot_page_ = new QWidget(result_tabs_);
    auto* pl = new QVBoxLayout(plot_page_);
    pl->setContentsMargins(0, 0, 0, 0);
    at_label_ = new QLabel("histogram at", plot_page_);
    at_time_ = new QComboBox(plot_page_);
    auto* at_row = row(plot_page_, {at_label_, at_time_});
    pl->addWidget(at_row);
    chart_ = new QChart;
    chart_->legend()->setVisible(false);
    chart_->legend()->setAlignment(Qt::AlignBottom);
    chart_->setMargins(QMargins(4, 4, 4, 4));
    chart_view_ = new QChartView(chart_, plot_page_);
    chart_view_->setRenderHint(QPainter::Antialiasing);
    chart_view_->setMinimumHeight(220);
    pl->addWidget(chart_view_, 1);
    at_label_->setVisible(false);
    at_time_->setVisible(false);
    result_tabs_->addTab(plot_page_, "Plot");
    table_view_ = new QTableWidget(result_tabs_);
    table_view_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table_view_->verticalHeader()->setVisible(false);
    result_tabs_->addTab(table_view_, "Table");
    bl->addWidget(result_tabs_, 1);

    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(scroll_, 0);
    layout->addWidget(bottom, 1);

    connect(target_, &QComboBox::currentIndexChanged, this, [this] { fill_quantities(); });
    connect(quantity_, &QComboBox::currentIndexChanged, this, [this] { fill_components(); });
    connect(mode_, &QComboBox::currentIndexChanged, this, [this] { update_rows(); });
    connect(shape_, &QComboBox::currentIndexChanged, this, [this] { update_rows(); });
    connect(at_time_, &QComboBox::currentIndexChanged, this, [this](int k) {
        if (k >= 0) draw_plot();
    });
    connect(compute_button_, &QPushButton::clicked, this, [this] { compute(); });
    connect(load_button, &QPushButton::clicked, this, [this] {
        const QString path = QFileDialog::getOpenFileName(this, "Analysis spec", {}, "Spec files (*.yaml *.yml)");
        if (!path.isEmpty()) load_spec(path);
    });
    connect(csv_button_, &QPushButton::clicked, this, [this] {
        const QString path = QFileDialog::getSaveFileName(this, "Export CSV", "analysis.csv", "CSV (*.csv)");
        if (!path.isEmpty()) export_csv(path);
    });
    connect(png_button_, &QPushButton::clicked, this, [this] {
        const QString path = QFileDialog::getSaveFileName(this, "Export PNG", "analysis.png", "PNG (*.png)");
        if (!path.isEmpty()) export_png(path);
    });
}

// The quantities of the target, with their units; the first is chosen.
void AnalysisPanel::fill_quantities() {
    const QString keep = quantity_->currentData().toString();
    quantity_->blockSignals(true);
    quantity_->clear();
    for (const AnalyserInfo* a : analysers_of(s(target_->currentText())))
        quantity_->addItem(a->unit.empty() ? q(a->quantity) : QString("%1 [%2]").arg(q(a->quantity), q(a->unit)),
                           q(a->quantity));
    const int k = quantity_->findData(keep);
    quantity_->setCurrentIndex(k >= 0 ? k : 0);
    quantity_->blockSignals(false);
    fill_components();
}

void AnalysisPanel::fill_components() {
    component_->clear();
    if (const AnalyserInfo* a = find_analyser(s(target_->currentText()), s(quantity_->currentData().toString())))
        for (const std::string& c : a->components) component_->addItem(q(c));
    component_->setEnabled(component_->count() > 0);
    update_rows();
}

// Only the rows that apply to the analyser and the plot chosen.
void AnalysisPanel::update_rows() {
    const std::string target = s(target_->currentText());
    const AnalyserInfo* a = find_analyser(target, s(quantity_->currentData().toString()));
    const bool statistics =
        a && (a->values == AnalyserInfo::Values::entities || a->values == AnalyserInfo::Values::window);
    mode_->setEnabled(statistics);
    if (!statistics && mode_->currentIndex() != 0) {
        mode_->blockSignals(true);
        mode_->setCurrentIndex(0);
        mode_->blockSignals(false);
    }
    const bool distribution = mode_->currentIndex() == 1;
    rows_->setRowVisible(wall_row_, target == "walls");
    rows_->setRowVisible(stats_row_, statistics && !distribution);
    rows_->setRowVisible(bins_row_, distribution);
    rows_->setRowVisible(species_row_, target == "mixing");
    rows_->setRowVisible(cells_row_, target == "mixing");
    const std::string shape = s(shape_->currentData().toString());
    volume_->setEnabled(!shape.empty());
    QString hint = q(volume_hint(shape));
    if (shape == "named" && !volume_names_.isEmpty()) hint = "the scene's: " + volume_names_;
    volume_->setPlaceholderText(hint);
    scroll_->updateGeometry();  // the form's height follows its rows
}

void AnalysisPanel::set_results(const QString& path) {
    path_ = path;
    // The hints: the file's materials, its scene's volumes, its walls.
    materials_->setPlaceholderText("all");
    volume_names_.clear();
    wall_->setRange(-1, 0);
    if (path.isEmpty()) return;
    try {
        const io::ResultsReader reader(path.toStdString());
        QStringList names;
        for (const Material& m : reader.materials()) names << q(m.name);
        materials_->setPlaceholderText("all: " + names.join(", "));
        wall_->setRange(-1, std::max<int>(0, int(reader.walls().size()) - 1));
        QStringList volumes;
        for (const VolumeSpec& v : analysis::StaticData::of_file(reader).volumes()) volumes << q(v.name);
        volume_names_ = volumes.join(", ");
    } catch (const std::exception&) {
        // Hints only: the analysis says what is wrong with the file.
    }
    update_rows();
}

void AnalysisPanel::set_form(const AnalysisForm& f) {
    target_->setCurrentText(q(f.target));
    fill_quantities();
    quantity_->setCurrentIndex(std::max(0, quantity_->findData(q(f.quantity))));
    fill_components();
    if (!f.component.empty()) component_->setCurrentText(q(f.component));
    wall_->setValue(f.wall);
    mode_->setCurrentIndex(f.distribution ? 1 : 0);
    for (int k = 0; k < 5; ++k)
        stats_[k]->setChecked(std::find(f.statistics.begin(), f.statistics.end(), kStatistics[k]) !=
                              f.statistics.end());
    statistics_order_ = f.statistics;
    bins_->setValue(f.bins);
    range_->setText(q(f.range));
    times_->setText(q(f.times));
    materials_->setText(q(f.materials));
    diameter_->setText(q(f.diameter));
    shape_->setCurrentIndex(std::max(0, shape_->findData(q(f.volume_shape))));
    volume_->setText(q(f.volume));
    time_->setText(q(f.time));
    species_->setCurrentText(q(f.species));
    size_edges_->setText(q(f.size_edges));
    cell_size_->setText(q(f.cell_size));
    min_per_cell_->setValue(f.min_per_cell);
    update_rows();
}

AnalysisForm AnalysisPanel::form() const {
    AnalysisForm f;
    f.target = s(target_->currentText());
    f.quantity = s(quantity_->currentData().toString());
    f.component = component_->count() ? s(component_->currentText()) : "";
    f.wall = f.target == "walls" ? wall_->value() : -1;
    f.distribution = mode_->currentIndex() == 1;
    // The ticked statistics in the order of the form last set (a spec's order: its columns' order),
    // then the others ticked since.
    f.statistics.clear();
    std::vector<Statistic> order = statistics_order_;
    order.insert(order.end(), std::begin(kStatistics), std::end(kStatistics));
    for (Statistic st : order) {
        const int k = int(std::find(std::begin(kStatistics), std::end(kStatistics), st) - std::begin(kStatistics));
        if (k < 5 && stats_[k]->isChecked() &&
            std::find(f.statistics.begin(), f.statistics.end(), st) == f.statistics.end())
            f.statistics.push_back(st);
    }
    f.bins = bins_->value();
    f.range = s(range_->text());
    f.times = s(times_->text());
    f.materials = s(materials_->text());
    f.diameter = s(diameter_->text());
    f.volume_shape = s(shape_->currentData().toString());
    f.volume = f.volume_shape.empty() ? "" : s(volume_->text());
    f.time = s(time_->text());
    f.species = s(species_->currentText());
    f.size_edges = s(size_edges_->text());
    f.cell_size = s(cell_size_->text());
    f.min_per_cell = min_per_cell_->value();
    return f;
}

QString AnalysisPanel::load_spec(const QString& path) {
    try {
        const std::vector<analysis::SpecEntry> entries = analysis::read_spec_file(path.toStdString());
        if (entries.empty()) throw std::runtime_error(path.toStdString() + ": the spec has no analysis");
        set_form(to_form(entries.front().request));
        set_message(
            QString("the form shows analysis 1 of %1 of %2").arg(entries.size()).arg(QFileInfo(path).fileName()),
            false);
        return {};
    } catch (const std::exception& e) {
        set_message(q(e.what()), true);
        return q(e.what());
    }
}

void AnalysisPanel::compute() {
    if (worker_) return;
    if (path_.isEmpty()) {
        show_error("open a results file first (Results panel)");
        emit computed(false);
        return;
    }
    analysis::Request r;
    try {
        r = to_request(form());
    } catch (const std::exception& e) {
        show_error(q(e.what()));
        emit computed(false);
        return;
    }
    set_message("computing...", false);
    compute_button_->setEnabled(false);
    const std::string path = path_.toStdString();
    // The analysis reads the file on the worker; the result comes back by a queued call, which
    // runs in the GUI thread before the thread's `finished` does.
    worker_ = QThread::create([this, path, r] {
        try {
            auto t = std::make_shared<const analysis::Table>(analysis::analyze(path, r));
            QMetaObject::invokeMethod(
                this, [this, t, r] { show_result(*t, r); }, Qt::QueuedConnection);
        } catch (const std::exception& e) {
            QMetaObject::invokeMethod(
                this, [this, m = q(e.what())] { show_error(m); }, Qt::QueuedConnection);
        }
    });
    connect(worker_, &QThread::finished, this, [this] {
        worker_->deleteLater();
        worker_ = nullptr;
        compute_button_->setEnabled(true);
        emit computed(ok_);
    });
    worker_->start();
}

void AnalysisPanel::show_error(const QString& text) {
    ok_ = false;
    set_message(text, true);
}

void AnalysisPanel::show_result(const analysis::Table& t, const analysis::Request& r) {
    ok_ = true;
    table_ = t;
    request_ = r;
    set_message(QString("%1 %2: %3 rows").arg(q(r.target), q(r.quantity)).arg(t.rows()), false);
    csv_button_->setEnabled(true);
    png_button_->setEnabled(true);
    // The table.
    table_view_->clear();
    table_view_->setColumnCount(int(t.names.size()));
    table_view_->setRowCount(int(t.rows()));
    QStringList header;
    for (std::size_t c = 0; c < t.names.size(); ++c)
        header << (t.units[c].empty() ? q(t.names[c]) : QString("%1 [%2]").arg(q(t.names[c]), q(t.units[c])));
    table_view_->setHorizontalHeaderLabels(header);
    for (std::size_t c = 0; c < t.columns.size(); ++c)
        for (std::size_t k = 0; k < t.rows(); ++k)
            table_view_->setItem(int(k), int(c), new QTableWidgetItem(QString::number(t.columns[c][k], 'g', 8)));
    table_view_->resizeColumnsToContents();
    // The times of a distribution, the last one shown.
    const bool distribution = is_distribution(t);
    times_of_table_ = distribution ? table_times(t) : std::vector<double>{};
    at_time_->blockSignals(true);
    at_time_->clear();
    for (double v : times_of_table_) at_time_->addItem(QString("t = %1 s").arg(v, 0, 'g', 6));
    at_time_->setCurrentIndex(at_time_->count() - 1);
    at_time_->blockSignals(false);
    at_label_->setVisible(distribution);
    at_time_->setVisible(distribution);
    draw_plot();
}

void AnalysisPanel::show_time(int index) { at_time_->setCurrentIndex(index); }

void AnalysisPanel::draw_plot() {
    chart_->removeAllSeries();
    for (QAbstractAxis* a : chart_->axes()) {
        chart_->removeAxis(a);
        delete a;
    }
    const bool distribution = is_distribution(table_);
    if (distribution && at_time_->currentIndex() < 0) return;
    const Plot p = distribution ? plot_distribution(table_, times_of_table_[at_time_->currentIndex()])
                                : plot_over_time(table_, request_);
    double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
    std::vector<QAbstractSeries*> series;
    for (const PlotSeries& ps : p.series) {
        auto* line = new QLineSeries;
        line->setName(q(ps.name));
        for (std::size_t k = 0; k < ps.x.size(); ++k) {
            line->append(ps.x[k], ps.y[k]);
            x0 = std::min(x0, ps.x[k]), x1 = std::max(x1, ps.x[k]);
            y0 = std::min(y0, ps.y[k]), y1 = std::max(y1, ps.y[k]);
        }
        if (p.histogram) {
            auto* area = new QAreaSeries(line);  // filled down to y = 0
            area->setName(line->name());
            area->setOpacity(0.8);
            series.push_back(area);
        } else {
            line->setPointsVisible(ps.x.size() < 60);  // a few frames: show where they are
            series.push_back(line);
        }
    }
    QValueAxis* ax = axis(q(p.x_title), x0, x1, false, false);
    // Counts from zero; values over time from zero too where they come near it anyway.
    QValueAxis* ay = axis(q(p.y_title), y0, y1, true, p.histogram || (y0 >= 0 && y0 <= 0.25 * y1));
    chart_->addAxis(ax, Qt::AlignBottom);
    chart_->addAxis(ay, Qt::AlignLeft);
    for (QAbstractSeries* x : series) {
        chart_->addSeries(x);
        x->attachAxis(ax);
        x->attachAxis(ay);
    }
    // No chart title (the message line names the analysis): the height goes to the plot, whose
    // y title must fit beside it.
    chart_->legend()->setVisible(series.size() > 1 || p.histogram);
}

void AnalysisPanel::set_message(const QString& text, bool error) {
    message_->setText(text);
    message_->setStyleSheet(error ? "color: #b00020;" : "");
}

QString AnalysisPanel::message() const { return message_->text(); }

bool AnalysisPanel::export_csv(const QString& path) {
    if (!ok_) return false;
    QFile f(path);
    const std::string text = table_csv(table_);
    if (!f.open(QIODevice::WriteOnly | QIODevice::Truncate) ||
        f.write(text.data(), qint64(text.size())) != qint64(text.size())) {
        set_message("cannot write " + path + ": " + f.errorString(), true);
        return false;
    }
    return true;
}

bool AnalysisPanel::export_png(const QString& path) {
    if (!ok_) return false;
    result_tabs_->setCurrentWidget(plot_page_);  // grab what is shown
    if (!chart_view_->grab().save(path, "PNG")) {
        set_message("cannot write " + path, true);
        return false;
    }
    return true;
}

}  // namespace kiesel::gui
