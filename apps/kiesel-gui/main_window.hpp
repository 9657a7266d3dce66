#pragma once
// The main window: the 3D view in the middle, a tab panel beside it (View: colouring, limits,
// cutting plane, standard views, the picked item; Results: the file's `kiesel info` summary;
// Simulator: engine, threads, start/pause/stop of a run through the run library), and the time
// bar below (slider, play, follow a file that is still being written). Every action of the panels
// is also a public method, so that the tests script the window as a user would.
#include <QMainWindow>
#include <QString>
#include <atomic>
#include <memory>
#include <mutex>
#include <optional>

#include "gl_view.hpp"
#include "kiesel/core/frame.hpp"
#include "kiesel/io/results/results_reader.hpp"
#include "kiesel/run/run_control.hpp"
#include "scene_editor.hpp"
#include "view_data.hpp"

class QCheckBox;
class QComboBox;
class QLabel;
class QLineEdit;
class QPlainTextEdit;
class QProgressBar;
class QPushButton;
class QSlider;
class QSpinBox;
class QTabWidget;
class QThread;
class QTimer;

namespace kiesel::gui {

class AnalysisPanel;

// What the Simulator panel asks for.
struct RunRequest {
    QString scene;   // scene file
    QString output;  // results file; "" = next to the scene (the CLI's default)
    QString device;  // cpu | gpu | device-host; "" = the scene's
    int threads = 0;
};

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    explicit MainWindow(QWidget* parent = nullptr);
    ~MainWindow() override;

    GlView* view() const { return view_; }
    void show_panel(int index);  // 0 View, 1 Results, 2 Simulator
    void set_scene_path(const QString& path);
    SceneEditor* scene_editor() const { return scene_editor_; }  // the Scene panel (scene_editor.hpp)
    void show_scene_editor();
    AnalysisPanel* analysis_panel() const { return analysis_; }  // the Analysis tab (analysis_panel.hpp)
    void show_analysis_panel();

    // Results. open_results returns "" or the reader's error (file, field and why).
    QString open_results(const QString& path);
    std::size_t frame_count() const;
    void set_slider(int value);  // 0 .. kSliderSteps over the file's time range
    int slider_value() const;
    static constexpr int kSliderSteps = 1000;
    double current_time() const { return frame_.time; }
    const Frame& current_frame() const { return frame_; }
    void set_interpolate(bool on);
    void set_follow(bool on);
    void follow_tick();  // what the follow timer does: refresh the file, show new frames
    QString summary_text() const;

    // Colouring and the view.
    void set_quantity(Quantity q);
    void set_limits(double low, double high);  // fixed limits
    void set_auto_limits();
    const ColorMap& colors() const { return colors_; }
    void set_cut(bool enabled, int axis, double fraction);  // fraction of the box along the axis
    QString picked_text() const;
    bool export_image(const QString& path);
    // View extras (main_window_series.cpp): walls coloured by the magnitude of their force; the
    // image series of the saved frames from t0 to t1 (every k-th) as dir/frame_00000.png ...,
    // and a video of it by ffmpeg where `video` is not "" (returns "" or what went wrong).
    void set_wall_force_coloring(bool on);
    void set_show_volumes(bool on);
    QString export_series(const QString& dir, double t0, double t1, int every, const QString& video = {});
    static QString ffmpeg_path();  // "" where ffmpeg is not on PATH

    // Simulator.
    void start_run(const RunRequest& request);
    void pause_run();
    void resume_run();
    void stop_run();
    bool run_active() const { return worker_ != nullptr; }
    QString run_status() const;
    QString run_error() const;

signals:
    void run_finished(bool ok);  // after a completed run (true), a stop or a failure (false)
    void frame_shown();

private:
    void build_ui();
    void show_frame_at_slider();
    void show_frame(const Frame& f);
    void refresh_draw_data(bool refit);
    void set_static_from_reader();
    void on_pick(const std::optional<Pick>& pick);
    void on_run_frame();
    void on_run_progress(double time, double end, std::uint64_t step, std::uint64_t first, std::uint64_t last,
                         double loop_seconds, std::uint64_t contacts);
    void on_run_done(bool ok, const QString& message, const QString& output);
    void update_run_buttons();
    QWidget* build_series_row(QWidget* parent);  // main_window_series.cpp

    GlView* view_ = nullptr;
    // View panel.
    QComboBox* quantity_box_ = nullptr;
    QCheckBox* auto_limits_ = nullptr;
    QLineEdit* low_edit_ = nullptr;
    QLineEdit* high_edit_ = nullptr;
    QCheckBox* cut_on_ = nullptr;
    QComboBox* cut_axis_ = nullptr;
    QSlider* cut_slider_ = nullptr;
    QCheckBox* show_walls_ = nullptr;
    QCheckBox* show_bonds_ = nullptr;
    QCheckBox* show_box_ = nullptr;
    QCheckBox* show_volumes_ = nullptr;
    QCheckBox* wall_force_ = nullptr;
    QPlainTextEdit* pick_text_ = nullptr;
    // Results.
    QPlainTextEdit* summary_ = nullptr;
    QSlider* slider_ = nullptr;
    QLabel* time_label_ = nullptr;
    QPushButton* play_button_ = nullptr;
    QCheckBox* interpolate_ = nullptr;
    QCheckBox* follow_ = nullptr;
    QTimer* play_timer_ = nullptr;
    QTimer* follow_timer_ = nullptr;
    // Simulator.
    QLineEdit* scene_edit_ = nullptr;
    QLineEdit* output_edit_ = nullptr;
    QComboBox* device_box_ = nullptr;
    QSpinBox* threads_box_ = nullptr;
    QPushButton* start_button_ = nullptr;
    QPushButton* pause_button_ = nullptr;
    QPushButton* stop_button_ = nullptr;
    QProgressBar* progress_ = nullptr;
    QLabel* run_label_ = nullptr;
    QPlainTextEdit* run_errors_ = nullptr;
    QTabWidget* tabs_ = nullptr;
    SceneEditor* scene_editor_ = nullptr;
    AnalysisPanel* analysis_ = nullptr;

    std::unique_ptr<io::ResultsReader> reader_;
    Frame frame_;  // shown
    StaticParticles particles_;
    std::vector<WallSpec> walls_;
    std::vector<BondSpec> bonds_;
    std::vector<std::string> material_names_;
    std::optional<Domain> domain_;
    std::vector<float> volume_lines_;  // the scene's named volumes as wireframes (static: made once)
    Quantity quantity_ = Quantity::Speed;
    ColorMap colors_;
    bool fixed_limits_ = false;
    CutPlane cut_;
    Vec3 bounds_lo_{0, 0, 0}, bounds_hi_{1, 1, 1};
    std::optional<Pick> pick_;
    bool fitted_ = false;

    // The run: the worker thread, its control, and the newest frame it handed over.
    QThread* worker_ = nullptr;
    std::shared_ptr<run::RunControl> control_;  // one per run (a stop request stays set)
    std::mutex live_mutex_;
    std::optional<Frame> live_frame_;
    std::atomic<bool> live_posted_{false};
    bool paused_ = false;
    QString run_error_;
    QString run_status_;
};

}  // namespace kiesel::gui
