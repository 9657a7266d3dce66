#pragma once
// The Analysis panel: any analyser of the analysis library (docs/analysis.md) with its filters,
// over the open results file, computed on a worker thread (the window stays live), shown as a
// Qt Charts plot (lines over time, or the histogram at one time) and as a table, and exported
// as CSV (the format of `kiesel analyze`) or PNG. The form's parsing and the plot data are plain
// C++ (analysis_form.hpp, analysis_plot.hpp); this is the widgets. Every action is a public
// method, so that the tests script it as a user would.
#include <QString>
#include <QWidget>
#include <vector>

#include "analysis_form.hpp"
#include "kiesel/analysis/analysis.hpp"

class QChart;
class QChartView;
class QCheckBox;
class QComboBox;
class QFormLayout;
class QLabel;
class QLineEdit;
class QPushButton;
class QScrollArea;
class QSpinBox;
class QTableWidget;
class QTabWidget;
class QThread;

namespace kiesel::gui {

class AnalysisPanel : public QWidget {
    Q_OBJECT
public:
    explicit AnalysisPanel(QWidget* parent = nullptr);
    ~AnalysisPanel() override;  // waits for a computation going on

    // The file analyses run on ("" = none); its materials, volumes and walls become the hints.
    void set_results(const QString& path);
    QString results() const { return path_; }

    void set_form(const AnalysisForm& form);  // the fields show `form`
    AnalysisForm form() const;                // what the fields hold
    // Fills the form with the first analysis of a `kiesel analyze` spec file; "" or the error.
    QString load_spec(const QString& path);

    // Runs the form's analysis on the worker thread; `computed` says when it is done. A form that
    // does not parse, or no file, fails at once (with `computed(false)`).
    void compute();
    bool busy() const { return worker_ != nullptr; }
    // The last result: its request and table ("" message), or the error in the message line.
    const analysis::Table& table() const { return table_; }
    const analysis::Request& request() const { return request_; }
    QString message() const;
    bool ok() const { return ok_; }

    // A distribution: show the histogram at the index-th time of the table (default the last).
    void show_time(int index);
    QChartView* chart_view() const { return chart_view_; }

    bool export_csv(const QString& path);  // the table, as `kiesel analyze --format csv`
    bool export_png(const QString& path);  // the chart as shown

signals:
    void computed(bool ok);

private:
    void build_ui();
    void fill_quantities();
    void fill_components();
    void update_rows();
    void show_result(const analysis::Table& t, const analysis::Request& r);
    void show_error(const QString& text);
    void draw_plot();
    void set_message(const QString& text, bool error);

    QString path_;
    // The form.
    QComboBox* target_ = nullptr;
    QComboBox* quantity_ = nullptr;
    QComboBox* component_ = nullptr;
    QSpinBox* wall_ = nullptr;
    QComboBox* mode_ = nullptr;
    QCheckBox* stats_[5] = {};  // mean, min, max, sum, count
    QSpinBox* bins_ = nullptr;
    QLineEdit* range_ = nullptr;
    QLineEdit* times_ = nullptr;
    QLineEdit* materials_ = nullptr;
    QLineEdit* diameter_ = nullptr;
    QComboBox* shape_ = nullptr;
    QLineEdit* volume_ = nullptr;
    QLineEdit* time_ = nullptr;
    QComboBox* species_ = nullptr;
    QLineEdit* size_edges_ = nullptr;
    QLineEdit* cell_size_ = nullptr;
    QSpinBox* min_per_cell_ = nullptr;
    QFormLayout* rows_ = nullptr;
    QScrollArea* scroll_ = nullptr;
    QWidget *wall_row_ = nullptr, *stats_row_ = nullptr, *bins_row_ = nullptr, *species_row_ = nullptr,
            *cells_row_ = nullptr;
    QString volume_names_;                               // the scene's, for the hint
    std::vector<analysis::Statistic> statistics_order_;  // of the form last set
    // The result.
    QPushButton* compute_button_ = nullptr;
    QPushButton* csv_button_ = nullptr;
    QPushButton* png_button_ = nullptr;
    QLabel* message_ = nullptr;
    QTabWidget* result_tabs_ = nullptr;
    QWidget* plot_page_ = nullptr;
    QComboBox* at_time_ = nullptr;
    QLabel* at_label_ = nullptr;
    QChart* chart_ = nullptr;
    QChartView* chart_view_ = nullptr;
    QTableWidget* table_view_ = nullptr;

    QThread* worker_ = nullptr;
    analysis::Table table_;
    analysis::Request request_;
    std::vector<double> times_of_table_;
    bool ok_ = false;
};

}  // namespace kiesel::gui
