#pragma once
// The Scene panel (docs/gui.md, "Scene editor"): a tree of the scene's sections and items
// (simulation, materials, interactions, models, particle blocks, walls and their motion, domain,
// inflows, ...), a form for the selected one (each key with its unit, default and constraint; a
// model's parameters from the catalogue), the scene's YAML text, the reader's check, the
// Rayleigh time-step recommendation, load and save. The document and every rule live in
// SceneDocument (no Qt); this widget shows it. Every action is a public method so that the tests
// script it.
#include <QString>
#include <QWidget>

#include "scene_document.hpp"

class QComboBox;
class QFormLayout;
class QLabel;
class QPlainTextEdit;
class QTabWidget;
class QTableWidget;
class QTreeWidget;
class QTreeWidgetItem;

namespace kiesel::gui {

class SceneEditor : public QWidget {
    Q_OBJECT
public:
    explicit SceneEditor(QWidget* parent = nullptr);

    SceneDocument& document() { return doc_; }
    // "" or the message (the reader's when the scene does not read; it is loaded all the same).
    QString load(const QString& path);
    void new_scene(const QString& path);
    QString save(const QString& path = {});  // "" = the document's path
    // Edits as the form makes them: "" or why not; the tree, form and text follow.
    QString set_value(const QString& path, const QString& value);
    QString set_model_parameter(const QString& entry, const QString& parameter, const QString& value);
    // The scene reader's check: "" or its message, which the messages box shows.
    QString check();
    QString messages() const;
    // simulation.time_step := the largest step the checks accept (0.2 T_R, 3 digits, rounded down).
    QString use_recommended_time_step();
    QString time_step_text() const;  // what the recommendation label says
    // Select the tree item of `path` ("materials[0]", "models.particle_particle"); false if none.
    bool select(const QString& path);
    QString selected_path() const { return selected_; }
    // The form's parameter table of the selected model entry: rows of name, value, unit, default,
    // constraint, separated by tabs (what the tests compare with the catalogue).
    QStringList parameter_rows() const;
    // Saves the scene (asks for a name when it has none) and hands it to the Simulator panel.
    void run_scene();

signals:
    void run_requested(const QString& scene_path);

private:
    void refresh();  // tree, form, text, labels from the document
    void rebuild_tree();
    void rebuild_form();
    void show_message(const QString& text);
    QString after_edit(const std::string& error);

    SceneDocument doc_;
    QString selected_;
    QLabel* file_label_ = nullptr;
    QLabel* step_label_ = nullptr;
    QTreeWidget* tree_ = nullptr;
    QWidget* form_host_ = nullptr;
    QTableWidget* parameters_ = nullptr;  // of the selected model (nullptr when none)
    QPlainTextEdit* text_ = nullptr;
    QPlainTextEdit* messages_ = nullptr;
    QTabWidget* views_ = nullptr;
};

}  // namespace kiesel::gui
