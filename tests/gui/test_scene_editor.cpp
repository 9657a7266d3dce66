// The scene editor (docs/gui.md, "Scene editor"): the document without a window (every example
// written anew reads back to the same Scene, an edit in place keeps the comments, models and
// their parameters from the catalogue, the Rayleigh recommendation against its formula) and the
// Scene panel scripted as a user would (a density changed and saved, read back by the CLI; a bad
// value refused with the scene reader's file, line and field).
#include <gtest/gtest.h>

#include <QApplication>
#include <QLineEdit>
#include <QTableWidget>
#include <QTest>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "io/scene_dump.hpp"
#include "kiesel/catalog/catalog.hpp"
#include "kiesel/io/scene/scene_reader.hpp"
#include "main_window.hpp"
#include "scene_document.hpp"
#include "scene_editor.hpp"
#include "scene_fields.hpp"
#include "support/cli.hpp"
#include "support/temp_dir.hpp"

namespace {

using namespace kiesel;
using namespace kiesel::gui;
namespace fs = std::filesystem;

// Eight beads on a floor, with comments the editor should keep.
constexpr const char* kScene = R"(# header: a test scene
simulation:
  time_step: 5.0e-6   # s
  end_time: 5.0e-3
  save_interval: 1.25e-3
materials:
  - name: glass       # the beads
    density: 2500
    youngs_modulus: 5.0e7
    poisson_ratio: 0.3
interactions:
  default: {restitution: 0.5, sliding_friction: 0.4}
models:
  particle_particle: hertz_mindlin
particles:
  - lattice: {material: glass, radius: 1.0e-3, origin: [0, 0, 1.05e-3], spacing: 2.5e-3, count: [2, 2, 2]}
walls:
  - {name: floor, material: glass, plane: {center: [1.25e-3, 1.25e-3, 0], normal: [0, 0, 1], size: 0.01}}
)";

class SceneEditorTest : public kiesel::testing::TempDirTest {
protected:
    SceneEditorTest() : TempDirTest("gui_scene") {}
    std::string write(const std::string& name, const std::string& text) const {
        std::ofstream(dir_ / name) << text;
        return path(name);
    }
};

TEST(SceneDocument, EveryExampleWrittenAnewReadsBackToTheSameScene) {
    int examples = 0;
    for (const auto& e : fs::directory_iterator(fs::path(KIESEL_SOURCE_DIR) / "examples")) {
        const fs::path file = e.path() / "scene.yaml";
        if (!fs::exists(file)) continue;
        ++examples;
        SceneDocument doc;
        ASSERT_EQ(doc.load(file.string()), "") << file;
        const std::string original = test::dump_scene(io::read_scene(file.string()));
        // What a structural edit writes: the tree anew by yaml-cpp (relative files as before: the
        // same directory).
        const std::string emitted = doc.emitted_text();
        EXPECT_EQ(test::dump_scene(io::parse_scene(emitted, file.string(), e.path().string())), original) << file;
        EXPECT_EQ(emitted.substr(0, 2), "# ") << "the leading comments are kept: " << file;
        // Unedited, the text is the file's.
        EXPECT_EQ(doc.text(), kiesel::testing::read_text(file)) << file;
    }
    EXPECT_GE(examples, 10);
}

TEST(SceneDocument, AValueEditedInPlaceKeepsEveryCommentAndByteElse) {
    SceneDocument doc;
    ASSERT_EQ(doc.load_text(kScene, "t.yaml"), "");
    ASSERT_EQ(doc.set("materials[0].density", "3000"), "");
    ASSERT_EQ(doc.set("interactions.default.restitution", "0.45"), "");
    ASSERT_EQ(doc.set("particles[0].lattice.count", "[3, 2, 2]"), "");
    EXPECT_FALSE(doc.reformatted());
    std::string expected = kScene;
    expected.replace(expected.find("density: 2500"), 13, "density: 3000");
    expected.replace(expected.find("restitution: 0.5"), 16, "restitution: 0.45");
    expected.replace(expected.find("count: [2, 2, 2]"), 16, "count: [3, 2, 2]");
    EXPECT_EQ(doc.text(), expected);
    const Scene s = doc.scene();
    EXPECT_EQ(s.materials[0].density, 3000);
    EXPECT_EQ(s.particles.size(), 12u);
    // A key added: the tree is written anew, the header survives, the other comments do not.
    ASSERT_EQ(doc.set("simulation.seed", "5"), "");
    EXPECT_TRUE(doc.reformatted());
    EXPECT_EQ(doc.text().rfind("# header: a test scene\n", 0), 0u);
    EXPECT_EQ(doc.text().find("# the beads"), std::string::npos);
    EXPECT_EQ(doc.scene().seed, 5u);
    EXPECT_EQ(doc.scene().materials[0].density, 3000);
}

TEST(SceneDocument, ListItemsAreDuplicatedWithAFreshNameAndRemoved) {
    SceneDocument doc;
    ASSERT_EQ(doc.load_text(kScene, "t.yaml"), "");
    EXPECT_EQ(doc.duplicate("materials[0]"), "materials[1]");
    EXPECT_EQ(doc.value("materials[1].name"), "glass_copy");
    EXPECT_EQ(doc.duplicate("walls[0]"), "walls[1]");
    EXPECT_EQ(doc.validate(), "");
    EXPECT_EQ(doc.scene().walls.size(), 2u);
    ASSERT_EQ(doc.remove("walls[0]"), "");
    ASSERT_EQ(doc.scene().walls.size(), 1u);
    EXPECT_EQ(doc.scene().walls[0].name, "floor_copy");
    ASSERT_EQ(doc.remove("materials[1]"), "");
    EXPECT_EQ(doc.scene().materials.size(), 1u);
}

TEST(SceneDocument, ModelParametersAreTheCataloguesWithTheScenesValues) {
    SceneDocument doc;
    ASSERT_EQ(doc.load_text(kScene, "t.yaml"), "");
    const auto entries = doc.model_entries(catalog::Family::ParticleParticle);
    ASSERT_EQ(entries, std::vector<std::string>{"models.particle_particle"});
    const catalog::ModelInfo* info = catalog::find_model(catalog::Family::ParticleParticle, "hertz_mindlin");
    ASSERT_NE(info, nullptr);
    auto fields = doc.model_parameters(entries[0]);
    ASSERT_EQ(fields.size(), info->parameters.size());
    for (std::size_t i = 0; i < fields.size(); ++i) {
        EXPECT_EQ(fields[i].info.name, info->parameters[i].name);
        EXPECT_EQ(fields[i].info.unit, info->parameters[i].unit);
        EXPECT_EQ(fields[i].info.default_value, info->parameters[i].default_value);
        EXPECT_EQ(fields[i].value, "") << "not given: the default applies";
    }
    // A number parameter set on an entry written as a plain name.
    const catalog::ParameterInfo* number = nullptr;
    for (const auto& p : info->parameters)
        if (p.choices.empty() && p.constraint != catalog::Constraint::Fraction) number = &p;
    ASSERT_NE(number, nullptr);
    ASSERT_EQ(doc.set_model_parameter(entries[0], number->name, "0"), "");
    EXPECT_EQ(doc.model_parameters(entries[0])[std::size_t(number - info->parameters.data())].value, "0");
    EXPECT_EQ(doc.validate(), "");
    // The catalogue's names for a family; an additive model added keeps the default contact model.
    const auto names = catalog_model_names(catalog::Family::ParticleWall);
    EXPECT_NE(std::find(names.begin(), names.end(), "hertz_mindlin"), names.end());
    const catalog::ModelInfo* additive = nullptr;
    for (const auto& m : catalog::model_catalog())
        if (m.family == catalog::Family::ParticleWall && m.role == catalog::Role::Additive) additive = &m;
    ASSERT_NE(additive, nullptr);
    EXPECT_EQ(doc.add_model(catalog::Family::ParticleWall, additive->name), "models.particle_wall[1]");
    EXPECT_EQ(doc.model_name("models.particle_wall[0]"), "hertz_mindlin");
    EXPECT_EQ(doc.model_name("models.particle_wall[1]"), additive->name);
}

TEST(SceneDocument, TheTimeStepAdviceIsTheRayleighTimeOfTheSmallestParticle) {
    SceneDocument doc;
    ASSERT_EQ(doc.load_text(kScene, "t.yaml"), "");
    const auto a = doc.time_step_advice();
    ASSERT_TRUE(a);
    const double R = 1.0e-3, rho = 2500, E = 5.0e7, nu = 0.3, G = E / (2 * (1 + nu));
    const double tr = std::numbers::pi * R * std::sqrt(rho / G) / (0.1631 * nu + 0.8766);
    EXPECT_NEAR(a->rayleigh_time, tr, 1e-12 * tr);
    EXPECT_NEAR(a->largest_step, 0.2 * tr, 1e-12 * tr);
    EXPECT_EQ(a->time_step, 5.0e-6);
}

TEST(SceneFields, KeysOfTheFormatHaveUnitsDefaultsAndConstraints) {
    const FieldInfo* f = field_info("materials[3].density");
    ASSERT_NE(f, nullptr);
    EXPECT_STREQ(f->unit, "kg/m^3");
    EXPECT_EQ(field_tooltip(*f), "unit kg/m^3; default required; > 0 (number or temperature law)");
    const auto domain = known_keys("domain");
    EXPECT_NE(std::find(domain.begin(), domain.end(), "periodic"), domain.end());
    EXPECT_EQ(field_info("no_such.key"), nullptr);
}

TEST_F(SceneEditorTest, ADensityEditedAndSavedIsWhatTheCliReads) {
    const std::string file = write("scene.yaml", kScene);
    MainWindow w;
    SceneEditor* ed = w.scene_editor();
    ASSERT_EQ(ed->load(QString::fromStdString(file)), "");
    ASSERT_TRUE(ed->select("materials[0]"));
    // Typed into the form's line, as a user would.
    auto* line = ed->findChild<QLineEdit*>("materials[0].density");
    ASSERT_NE(line, nullptr);
    EXPECT_EQ(line->text(), "2500");
    EXPECT_TRUE(line->toolTip().contains("kg/m^3")) << line->toolTip().toStdString();
    line->setFocus();
    line->selectAll();
    QTest::keyClicks(line, "3100");
    QTest::keyClick(line, Qt::Key_Return);
    QApplication::processEvents();
    EXPECT_EQ(ed->document().value("materials[0].density"), "3100");
    const std::string saved = path("saved.yaml");
    ASSERT_EQ(ed->save(QString::fromStdString(saved)), "");
    const auto r = kiesel::testing::run_kiesel("scene write saved.yaml -o -", dir_);
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_TRUE(kiesel::testing::contains(r.out, "density: 3100")) << r.out;
    EXPECT_TRUE(kiesel::testing::contains(kiesel::testing::read_text(saved), "# the beads")) << "comments kept";
    // Run hands the saved scene to the Simulator panel.
    QString handed;
    QObject::connect(ed, &SceneEditor::run_requested, [&](const QString& p) { handed = p; });
    ed->run_scene();
    EXPECT_EQ(handed.toStdString(), saved);
}

TEST_F(SceneEditorTest, ABadValueShowsTheReadersFileLineAndField) {
    const std::string file = write("scene.yaml", kScene);
    SceneEditor ed;
    ASSERT_EQ(ed.load(QString::fromStdString(file)), "");
    ASSERT_EQ(ed.set_value("materials[0].density", "-1"), "") << "set: the check comes with Check";
    const std::string e = ed.check().toStdString();
    EXPECT_TRUE(kiesel::testing::contains(e, "scene.yaml:8:")) << e;
    EXPECT_TRUE(kiesel::testing::contains(e, "materials[0].density")) << e;
    EXPECT_EQ(ed.messages().toStdString(), e);
    // The CLI says the same of the file saved.
    ASSERT_EQ(ed.save(), "");
    const auto r = kiesel::testing::run_kiesel("scene write scene.yaml -o -", dir_);
    EXPECT_EQ(r.code, 2);
    EXPECT_TRUE(kiesel::testing::contains(r.err, e.substr(e.find("scene.yaml:8:")))) << r.err << "\n---\n" << e;
}

TEST_F(SceneEditorTest, TheModelTableIsTheCataloguesAndTheRecommendedStepIsUsed) {
    const std::string file = write("scene.yaml", kScene);
    SceneEditor ed;
    ASSERT_EQ(ed.load(QString::fromStdString(file)), "");
    ASSERT_TRUE(ed.select("models.particle_particle"));
    const QStringList rows = ed.parameter_rows();
    const catalog::ModelInfo* info = catalog::find_model(catalog::Family::ParticleParticle, "hertz_mindlin");
    ASSERT_EQ(rows.size(), int(info->parameters.size()));
    for (int i = 0; i < rows.size(); ++i) {
        const auto& p = info->parameters[std::size_t(i)];
        const QStringList cells = rows[i].split("\t");
        ASSERT_EQ(cells.size(), 5);
        EXPECT_EQ(cells[0].toStdString(), p.name);
        EXPECT_EQ(cells[2].toStdString(), p.unit);
        if (p.choices.empty()) {
            EXPECT_EQ(cells[3].toDouble(), p.default_value) << p.name;
            EXPECT_EQ(cells[4].toStdString(), catalog::constraint_text(p.constraint));
        }
    }
    // A value typed into the table's value column reaches the scene.
    auto* table = ed.findChild<QTableWidget*>();
    ASSERT_NE(table, nullptr);
    int row = -1;
    for (int r = 0; r < table->rowCount(); ++r)
        if (info->parameters[std::size_t(r)].choices.empty()) row = r;
    ASSERT_GE(row, 0);
    const std::string name = info->parameters[std::size_t(row)].name;
    table->item(row, 1)->setText("0.125");
    QApplication::processEvents();
    EXPECT_EQ(ed.document().value("models.particle_particle.parameters." + name), "0.125");
    ASSERT_EQ(ed.use_recommended_time_step(), "");
    const auto a = ed.document().time_step_advice();
    ASSERT_TRUE(a);
    EXPECT_LE(a->time_step, a->largest_step);
    EXPECT_GT(a->time_step, 0.99 * a->largest_step) << "three digits, rounded down";
    EXPECT_TRUE(ed.time_step_text().contains("Rayleigh time")) << ed.time_step_text().toStdString();
}

}  // namespace
