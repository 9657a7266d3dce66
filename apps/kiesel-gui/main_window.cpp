#include "main_window.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QDockWidget>
#include <QDoubleValidator>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QMenuBar>
#include <QMetaObject>
#include <QPlainTextEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QSlider>
#include <QSpinBox>
#include <QStatusBar>
#include <QTabWidget>
#include <QThread>
#include <QTimer>
#include <QToolBar>
#include <QVBoxLayout>
#include <cmath>
#include <filesystem>

#include "analysis_panel.hpp"
#include "kiesel/core/error.hpp"
#include "kiesel/io/results/frame_interpolation.hpp"
#include "kiesel/io/results/results_check.hpp"
#include "kiesel/io/results/results_summary.hpp"
#include "kiesel/io/scene/scene_reader.hpp"
#include "kiesel/run/run.hpp"
#include "scene_lines.hpp"

namespace kiesel::gui {

namespace {

QString q(const std::string& s) { return QString::fromStdString(s); }

QString eta_text(double seconds) {
    if (!(seconds >= 0) || !std::isfinite(seconds)) return "-";
    const long s = long(std::lround(seconds));
    return s >= 3600 ? QString("%1 h %2 min").arg(s / 3600).arg((s / 60) % 60)
                     : QString("%1 min %2 s").arg(s / 60).arg(s % 60);
}

}  // namespace

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
    setWindowTitle("Kiesel");
    build_ui();
    resize(1200, 760);
}

MainWindow::~MainWindow() {
    if (worker_) {
        control_->request_stop();
        control_->resume();
        worker_->wait();
    }
}

void MainWindow::build_ui() {
    view_ = new GlView(this);
    setCentralWidget(view_);
    connect(view_, &GlView::picked, this, [this](std::optional<Pick> p) { on_pick(p); });

    // The time bar.
    auto* bar = new QToolBar("Time", this);
    bar->setObjectName("time");
    addToolBar(Qt::BottomToolBarArea, bar);
    play_button_ = new QPushButton("Play", bar);
    play_button_->setCheckable(true);
    slider_ = new QSlider(Qt::Horizontal, bar);
    slider_->setRange(0, kSliderSteps);
    slider_->setEnabled(false);
    time_label_ = new QLabel("no results open", bar);
    time_label_->setMinimumWidth(260);
    interpolate_ = new QCheckBox("interpolate", bar);
    interpolate_->setChecked(true);
    interpolate_->setToolTip("Between saved frames show the linear interpolation (for display only)");
    follow_ = new QCheckBox("follow", bar);
    follow_->setToolTip("Re-read the file every half second and show the frames a running simulation adds");
    bar->addWidget(play_button_);
    bar->addWidget(slider_);
    bar->addWidget(time_label_);
    bar->addWidget(interpolate_);
    bar->addWidget(follow_);
    play_timer_ = new QTimer(this);
    play_timer_->setInterval(40);
    follow_timer_ = new QTimer(this);
    follow_timer_->setInterval(500);
    connect(slider_, &QSlider::valueChanged, this, [this] { show_frame_at_slider(); });
    connect(play_button_, &QPushButton::toggled, this, [this](bool on) {
        if (on && slider_->value() >= kSliderSteps) slider_->setValue(0);
        on ? play_timer_->start() : play_timer_->stop();
    });
    connect(play_timer_, &QTimer::timeout, this, [this] {
        // The whole file in 10 s of playing.
        const int next = std::min(kSliderSteps, slider_->value() + kSliderSteps / 250);
        slider_->setValue(next);
        if (next >= kSliderSteps) play_button_->setChecked(false);
    });
    connect(interpolate_, &QCheckBox::toggled, this, [this] { show_frame_at_slider(); });
    connect(follow_, &QCheckBox::toggled, this,
            [this](bool on) { on ? follow_timer_->start() : follow_timer_->stop(); });
    connect(follow_timer_, &QTimer::timeout, this, [this] { follow_tick(); });

    auto* tabs = new QTabWidget(this);
    // View tab.
    auto* view_tab = new QWidget(tabs);
    auto* vl = new QFormLayout(view_tab);
    quantity_box_ = new QComboBox(view_tab);
    for (const QuantityInfo& i : quantities()) quantity_box_->addItem(i.name, int(i.quantity));
    quantity_box_->setCurrentIndex(quantity_box_->findData(int(quantity_)));
    connect(quantity_box_, &QComboBox::currentIndexChanged, this,
            [this] { set_quantity(Quantity(quantity_box_->currentData().toInt())); });
    vl->addRow("colour by", quantity_box_);
    auto_limits_ = new QCheckBox("automatic (the frame's range)", view_tab);
    auto_limits_->setChecked(true);
    low_edit_ = new QLineEdit(view_tab);
    high_edit_ = new QLineEdit(view_tab);
    low_edit_->setValidator(new QDoubleValidator(low_edit_));
    high_edit_->setValidator(new QDoubleValidator(high_edit_));
    auto apply_limits = [this] {
        bool a = false, b = false;
        const double lo = low_edit_->text().toDouble(&a), hi = high_edit_->text().toDouble(&b);
        if (a && b && !auto_limits_->isChecked()) set_limits(lo, hi);
    };
    connect(low_edit_, &QLineEdit::editingFinished, this, apply_limits);
    connect(high_edit_, &QLineEdit::editingFinished, this, apply_limits);
    connect(auto_limits_, &QCheckBox::toggled, this, [this, apply_limits](bool on) {
        if (on)
            set_auto_limits();
        else
            apply_limits();
    });
    vl->addRow("limits", auto_limits_);
    vl->addRow("low", low_edit_);
    vl->addRow("high", high_edit_);
    cut_on_ = new QCheckBox("cut away beyond", view_tab);
    cut_axis_ = new QComboBox(view_tab);
    cut_axis_->addItems({"x", "y", "z"});
    cut_slider_ = new QSlider(Qt::Horizontal, view_tab);
    cut_slider_->setRange(0, 1000);
    cut_slider_->setValue(500);
    auto apply_cut = [this] {
        set_cut(cut_on_->isChecked(), cut_axis_->currentIndex(), cut_slider_->value() / 1000.0);
    };
    connect(cut_on_, &QCheckBox::toggled, this, apply_cut);
    connect(cut_axis_, &QComboBox::currentIndexChanged, this, apply_cut);
    connect(cut_slider_, &QSlider::valueChanged, this, apply_cut);
    auto* cut_row = new QHBoxLayout;
    cut_row->addWidget(cut_on_);
    cut_row->addWidget(cut_axis_);
    vl->addRow("cutting plane", cut_row);
    vl->addRow("", cut_slider_);
    show_walls_ = new QCheckBox("walls", view_tab);
    show_bonds_ = new QCheckBox("bonds", view_tab);
    show_box_ = new QCheckBox("domain", view_tab);
    show_volumes_ = new QCheckBox("volumes", view_tab);
    show_volumes_->setToolTip("The scene's named volumes (its `volumes` section) as wireframes");
    for (QCheckBox* c : {show_walls_, show_bonds_, show_box_, show_volumes_}) {
        c->setChecked(true);
        connect(c, &QCheckBox::toggled, this, [this] { refresh_draw_data(false); });
    }
    auto* show_row = new QHBoxLayout;
    show_row->addWidget(show_walls_);
    show_row->addWidget(show_bonds_);
    show_row->addWidget(show_box_);
    show_row->addWidget(show_volumes_);
    vl->addRow("show", show_row);
    wall_force_ = new QCheckBox("walls by force (second legend, left)", view_tab);
    connect(wall_force_, &QCheckBox::toggled, this, [this] { refresh_draw_data(false); });
    vl->addRow("colour", wall_force_);
    auto* views = new QGridLayout;
    const std::pair<const char*, StandardView> named[] = {
        {"front", StandardView::Front},  {"back", StandardView::Back}, {"left", StandardView::Left},
        {"right", StandardView::Right},  {"top", StandardView::Top},   {"bottom", StandardView::Bottom},
        {"iso", StandardView::Isometric}};
    int k = 0;
    for (const auto& [name, v] : named) {
        auto* b = new QPushButton(name, view_tab);
        connect(b, &QPushButton::clicked, this, [this, v = v] { view_->set_standard_view(v); });
        views->addWidget(b, k / 4, k % 4);
        ++k;
    }
    auto* fit = new QPushButton("fit", view_tab);
    connect(fit, &QPushButton::clicked, this, [this] { view_->fit(bounds_lo_, bounds_hi_); });
    views->addWidget(fit, 1, 3);
    vl->addRow("view", views);
    pick_text_ = new QPlainTextEdit(view_tab);
    pick_text_->setReadOnly(true);
    pick_text_->setPlaceholderText("click a particle or a wall");
    vl->addRow("picked", pick_text_);
    auto* export_button = new QPushButton("Export image...", view_tab);
    connect(export_button, &QPushButton::clicked, this, [this] {
        const QString path = QFileDialog::getSaveFileName(this, "Export image", "view.png", "Images (*.png *.jpg)");
        if (!path.isEmpty()) export_image(path);
    });
    vl->addRow("", export_button);
    vl->addRow("series", build_series_row(view_tab));
    tabs->addTab(view_tab, "View");

    // Results tab.
    auto* results_tab = new QWidget(tabs);
    auto* rl = new QVBoxLayout(results_tab);
    auto* open_button = new QPushButton("Open results...", results_tab);
    connect(open_button, &QPushButton::clicked, this, [this] {
        const QString path = QFileDialog::getOpenFileName(this, "Open results", {}, "Kiesel results (*.h5)");
        if (path.isEmpty()) return;
        const QString error = open_results(path);
        if (!error.isEmpty()) statusBar()->showMessage(error);
    });
    rl->addWidget(open_button);
    summary_ = new QPlainTextEdit(results_tab);
    summary_->setReadOnly(true);
    summary_->setLineWrapMode(QPlainTextEdit::NoWrap);
    QFont mono("monospace");
    mono.setStyleHint(QFont::Monospace);
    summary_->setFont(mono);
    rl->addWidget(summary_);
    tabs->addTab(results_tab, "Results");

    // Simulator tab.
    auto* sim_tab = new QWidget(tabs);
    auto* sl = new QFormLayout(sim_tab);
    scene_edit_ = new QLineEdit(sim_tab);
    auto* browse = new QPushButton("...", sim_tab);
    connect(browse, &QPushButton::clicked, this, [this] {
        const QString path = QFileDialog::getOpenFileName(this, "Scene", {}, "Scenes (*.yaml *.yml)");
        if (!path.isEmpty()) scene_edit_->setText(path);
    });
    auto* scene_row = new QHBoxLayout;
    scene_row->addWidget(scene_edit_);
    scene_row->addWidget(browse);
    sl->addRow("scene", scene_row);
    output_edit_ = new QLineEdit(sim_tab);
    output_edit_->setPlaceholderText("the scene's name + .h5");
    sl->addRow("results file", output_edit_);
    device_box_ = new QComboBox(sim_tab);
    device_box_->addItem("the scene's", "");
    device_box_->addItem("cpu", "cpu");
    device_box_->addItem("gpu", "gpu");
    device_box_->addItem("device-host", "device-host");
    sl->addRow("engine", device_box_);
    threads_box_ = new QSpinBox(sim_tab);
    threads_box_->setRange(0, 1024);
    threads_box_->setSpecialValueText("OpenMP's default");
    sl->addRow("threads", threads_box_);
    start_button_ = new QPushButton("Start", sim_tab);
    pause_button_ = new QPushButton("Pause", sim_tab);
    stop_button_ = new QPushButton("Stop", sim_tab);
    connect(start_button_, &QPushButton::clicked, this, [this] {
        start_run(
            {scene_edit_->text(), output_edit_->text(), device_box_->currentData().toString(), threads_box_->value()});
    });
    connect(pause_button_, &QPushButton::clicked, this, [this] { paused_ ? resume_run() : pause_run(); });
    connect(stop_button_, &QPushButton::clicked, this, [this] { stop_run(); });
    auto* buttons = new QHBoxLayout;
    buttons->addWidget(start_button_);
    buttons->addWidget(pause_button_);
    buttons->addWidget(stop_button_);
    sl->addRow("", buttons);
    progress_ = new QProgressBar(sim_tab);
    progress_->setRange(0, 1000);
    sl->addRow("progress", progress_);
    run_label_ = new QLabel("no run", sim_tab);
    run_label_->setWordWrap(true);
    sl->addRow("", run_label_);
    run_errors_ = new QPlainTextEdit(sim_tab);
    run_errors_->setReadOnly(true);
    run_errors_->setPlaceholderText("errors and warnings of the run");
    sl->addRow("messages", run_errors_);
    tabs->addTab(sim_tab, "Simulator");
    update_run_buttons();
    analysis_ = new AnalysisPanel(tabs);
    tabs->addTab(analysis_, "Analysis");

    // Scene tab: the editor; "Run" hands its saved file to the Simulator panel.
    scene_editor_ = new SceneEditor(tabs);
    tabs->addTab(scene_editor_, "Scene");
    connect(scene_editor_, &SceneEditor::run_requested, this, [this, sim_tab](const QString& path) {
        set_scene_path(path);
        tabs_->setCurrentWidget(sim_tab);
    });

    auto* dock = new QDockWidget("Panels", this);
    dock->setObjectName("panels");
    dock->setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetFloatable);
    dock->setWidget(tabs);
    dock->setMinimumWidth(380);
    addDockWidget(Qt::RightDockWidgetArea, dock);
    tabs_ = tabs;
    // The Analysis panel's plot wants room: the panels widen to at least 560 px while it shows.
    connect(tabs, &QTabWidget::currentChanged, this, [this, dock] {
        if (tabs_->currentWidget() == analysis_ && dock->width() < 560) resizeDocks({dock}, {560}, Qt::Horizontal);
    });

    QMenu* file = menuBar()->addMenu("&File");
    file->addAction("&Open results...", open_button, &QPushButton::click);
    file->addAction("&Export image...", export_button, &QPushButton::click);
    file->addSeparator();
    file->addAction("&Quit", this, &QWidget::close);
}

// --- results -------------------------------------------------------------------------------------

QString MainWindow::open_results(const QString& path) {
    try {
        auto reader = std::make_unique<io::ResultsReader>(path.toStdString());
        io::require_valid_static_data(*reader);  // as `kiesel info`: a file with bad radii or materials is refused
        reader_ = std::move(reader);
    } catch (const std::exception& e) {
        return q(e.what());
    }
    set_static_from_reader();
    summary_->setPlainText(q(io::summarize_results(*reader_)));
    analysis_->set_results(path);
    setWindowTitle("Kiesel - " + QFileInfo(path).fileName());
    fitted_ = false;
    slider_->setEnabled(reader_->frame_count() > 0);
    slider_->blockSignals(true);
    slider_->setValue(0);
    slider_->blockSignals(false);
    show_frame_at_slider();
    return {};
}

void MainWindow::set_static_from_reader() {
    particles_.radius = reader_->radius();
    particles_.material = reader_->material();
    walls_ = reader_->walls();
    bonds_ = reader_->bonds();
    material_names_.clear();
    for (const Material& m : reader_->materials()) material_names_.push_back(m.name);
    // The domain box is in the scene text only; a scene whose files (meshes, libraries) are gone
    // still opens, without the box.
    domain_.reset();
    volume_lines_.clear();
    try {
        const std::filesystem::path source = reader_->source_file_absolute().empty()
                                                 ? std::filesystem::path(reader_->source_file())
                                                 : std::filesystem::path(reader_->source_file_absolute());
        const Scene scene =
            io::parse_scene(reader_->scene_text(), reader_->source_file(), source.parent_path().string());
        if (scene.domain.enabled) domain_ = scene.domain;
        volume_lines_ = all_volume_lines(scene.volumes);
    } catch (const std::exception&) {
    }
}

std::size_t MainWindow::frame_count() const { return reader_ ? reader_->frame_count() : 0; }
void MainWindow::set_slider(int value) { slider_->setValue(value); }
int MainWindow::slider_value() const { return slider_->value(); }
void MainWindow::set_interpolate(bool on) { interpolate_->setChecked(on); }
void MainWindow::set_follow(bool on) { follow_->setChecked(on); }
QString MainWindow::summary_text() const { return summary_->toPlainText(); }

void MainWindow::follow_tick() {
    if (!reader_) return;
    const std::size_t before = reader_->frame_count();
    const bool at_end = slider_->value() >= kSliderSteps;
    try {
        reader_->refresh();
    } catch (const std::exception& e) {
        statusBar()->showMessage(q(e.what()));
        return;
    }
    if (reader_->frame_count() == before) return;
    summary_->setPlainText(q(io::summarize_results(*reader_)));
    slider_->setEnabled(true);
    // At the end: stay there and show the newest frame; elsewhere the same time stays shown.
    if (at_end || before == 0) {
        slider_->blockSignals(true);
        slider_->setValue(kSliderSteps);
        slider_->blockSignals(false);
    }
    show_frame_at_slider();
}

void MainWindow::show_frame_at_slider() {
    if (!reader_ || reader_->frame_count() == 0) return;
    const std::vector<double> times = reader_->times();
    const double t0 = times.front(), t1 = times.back();
    const double s = double(slider_->value()) / kSliderSteps;
    double t = t0 + s * (t1 - t0);
    if (slider_->value() >= kSliderSteps) t = t1;  // exactly the last frame, whatever the rounding
    try {
        std::size_t k = 0;
        while (k + 1 < times.size() && times[k + 1] <= t) ++k;
        if (!interpolate_->isChecked()) {
            // The nearest saved frame.
            if (k + 1 < times.size() && times[k + 1] - t < t - times[k]) ++k;
            show_frame(reader_->read_frame(k));
        } else {
            show_frame(io::interpolate_frame(*reader_, t));
        }
        const bool saved = std::find(times.begin(), times.end(), frame_.time) != times.end();
        time_label_->setText(QString("t = %1 s  (frame %2 of %3%4)")
                                 .arg(frame_.time, 0, 'g', 6)
                                 .arg(k + 1)
                                 .arg(times.size())
                                 .arg(saved ? "" : ", interpolated"));
    } catch (const std::exception& e) {
        statusBar()->showMessage(q(e.what()));
    }
}

void MainWindow::show_frame(const Frame& f) {
    frame_ = f;
    refresh_draw_data(!fitted_);
    fitted_ = true;
    if (pick_) on_pick(pick_);  // the picked item's values at the new time
    emit frame_shown();
}

void MainWindow::refresh_draw_data(bool refit) {
    auto d = std::make_shared<DrawData>();
    const std::vector<double> values = particle_values(quantity_, frame_, particles_);
    if (!fixed_limits_) {
        const Range r = value_range(values, frame_.active);
        colors_.set_limits(r.low, r.high);
        low_edit_->setText(QString::number(r.low, 'g', 6));
        high_edit_->setText(QString::number(r.high, 'g', 6));
    }
    d->colors = colors_;
    const QuantityInfo& qi = info(quantity_);
    d->legend_title = *qi.unit ? QString("%1 (%2)").arg(qi.name, qi.unit) : QString(qi.name);
    d->walls = pack_walls(walls_, frame_.walls);
    if (refit || !cut_.enabled) frame_bounds(frame_, particles_, d->walls, bounds_lo_, bounds_hi_);
    std::optional<DomainLines> box;  // at the frame's time: a periodic box strains
    if (domain_) box = domain_lines(*domain_, frame_.time);
    if (box && (refit || !cut_.enabled))
        for (int a = 0; a < 3; ++a) {
            bounds_lo_[a] = std::min(bounds_lo_[a], box->lo[a]);
            bounds_hi_[a] = std::max(bounds_hi_[a], box->hi[a]);
        }
    d->cut = cut_;
    d->particles = pack_instances(frame_, particles_, values, colors_, cut_);
    if (!show_walls_->isChecked()) d->walls = WallMesh{{}, {0}};
    if (show_bonds_->isChecked()) d->bonds = bond_lines(bonds_, frame_);
    if (show_box_->isChecked() && box) d->box = std::move(box->solid), d->box_periodic = std::move(box->periodic);
    if (show_volumes_->isChecked()) d->volumes = volume_lines_;
    if (wall_force_->isChecked() && !walls_.empty()) {
        const std::vector<double> force = wall_force_magnitudes(frame_, walls_.size());
        const Range r = magnitude_range(force);
        d->wall_map = ColorMap(r.low, r.high);
        for (double f : force) d->wall_colors.push_back(d->wall_map.color(f));
        d->wall_legend_title = "wall force (N)";
    }
    if (refit) view_->fit(bounds_lo_, bounds_hi_);
    view_->set_data(std::move(d));
}

void MainWindow::set_quantity(Quantity q) {
    quantity_ = q;
    const int index = quantity_box_->findData(int(q));
    if (quantity_box_->currentIndex() != index) {
        quantity_box_->blockSignals(true);
        quantity_box_->setCurrentIndex(index);
        quantity_box_->blockSignals(false);
    }
    refresh_draw_data(false);
}

void MainWindow::set_limits(double low, double high) {
    fixed_limits_ = true;
    colors_.set_limits(low, high);
    auto_limits_->blockSignals(true);
    auto_limits_->setChecked(false);
    auto_limits_->blockSignals(false);
    low_edit_->setText(QString::number(low, 'g', 6));
    high_edit_->setText(QString::number(high, 'g', 6));
    refresh_draw_data(false);
}

void MainWindow::set_auto_limits() {
    fixed_limits_ = false;
    auto_limits_->blockSignals(true);
    auto_limits_->setChecked(true);
    auto_limits_->blockSignals(false);
    refresh_draw_data(false);
}

void MainWindow::set_cut(bool enabled, int axis, double fraction) {
    // The panel shows what a script set.
    for (QWidget* c : std::initializer_list<QWidget*>{cut_on_, cut_axis_, cut_slider_}) c->blockSignals(true);
    cut_on_->setChecked(enabled);
    cut_axis_->setCurrentIndex(axis);
    cut_slider_->setValue(int(std::lround(fraction * 1000)));
    for (QWidget* c : std::initializer_list<QWidget*>{cut_on_, cut_axis_, cut_slider_}) c->blockSignals(false);
    cut_.enabled = enabled;
    cut_.normal = Vec3{axis == 0 ? 1.0 : 0.0, axis == 1 ? 1.0 : 0.0, axis == 2 ? 1.0 : 0.0};
    cut_.offset = bounds_lo_[axis] + fraction * (bounds_hi_[axis] - bounds_lo_[axis]);
    refresh_draw_data(false);
}

void MainWindow::on_pick(const std::optional<Pick>& p) {
    pick_ = p;
    if (!p) {
        pick_text_->setPlainText("nothing there");
        return;
    }
    pick_text_->setPlainText(q(p->kind == Pick::Kind::Particle
                                   ? describe_particle(p->index, frame_, particles_, material_names_)
                                   : describe_wall(p->index, walls_, frame_)));
}

QString MainWindow::picked_text() const { return pick_text_->toPlainText(); }

bool MainWindow::export_image(const QString& path) { return view_->grabFramebuffer().save(path); }

// --- simulator -----------------------------------------------------------------------------------

void MainWindow::start_run(const RunRequest& request) {
    if (worker_) return;
    run_error_.clear();
    run_errors_->clear();
    run_status_ = "starting";
    run_label_->setText("reading the scene...");
    progress_->setValue(0);
    paused_ = false;
    control_ = std::make_shared<run::RunControl>();
    {
        std::lock_guard lock(live_mutex_);
        live_frame_.reset();
    }
    run::RunOptions options;
    options.output = request.output.toStdString();
    options.device = request.device.toStdString();
    options.threads = request.threads;
    const std::string scene = request.scene.toStdString();
    auto control = control_;
    // The Run is made and executed in the worker (constructing the engine may take a while); it
    // talks to this window only by queued calls, which run in the GUI thread.
    worker_ = QThread::create([this, scene, options, control] {
        auto post = [this](auto f) { QMetaObject::invokeMethod(this, std::move(f), Qt::QueuedConnection); };
        auto fail = [&](const QString& text, const QString& output) {
            post([this, text, output] { on_run_done(false, text, output); });
        };
        std::string output;
        try {
            run::RunSetup setup = run::setup_run(scene, options);
            output = setup.plan.output;
            QStringList warnings;
            for (const std::string& w : setup.warnings) warnings << "warning: " + q(w);
            // The static data of the live view: the scene's particles, walls and bonds.
            StaticParticles sp;
            for (const ParticleInit& p : setup.scene.particles) {
                sp.radius.push_back(p.radius);
                sp.material.push_back(p.material);
            }
            std::vector<std::string> names;
            for (const Material& m : setup.scene.materials) names.push_back(m.name);
            std::optional<Domain> domain;
            if (setup.scene.domain.enabled) domain = setup.scene.domain;
            post([this, sp, walls = setup.scene.walls, bonds = setup.scene.bonds, names, domain, warnings,
                  volumes = all_volume_lines(setup.scene.volumes)] {
                reader_.reset();
                particles_ = sp;
                walls_ = walls;
                bonds_ = bonds;
                material_names_ = names;
                domain_ = domain;
                volume_lines_ = volumes;
                fitted_ = false;
                slider_->setEnabled(false);
                for (const QString& w : warnings) run_errors_->appendPlainText(w);
                summary_->setPlainText("a run is going on; its summary comes when it ends");
            });
            run::Run job(std::move(setup));
            run::RunCallbacks callbacks;
            callbacks.on_frame = [this](const Frame& f) {
                {
                    std::lock_guard lock(live_mutex_);
                    live_frame_ = f;  // a copy: the engine goes on at once
                }
                if (!live_posted_.exchange(true))
                    QMetaObject::invokeMethod(
                        this, [this] { on_run_frame(); }, Qt::QueuedConnection);
            };
            callbacks.on_progress = [this, post](const run::Progress& p, bool) {
                const std::uint64_t contacts = p.stats.contacts_pp + p.stats.contacts_pw;
                post([this, p, contacts] {
                    on_run_progress(p.time, p.end_time, p.step, p.first_step, p.last_step, p.loop_seconds, contacts);
                });
            };
            callbacks.progress_interval = std::chrono::milliseconds(100);
            callbacks.on_warning = [post, this](const std::string& w) {
                post([this, w = q(w)] { run_errors_->appendPlainText("warning: " + w); });
            };
            callbacks.on_pause = [post, this](const run::Progress&) {
                post([this] { run_label_->setText(run_label_->text() + "  (paused)"); });
            };
            const run::RunSummary summary = job.execute(*control, callbacks);
            const QString text = q(run::summary_text(summary));
            const bool completed = summary.completed;
            post([this, completed, text, output] { on_run_done(completed, text, q(output)); });
        } catch (const run::SetupError& e) {
            // The CLI's lines: every problem, with file, line and field.
            QString text;
            for (const std::string& m : e.errors()) text += "error: " + q(m) + "\n";
            fail(text, {});
        } catch (const run::RunFailure& e) {
            QString text = "error: " + q(e.what()) + "\n";
            const auto& out = e.outcome();
            if (out.last_good_state)
                text += QString("saved the last good state, t = %1 s (step %2), as the last frame\n")
                            .arg(out.last_good_state->time)
                            .arg(out.last_good_state->step);
            text += QString("the results file %1 holds the %2 frames saved before the error\n")
                        .arg(q(out.output))
                        .arg(out.frames_written);
            fail(text, q(out.output));
        } catch (const std::exception& e) {
            fail("error: " + q(e.what()) + "\n", {});
        }
    });
    connect(worker_, &QThread::finished, this, [this] {
        worker_->deleteLater();
        worker_ = nullptr;
        update_run_buttons();
        emit run_finished(run_error_.isEmpty() && run_status_ == "completed");
    });
    worker_->start();
    update_run_buttons();
}

void MainWindow::pause_run() {
    if (!worker_) return;
    paused_ = true;
    control_->pause();
    pause_button_->setText("Resume");
}

void MainWindow::resume_run() {
    if (!worker_) return;
    paused_ = false;
    control_->resume();
    pause_button_->setText("Pause");
}

void MainWindow::stop_run() {
    if (!worker_) return;
    control_->request_stop();
    control_->resume();  // a paused run wakes up to stop
}

void MainWindow::on_run_frame() {
    live_posted_ = false;
    std::optional<Frame> f;
    {
        std::lock_guard lock(live_mutex_);
        f.swap(live_frame_);
    }
    if (!f || reader_) return;  // a file opened meanwhile wins
    show_frame(*f);
    time_label_->setText(QString("t = %1 s  (live)").arg(f->time, 0, 'g', 6));
}

void MainWindow::on_run_progress(double time, double end, std::uint64_t step, std::uint64_t first, std::uint64_t last,
                                 double loop_seconds, std::uint64_t contacts) {
    const double done = last > first ? double(step - first) / double(last - first) : 1.0;
    progress_->setValue(int(std::lround(1000 * done)));
    const double eta = done > 0 ? loop_seconds * (1 - done) / done : -1;
    run_status_ = "running";
    run_label_->setText(QString("t = %1 of %2 s, step %3 of %4\ncontacts: %5   ETA: %6%7")
                            .arg(time, 0, 'g', 6)
                            .arg(end, 0, 'g', 6)
                            .arg(step)
                            .arg(last)
                            .arg(contacts)
                            .arg(eta_text(eta))
                            .arg(paused_ ? "  (paused)" : ""));
}

void MainWindow::on_run_done(bool ok, const QString& message, const QString& output) {
    if (ok) {
        run_status_ = "completed";
        run_errors_->appendPlainText(message);
    } else if (message.startsWith("error")) {
        run_status_ = "failed";
        run_error_ = message;
        run_errors_->appendPlainText(message);
    } else {
        run_status_ = "stopped";
        run_errors_->appendPlainText(message);
    }
    run_label_->setText(run_label_->text().split('\n').first() + "\n" + run_status_);
    // The results file of the run, for the slider and the summary.
    if (!output.isEmpty() && std::filesystem::exists(output.toStdString())) {
        const QString error = open_results(output);
        if (!error.isEmpty()) run_errors_->appendPlainText(error);
        set_slider(kSliderSteps);
    }
}

void MainWindow::update_run_buttons() {
    const bool running = worker_ != nullptr;
    start_button_->setEnabled(!running);
    pause_button_->setEnabled(running);
    stop_button_->setEnabled(running);
    if (!running) pause_button_->setText("Pause");
}

void MainWindow::show_panel(int index) { tabs_->setCurrentIndex(index); }
void MainWindow::set_scene_path(const QString& path) { scene_edit_->setText(path); }
void MainWindow::show_scene_editor() { tabs_->setCurrentWidget(scene_editor_); }
void MainWindow::show_analysis_panel() { tabs_->setCurrentWidget(analysis_); }

QString MainWindow::run_status() const { return run_status_; }
QString MainWindow::run_error() const { return run_error_; }

}  // namespace kiesel::gui
