#include "scene_editor.hpp"

#include <QComboBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QScrollArea>
#include <QSplitter>
#include <QTabWidget>
#include <QTableWidget>
#include <QTimer>
#include <QTreeWidget>
#include <QTreeWidgetItemIterator>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <functional>

#include <fmt/format.h>

#include "scene_fields.hpp"

namespace kiesel::gui {

namespace {

QString q(const std::string& s) { return QString::fromStdString(s); }
std::string s(const QString& t) { return t.toStdString(); }

constexpr catalog::Family kFamilies[] = {catalog::Family::ParticleParticle, catalog::Family::ParticleWall,
                                         catalog::Family::ExternalField, catalog::Family::SolidBond};

// A list or map that the tree shows as an item of its own (it holds maps), rather than as one
// line of the form.
bool is_branch(const YAML::Node& n) {
    if (n.IsMap()) return true;
    if (!n.IsSequence()) return false;
    for (const auto& e : n)
        if (e.IsMap()) return true;
    return false;
}

// How the tree names a list item: its name, else its first key ("lattice", "plane").
std::string item_label(const YAML::Node& n) {
    if (n.IsScalar()) return n.Scalar();
    if (!n.IsMap()) return "";
    if (n["name"] && n["name"].IsScalar()) return n["name"].Scalar();
    if (n["materials"] && n["materials"].IsSequence()) {
        std::string m;
        for (const auto& e : n["materials"]) m += (m.empty() ? "" : " + ") + (e.IsScalar() ? e.Scalar() : "?");
        return m;
    }
    return n.begin() != n.end() ? n.begin()->first.as<std::string>() : "";
}

// A model entry: models.<family> when it is one model, or an item of its list.
std::optional<catalog::Family> model_family(const std::string& path, const SceneDocument& doc) {
    std::vector<PathStep> steps;
    try {
        steps = parse_path(path);
    } catch (const std::exception&) {
        return std::nullopt;
    }
    if (steps.size() < 2 || steps[0].key != "models") return std::nullopt;
    for (catalog::Family f : kFamilies)
        if (catalog::family_name(f) == steps[1].key) {
            if (steps.size() == 2 && !doc.node(path).IsSequence()) return f;
            if (steps.size() == 3 && steps[2].key.empty()) return f;
        }
    return std::nullopt;
}

// x rounded down to 3 significant digits: a step typed from it never exceeds the limit.
double floor3(double x) {
    if (!(x > 0) || !std::isfinite(x)) return x;
    const double scale = std::pow(10.0, std::floor(std::log10(x)) - 2);
    return std::floor(x / scale) * scale;
}

}  // namespace

SceneEditor::SceneEditor(QWidget* parent) : QWidget(parent) {
    auto* layout = new QVBoxLayout(this);
    auto* buttons = new QGridLayout;  // two rows: the panel stays as narrow as the others
    auto* new_button = new QPushButton("New", this);
    auto* load_button = new QPushButton("Load...", this);
    auto* save_button = new QPushButton("Save", this);
    auto* save_as_button = new QPushButton("Save as...", this);
    auto* check_button = new QPushButton("Check", this);
    auto* run_button = new QPushButton("Run", this);
    check_button->setToolTip("Read the scene with the scene reader, as kiesel run does");
    run_button->setToolTip("Save the scene and put it in the Simulator panel");
    int k = 0;
    for (QPushButton* b : {new_button, load_button, save_button, save_as_button, check_button, run_button}) {
        buttons->addWidget(b, k / 3, k % 3);
        ++k;
    }
    layout->addLayout(buttons);
    connect(new_button, &QPushButton::clicked, this, [this] {
        const QString path = QFileDialog::getSaveFileName(this, "New scene", "scene.yaml", "Scenes (*.yaml *.yml)");
        if (!path.isEmpty()) new_scene(path);
    });
    connect(load_button, &QPushButton::clicked, this, [this] {
        const QString path = QFileDialog::getOpenFileName(this, "Load scene", {}, "Scenes (*.yaml *.yml)");
        if (!path.isEmpty()) load(path);
    });
    auto save_as = [this] {
        const QString path = QFileDialog::getSaveFileName(this, "Save scene", q(doc_.path()), "Scenes (*.yaml *.yml)");
        if (!path.isEmpty()) save(path);
    };
    connect(save_button, &QPushButton::clicked, this, [this, save_as] {
        if (doc_.path().empty())
            save_as();
        else
            save();
    });
    connect(save_as_button, &QPushButton::clicked, this, save_as);
    connect(check_button, &QPushButton::clicked, this, [this] { check(); });
    connect(run_button, &QPushButton::clicked, this, [this] { run_scene(); });

    file_label_ = new QLabel("no scene: New or Load...", this);
    file_label_->setWordWrap(true);
    layout->addWidget(file_label_);
    auto* step_row = new QHBoxLayout;
    step_label_ = new QLabel(this);
    step_label_->setWordWrap(true);
    step_label_->setToolTip(
        "T_R = pi R sqrt(rho / G) / (0.1631 nu + 0.8766), G = E / (2 (1 + nu)), the smallest over the particles "
        "at the start; the scene checks warn above 0.2 T_R");
    auto* use_step = new QPushButton("Use", this);
    use_step->setToolTip("Set simulation.time_step to the recommended step");
    connect(use_step, &QPushButton::clicked, this, [this] { use_recommended_time_step(); });
    step_row->addWidget(step_label_, 1);
    step_row->addWidget(use_step);
    layout->addLayout(step_row);

    auto* split = new QSplitter(Qt::Vertical, this);
    tree_ = new QTreeWidget(split);
    tree_->setHeaderHidden(true);
    connect(tree_, &QTreeWidget::currentItemChanged, this, [this](QTreeWidgetItem* item) {
        if (!item) return;
        const QString path = item->data(0, Qt::UserRole).toString();
        if (path == selected_) return;
        selected_ = path;
        QTimer::singleShot(0, this, [this] { rebuild_form(); });
    });
    views_ = new QTabWidget(split);
    auto* scroll = new QScrollArea(views_);
    scroll->setWidgetResizable(true);
    form_host_ = new QWidget(scroll);
    new QVBoxLayout(form_host_);
    scroll->setWidget(form_host_);
    views_->addTab(scroll, "Form");
    auto* text_tab = new QWidget(views_);
    auto* tl = new QVBoxLayout(text_tab);
    text_ = new QPlainTextEdit(text_tab);
    text_->setLineWrapMode(QPlainTextEdit::NoWrap);
    QFont mono("monospace");
    mono.setStyleHint(QFont::Monospace);
    text_->setFont(mono);
    auto* apply_text = new QPushButton("Apply text", text_tab);
    apply_text->setToolTip("Take this text as the scene (comments and layout as typed)");
    connect(apply_text, &QPushButton::clicked, this, [this] {
        const std::string e = doc_.set_text(s(text_->toPlainText()));
        show_message(e.empty() ? "text applied" : q(e));
        QTimer::singleShot(0, this, [this] { refresh(); });
    });
    tl->addWidget(text_);
    tl->addWidget(apply_text);
    views_->addTab(text_tab, "YAML");
    split->addWidget(tree_);
    split->addWidget(views_);
    split->setStretchFactor(0, 2);
    split->setStretchFactor(1, 3);
    layout->addWidget(split, 1);
    messages_ = new QPlainTextEdit(this);
    messages_->setReadOnly(true);
    messages_->setPlaceholderText("the scene reader's messages");
    messages_->setMaximumHeight(70);
    layout->addWidget(messages_);
    refresh();
}

// --- actions ------------------------------------------------------------------------------------

QString SceneEditor::load(const QString& path) {
    const std::string e = doc_.load(s(path));
    selected_.clear();
    refresh();
    step_label_->setText(time_step_text());
    show_message(e.empty() ? "loaded " + path : q(e));
    return q(e);
}

void SceneEditor::new_scene(const QString& path) {
    doc_.new_scene(s(path));
    selected_.clear();
    refresh();
    step_label_->setText(time_step_text());
    show_message("a new scene: Save to write " + path);
}

QString SceneEditor::save(const QString& path) {
    const std::string e = doc_.save(s(path));
    refresh();
    show_message(e.empty() ? "saved " + q(doc_.path()) : q(e));
    return q(e);
}

QString SceneEditor::after_edit(const std::string& error) {
    refresh();
    if (!error.empty()) show_message(q(error));
    return q(error);
}

QString SceneEditor::set_value(const QString& path, const QString& value) {
    if (value.trimmed().isEmpty()) {
        if (!doc_.node(s(path)).IsDefined()) return "";
        return after_edit(doc_.remove(s(path)));
    }
    return after_edit(doc_.set(s(path), s(value)));
}

QString SceneEditor::set_model_parameter(const QString& entry, const QString& parameter, const QString& value) {
    return after_edit(doc_.set_model_parameter(s(entry), s(parameter), s(value.trimmed())));
}

QString SceneEditor::check() {
    const std::string e = doc_.validate();
    step_label_->setText(time_step_text());
    if (!e.empty()) {
        show_message(q(e));
        return q(e);
    }
    const Scene scene = doc_.scene();
    show_message(q(fmt::format("the scene reads: {} particles, {} walls, {} bonds, {} materials{}",
                               scene.particles.size(), scene.walls.size(), scene.bonds.size(), scene.materials.size(),
                               scene.warnings.empty() ? "" : "\nwarning: " + scene.warnings.front())));
    return "";
}

QString SceneEditor::messages() const { return messages_->toPlainText(); }

QString SceneEditor::time_step_text() const {
    const auto a = doc_.time_step_advice();
    if (!a) return "time step: no Rayleigh time (the scene does not read, or has no particles at the start)";
    return q(
        fmt::format("Rayleigh time T_R = {:.4g} s (smallest particle); time_step {:.4g} s = {:.3g} % of T_R; "
                    "recommended <= {:.3g} s (0.2 T_R)",
                    a->rayleigh_time, a->time_step, 100 * a->time_step / a->rayleigh_time, floor3(a->largest_step)));
}

QString SceneEditor::use_recommended_time_step() {
    const auto a = doc_.time_step_advice();
    if (!a) return after_edit("no Rayleigh time: the scene does not read or has no particles");
    const QString e = after_edit(doc_.set("simulation.time_step", fmt::format("{:.3g}", floor3(a->largest_step))));
    step_label_->setText(time_step_text());
    return e;
}

void SceneEditor::run_scene() {
    if (doc_.empty()) return;
    if (doc_.path().empty()) {
        const QString path = QFileDialog::getSaveFileName(this, "Save scene", "scene.yaml", "Scenes (*.yaml *.yml)");
        if (path.isEmpty() || !save(path).isEmpty()) return;
    } else if (doc_.modified() && !save().isEmpty()) {
        return;
    }
    emit run_requested(q(doc_.path()));
}

void SceneEditor::show_message(const QString& text) { messages_->setPlainText(text); }

// --- the tree and the form ----------------------------------------------------------------------

void SceneEditor::refresh() {
    QString head = doc_.path().empty() ? QString("(not saved)") : q(doc_.path());
    if (doc_.modified())
        head += doc_.reformatted() ? "  (modified; written anew: comments after the header are gone)" : "  (modified)";
    file_label_->setText(doc_.empty() ? "no scene: New or Load..." : head);
    if (step_label_->text().isEmpty()) step_label_->setText(time_step_text());
    if (text_->toPlainText() != q(doc_.text())) text_->setPlainText(q(doc_.text()));
    rebuild_tree();
    rebuild_form();
}

void SceneEditor::rebuild_tree() {
    const QSignalBlocker block(tree_);
    tree_->clear();
    if (doc_.empty()) return;
    auto* top = new QTreeWidgetItem(tree_, {"scene"});
    top->setData(0, Qt::UserRole, QString());
    std::function<void(QTreeWidgetItem*, const std::string&, const YAML::Node&, int)> add =
        [&](QTreeWidgetItem* parent, const std::string& path, const YAML::Node& n, int depth) {
            if (depth > 5) return;
            if (n.IsMap()) {
                for (const auto& kv : n) {
                    const std::string key = kv.first.as<std::string>();
                    if (!is_branch(kv.second)) continue;
                    auto* item = new QTreeWidgetItem(parent, {q(key)});
                    const std::string p = child_path(path, key);
                    item->setData(0, Qt::UserRole, q(p));
                    if (const FieldInfo* f = field_info(p)) item->setToolTip(0, q(field_tooltip(*f)));
                    if (p == "models") continue;  // its families below
                    add(item, p, kv.second, depth + 1);
                }
            } else if (n.IsSequence()) {
                for (std::size_t i = 0; i < n.size(); ++i) {
                    const std::string p = item_path(path, i);
                    auto* item = new QTreeWidgetItem(parent, {q(fmt::format("[{}] {}", i, item_label(n[i])))});
                    item->setData(0, Qt::UserRole, q(p));
                    add(item, p, n[i], depth + 1);
                }
            }
        };
    add(top, "", doc_.root(), 0);
    // The model families, also those the scene leaves to the reader's default, so that one can be
    // chosen.
    QTreeWidgetItem* models = nullptr;
    for (int i = 0; i < top->childCount(); ++i)
        if (top->child(i)->data(0, Qt::UserRole).toString() == "models") models = top->child(i);
    if (!models) {
        models = new QTreeWidgetItem(top, {"models (the defaults)"});
        models->setData(0, Qt::UserRole, "models");
    }
    for (catalog::Family f : kFamilies) {
        const QString p = q("models." + catalog::family_name(f));
        const YAML::Node n = doc_.node(s(p));
        const QString shown = !n.IsDefined()   ? " (default)"
                              : n.IsSequence() ? QString()
                                               : " " + q(doc_.model_name(s(p)));
        auto* item = new QTreeWidgetItem(models, {q(catalog::family_name(f)) + shown});
        item->setData(0, Qt::UserRole, p);
        if (n.IsSequence())
            for (std::size_t i = 0; i < n.size(); ++i) {
                const std::string ip = item_path(s(p), i);
                auto* c = new QTreeWidgetItem(item, {q(fmt::format("[{}] {}", i, doc_.model_name(ip)))});
                c->setData(0, Qt::UserRole, q(ip));
            }
    }
    tree_->expandToDepth(1);
    QTreeWidgetItemIterator it(tree_);
    for (; *it; ++it)
        if ((*it)->data(0, Qt::UserRole).toString() == selected_) {
            tree_->setCurrentItem(*it);
            break;
        }
}

bool SceneEditor::select(const QString& path) {
    for (QTreeWidgetItemIterator it(tree_); *it; ++it)
        if ((*it)->data(0, Qt::UserRole).toString() == path) {
            selected_ = path;
            {
                const QSignalBlocker block(tree_);
                tree_->setCurrentItem(*it);
            }
            rebuild_form();
            return true;
        }
    return false;
}

QStringList SceneEditor::parameter_rows() const {
    QStringList rows;
    if (!parameters_) return rows;
    for (int r = 0; r < parameters_->rowCount(); ++r) {
        QStringList cells;
        for (int c = 0; c < parameters_->columnCount(); ++c)
            cells << (parameters_->item(r, c) ? parameters_->item(r, c)->text() : QString());
        rows << cells.join("\t");
    }
    return rows;
}

void SceneEditor::rebuild_form() {
    // A new form in place of the old (deleted later: this may run from one of its signals).
    QLayout* host = form_host_->layout();
    while (QLayoutItem* old = host->takeAt(0)) {
        if (old->widget()) old->widget()->deleteLater();
        delete old;
    }
    parameters_ = nullptr;
    if (doc_.empty()) return;
    auto* form = new QWidget(form_host_);
    host->addWidget(form);
    auto* fl = new QFormLayout(form);
    const std::string path = s(selected_);
    const YAML::Node n = doc_.node(path);
    auto* title = new QLabel(path.empty() ? "the scene's top-level values" : q(path), form);
    QFont bold = title->font();
    bold.setBold(true);
    title->setFont(bold);
    fl->addRow(title);
    if (const FieldInfo* f = field_info(path)) fl->addRow(new QLabel(q(field_tooltip(*f)), form));

    // Duplicate and remove a list item (a material, a block, a wall, an interval, a model).
    if (!path.empty() && path.back() == ']') {
        auto* row = new QHBoxLayout;
        auto* dup = new QPushButton("Duplicate", form);
        auto* del = new QPushButton("Remove", form);
        connect(dup, &QPushButton::clicked, this, [this, path] {
            QTimer::singleShot(0, this, [this, path] {
                const std::string p = doc_.duplicate(path);
                selected_ = q(p);
                after_edit(p.empty() ? "cannot duplicate " + path : "");
            });
        });
        connect(del, &QPushButton::clicked, this, [this, path] {
            QTimer::singleShot(0, this, [this, path] {
                const std::string e = doc_.remove(path);
                selected_.clear();
                after_edit(e);
            });
        });
        row->addWidget(dup);
        row->addWidget(del);
        fl->addRow("item", row);
    }

    // A model: its name from the catalogue's list and its parameters with their units, defaults
    // and constraints.
    if (const auto family = model_family(path, doc_); family && n.IsDefined()) {
        auto* names = new QComboBox(form);
        for (const std::string& m : catalog_model_names(*family)) names->addItem(q(m));
        const QString current = q(doc_.model_name(path));
        if (names->findText(current) < 0) names->addItem(current);
        names->setCurrentText(current);
        connect(names, &QComboBox::currentTextChanged, this, [this, path](const QString& name) {
            QTimer::singleShot(0, this, [this, path, name] { after_edit(doc_.set_model_name(path, s(name))); });
        });
        fl->addRow("model", names);
        if (const catalog::ModelInfo* info = catalog::find_model(*family, s(current))) {
            auto* law = new QLabel(q(info->law), form);
            law->setWordWrap(true);
            fl->addRow("law", law);
        }
        const std::vector<ParameterField> ps = doc_.model_parameters(path);
        auto* table = new QTableWidget(int(ps.size()), 5, form);
        table->setHorizontalHeaderLabels({"parameter", "value", "unit", "default", "constraint"});
        table->verticalHeader()->hide();
        for (int r = 0; r < int(ps.size()); ++r) {
            const catalog::ParameterInfo& p = ps[std::size_t(r)].info;
            const QString def = p.choices.empty() ? q(fmt::format("{}", p.default_value))
                                                  : q(p.choices.at(std::size_t(p.default_value)));
            std::string constraint = catalog::constraint_text(p.constraint);
            if (!p.choices.empty()) {
                constraint.clear();
                for (const std::string& c : p.choices) constraint += (constraint.empty() ? "" : " | ") + c;
            }
            const QString cells[] = {q(p.name), q(ps[std::size_t(r)].value), q(p.unit), def, q(constraint)};
            for (int c = 0; c < 5; ++c) {
                auto* item = new QTableWidgetItem(cells[c]);
                if (c != 1) item->setFlags(item->flags() & ~Qt::ItemIsEditable);
                item->setToolTip(q(p.description));
                table->setItem(r, c, item);
            }
        }
        table->verticalHeader()->setDefaultSectionSize(table->fontMetrics().height() + 6);
        table->resizeColumnsToContents();
        table->setColumnWidth(1, std::max(table->columnWidth(1), 90));
        table->setMinimumHeight(std::min(400, 30 + (table->fontMetrics().height() + 6) * int(ps.size())));
        connect(table, &QTableWidget::cellChanged, this, [this, table, path](int r, int c) {
            if (c != 1) return;
            const QString name = table->item(r, 0)->text(), value = table->item(r, 1)->text();
            QTimer::singleShot(0, this, [this, path, name, value] { set_model_parameter(q(path), name, value); });
        });
        fl->addRow(table);
        parameters_ = table;
        fl->addRow(new QLabel("An empty value takes the default.", form));
        return;
    }
    // A family: add a model from the catalogue.
    if (path.rfind("models.", 0) == 0 && parse_path(path).size() == 2) {
        catalog::Family family = catalog::Family::ParticleParticle;
        for (catalog::Family f : kFamilies)
            if (path == "models." + catalog::family_name(f)) family = f;
        if (!n.IsDefined()) {
            const Scene defaults;
            const auto& d = family == catalog::Family::ParticleParticle ? defaults.particle_particle
                            : family == catalog::Family::ParticleWall   ? defaults.particle_wall
                            : family == catalog::Family::SolidBond      ? defaults.solid_bond
                                                                        : defaults.external_fields;
            std::string names;
            for (const ModelSpec& m : d) names += (names.empty() ? "" : ", ") + m.name;
            fl->addRow(new QLabel(q("not given: the reader takes " + (names.empty() ? "none" : names)), form));
        }
        auto* names = new QComboBox(form);
        for (const std::string& m : catalog_model_names(family)) names->addItem(q(m));
        auto* add = new QPushButton("Add", form);
        connect(add, &QPushButton::clicked, this, [this, family, names] {
            const std::string name = s(names->currentText());
            QTimer::singleShot(0, this, [this, family, name] {
                const std::string p = doc_.add_model(family, name);
                selected_ = q(p);
                after_edit(p.empty() ? "cannot add " + name : "");
            });
        });
        auto* row = new QHBoxLayout;
        row->addWidget(names, 1);
        row->addWidget(add);
        fl->addRow("add model", row);
        return;
    }
    // A map: a line per value (units, defaults and constraints as tooltips), and the keys the
    // format knows that the scene does not give yet (typing a value adds them).
    auto add_row = [&](const std::string& key, bool present) {
        const std::string p = child_path(path, key);
        auto* edit = new QLineEdit(form);
        const FieldInfo* f = field_info(p);
        std::string label = key;
        if (f && *f->unit) label += " [" + std::string(f->unit) + "]";
        if (present) {
            const std::string v = doc_.value(p);
            if (v.size() > 400) {
                fl->addRow(q(label),
                           new QLabel(q(fmt::format("{} characters: edit it in the YAML tab", v.size())), form));
                return;
            }
            edit->setText(q(v));
        } else if (f && *f->default_) {
            edit->setPlaceholderText(q(std::string("default: ") + f->default_));
        }
        if (f) edit->setToolTip(q(field_tooltip(*f)));
        edit->setObjectName(q(p));
        const QString before = edit->text();
        connect(edit, &QLineEdit::editingFinished, this, [this, edit, p, before] {
            const QString now = edit->text();
            if (now == before) return;
            QTimer::singleShot(0, this, [this, p, now] { set_value(q(p), now); });
        });
        fl->addRow(q(label), edit);
    };
    if (n.IsMap()) {
        std::vector<std::string> have;
        for (const auto& kv : n) {
            const std::string key = kv.first.as<std::string>();
            have.push_back(key);
            if (!is_branch(kv.second)) add_row(key, true);
        }
        for (const std::string& key : known_keys(path))
            if (std::find(have.begin(), have.end(), key) == have.end() && !is_branch(doc_.node(child_path(path, key))))
                add_row(key, false);
    } else if (n.IsDefined() && !is_branch(n)) {
        // A list of names or numbers (materials: [glass, steel], domain.periodic): the whole list.
        auto* edit = new QLineEdit(q(doc_.value(path)), form);
        const QString before = edit->text();
        connect(edit, &QLineEdit::editingFinished, this, [this, edit, path, before] {
            if (edit->text() == before) return;
            const QString now = edit->text();
            QTimer::singleShot(0, this, [this, path, now] { set_value(q(path), now); });
        });
        fl->addRow("value", edit);
    }
}

}  // namespace kiesel::gui
