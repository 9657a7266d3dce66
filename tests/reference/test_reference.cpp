// Reference data for every model of the registry (models/model_list.hpp), in the pattern of
// LAMMPS's force-style tests: one YAML file per model, tests/reference/<family>/<model>.yaml,
// holding the model's Params, a handful of states, and what one evaluate returns at each (force,
// torque, heat and, for contact models, the history afterwards), compared within the file's
// epsilon. The models are called directly (Type::evaluate), not through the catalogue.
//
// The expected values were written by the code itself; after a deliberate change of a model's
// arithmetic, rewrite them with
//   KIESEL_REGENERATE_REFERENCE=1 build/cpu-only/tests/kiesel_tests --gtest_filter='Reference*'
// (the states and parameters stay, the expected values are replaced) and review the diff.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <concepts>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "reference_params.hpp"

namespace kiesel::reference {
namespace {

namespace fs = std::filesystem;

fs::path reference_dir() { return fs::path(KIESEL_SOURCE_DIR) / "tests" / "reference"; }

bool regenerating() {
    const char* e = std::getenv("KIESEL_REGENERATE_REFERENCE");
    return e != nullptr && *e != '\0' && std::string(e) != "0";
}

// --- reading: a visitor that takes each member from a YAML map, by name ---------------------

[[noreturn]] void bad(const std::string& path, const std::string& why) { throw std::runtime_error(path + ": " + why); }

template <class T>
T scalar(const YAML::Node& n, const std::string& path, const char* want) {
    T x{};
    if (!n.IsScalar() || !YAML::convert<T>::decode(n, x)) bad(path, std::string("expected ") + want);
    return x;
}

template <std::floating_point T>
void read_value(const YAML::Node& n, const std::string& path, T& x) {
    x = scalar<T>(n, path, "a number");
}
void read_value(const YAML::Node& n, const std::string& path, bool& x) { x = scalar<bool>(n, path, "true or false"); }
template <std::unsigned_integral T>
requires(!std::same_as<T, bool>) void read_value(const YAML::Node& n, const std::string& path, T& x) {
    x = scalar<T>(n, path, "an unsigned integer");
}
void read_value(const YAML::Node& n, const std::string& path, Vec3& x) {
    if (!n.IsSequence() || n.size() != 3) bad(path, "expected a list of 3 numbers");
    for (std::size_t i = 0; i < 3; ++i) read_value(n[i], path, x[static_cast<int>(i)]);
}

struct Reader {
    YAML::Node node;
    std::string path;
    std::set<std::string> used;

    YAML::Node need(const char* key) {
        if (!node.IsMap()) bad(path, "expected a map");
        const YAML::Node& map = node;  // const: operator[] must not add the key
        const YAML::Node n = map[key];
        if (!n) bad(path, std::string("missing '") + key + "'");
        used.insert(key);
        return n;
    }
    template <class T>
    void operator()(const char* key, T& x) {
        read_value(need(key), path + "." + key, x);
    }
    template <class P>
    void nested(const char* key, P& p) {
        Reader r{need(key), path + "." + key, {}};
        visit(r, p);
        r.finish();
    }
    // Every key of the map was read: a misspelt parameter is an error, not a silent default.
    void finish() const {
        for (auto it = node.begin(); it != node.end(); ++it)
            if (!used.count(it->first.Scalar())) bad(path, "unknown key '" + it->first.Scalar() + "'");
    }
};

template <class T>
T read(const YAML::Node& n, const std::string& path) {
    T x{};
    Reader r{n, path, {}};
    visit(r, x);
    r.finish();
    return x;
}

// --- writing: the same members to a YAML emitter, numbers in their shortest exact form -------

// Shortest form that reads back exactly; "1.0e-05" rather than "1e-05", which YAML 1.1 readers
// (PyYAML) would take for a string.
std::string number(double x) {
    std::string s = fmt::format("{}", x);
    const auto e = s.find('e');
    if (e != std::string::npos && s.find('.') == std::string::npos) s.insert(e, ".0");
    return s;
}

template <std::floating_point T>
void write_value(YAML::Emitter& out, T x) {
    out << number(x);
}
void write_value(YAML::Emitter& out, bool x) { out << x; }
template <std::unsigned_integral T>
requires(!std::same_as<T, bool>) void write_value(YAML::Emitter& out, T x) { out << x; }
void write_value(YAML::Emitter& out, const Vec3& x) {
    out << YAML::Flow << YAML::BeginSeq << number(x.x) << number(x.y) << number(x.z) << YAML::EndSeq;
}

struct Writer {
    YAML::Emitter& out;

    template <class T>
    void operator()(const char* key, const T& x) {
        out << YAML::Key << key << YAML::Value;
        write_value(out, x);
    }
    template <class P>
    void nested(const char* key, P& p) {
        out << YAML::Key << key << YAML::Value << YAML::BeginMap;
        visit(*this, p);
        out << YAML::EndMap;
    }
};

template <class T>
void write(YAML::Emitter& out, const char* key, T x) {
    out << YAML::Key << key << YAML::Value << YAML::BeginMap;
    Writer w{out};
    visit(w, x);
    out << YAML::EndMap;
}

// --- comparing: each quantity (a number or a vector) flattened, within epsilon of its scale ----

struct Quantity {
    std::string name;
    std::vector<double> values;
};

struct Flattener {
    std::string prefix;
    std::vector<Quantity> out;

    template <std::floating_point T>
    void operator()(const char* key, T x) {
        out.push_back({prefix + key, {static_cast<double>(x)}});
    }
    void operator()(const char* key, const Vec3& x) { out.push_back({prefix + key, {x.x, x.y, x.z}}); }
    template <class P>
    void nested(const char* key, P& p) {
        Flattener f{prefix + key + ".", {}};
        visit(f, p);
        out.insert(out.end(), f.out.begin(), f.out.end());
    }
};

template <class T>
std::vector<Quantity> flatten(T x, const std::string& prefix) {
    Flattener f{prefix, {}};
    visit(f, x);
    return f.out;
}

// A component passes when |actual - expected| <= epsilon * (largest |expected| component of its
// quantity): relative for a number, relative to the vector's size for a vector. An expected zero
// quantity must come out exactly zero.
void compare(const std::vector<Quantity>& expected, const std::vector<Quantity>& actual, double epsilon,
             const std::string& where) {
    ASSERT_EQ(expected.size(), actual.size());
    for (std::size_t q = 0; q < expected.size(); ++q) {
        double scale = 0;
        for (double e : expected[q].values) scale = std::max(scale, std::abs(e));
        for (std::size_t k = 0; k < expected[q].values.size(); ++k) {
            const double e = expected[q].values[k];
            const double a = actual[q].values[k];
            EXPECT_LE(std::abs(a - e), epsilon * scale) << fmt::format(
                "{}: {}[{}] is {:.17g}, expected {:.17g} (epsilon {:g}); if the change is meant, "
                "rewrite with KIESEL_REGENERATE_REFERENCE=1",
                where, expected[q].name, k, a, e, epsilon);
        }
    }
}

void expect_finite(const std::vector<Quantity>& actual, const std::string& where) {
    for (const Quantity& q : actual)
        for (double v : q.values) ASSERT_TRUE(std::isfinite(v)) << where << ": " << q.name << " is not finite";
}

// --- one file: read, evaluate every state, compare or rewrite ------------------------------

enum class Role { Contact, Additive, Field };

constexpr const char* role_name(Role r) {
    return r == Role::Contact ? "contact" : r == Role::Additive ? "additive" : "field";
}

struct Case {
    std::string family;  // pp, pw, ef: the folder under tests/reference/
    std::string model;   // the registry id
    Role role;
    void (*run)(const Case&, const fs::path&);
};

// The leading comment lines of a file, kept when it is rewritten.
std::string header_of(const fs::path& file) {
    std::ifstream in(file);
    std::string line, header;
    while (std::getline(in, line) && (line.empty() || line.front() == '#')) header += line + "\n";
    return header;
}

template <class Model, Role role>
void run_file(const Case& c, const fs::path& file) {
    using State = std::conditional_t<role == Role::Field, models::FieldState, models::ContactState>;
    using Result = std::conditional_t<role == Role::Field, models::FieldResult, models::ContactForce>;
    const std::string name = c.family + "/" + c.model + ".yaml";
    const YAML::Node root = YAML::LoadFile(file.string());
    Reader top{root, name, {}};
    const std::string model = scalar<std::string>(top.need("model"), name + ".model", "a name");
    const std::string family = scalar<std::string>(top.need("family"), name + ".family", "a name");
    const std::string role_s = scalar<std::string>(top.need("role"), name + ".role", "a name");
    ASSERT_EQ(model, c.model) << name;
    ASSERT_EQ(family, c.family) << name;
    ASSERT_EQ(role_s, role_name(role)) << name;
    const double epsilon = scalar<double>(top.need("epsilon"), name + ".epsilon", "a number");
    const real dt = scalar<real>(top.need("dt"), name + ".dt", "a number");
    typename Model::Params params = read<typename Model::Params>(top.need("params"), name + ".params");
    const YAML::Node states = top.need("states");
    top.finish();
    ASSERT_TRUE(states.IsSequence() && states.size() > 0) << name << ": states must be a non-empty list";

    const bool regenerate = regenerating();
    YAML::Emitter out;
    out.SetIndent(2);
    out << YAML::BeginMap;
    out << YAML::Key << "model" << YAML::Value << model;
    out << YAML::Key << "family" << YAML::Value << family;
    out << YAML::Key << "role" << YAML::Value << role_s;
    out << YAML::Key << "epsilon" << YAML::Value << number(epsilon);
    out << YAML::Key << "dt" << YAML::Value << number(dt);
    write(out, "params", params);
    out << YAML::Key << "states" << YAML::Value << YAML::BeginSeq;

    for (std::size_t i = 0; i < states.size(); ++i) {
        const YAML::Node s = states[i];
        Reader sr{s, fmt::format("{}.states[{}]", name, i), {}};
        const std::string state_name = scalar<std::string>(sr.need("name"), sr.path + ".name", "a name");
        const std::string where = fmt::format("{} state '{}'", name, state_name);
        const char* state_key = role == Role::Field ? "field" : "contact";
        const State state = read<State>(sr.need(state_key), sr.path + "." + state_key);
        models::PairHistory history;
        if constexpr (role == Role::Contact)
            history = read<models::PairHistory>(sr.need("history"), sr.path + ".history");
        const models::PairHistory history_before = history;

        Result result;
        if constexpr (role == Role::Contact)
            result = Model::evaluate(params, state, history, dt);
        else
            result = Model::evaluate(params, state, dt);

        std::vector<Quantity> actual = flatten(result, "");
        if constexpr (role == Role::Contact) {
            const std::vector<Quantity> h = flatten(history, "history.");
            actual.insert(actual.end(), h.begin(), h.end());
        }
        expect_finite(actual, where);

        if (!regenerate) {
            ASSERT_TRUE(s["expected"].IsDefined())
                << where << ": no expected values; write them with KIESEL_REGENERATE_REFERENCE=1";
            const YAML::Node e = sr.need("expected");
            std::vector<Quantity> expected;
            if constexpr (role == Role::Contact) {
                Reader er{e, sr.path + ".expected", {}};
                Result r{};
                visit(er, r);
                models::PairHistory h;
                er.nested("history", h);
                er.finish();
                expected = flatten(r, "");
                const std::vector<Quantity> eh = flatten(h, "history.");
                expected.insert(expected.end(), eh.begin(), eh.end());
            } else {
                expected = flatten(read<Result>(e, sr.path + ".expected"), "");
            }
            compare(expected, actual, epsilon, where);
        }
        sr.used.insert("expected");  // read above, or (when regenerating) absent in a new file
        sr.finish();

        out << YAML::BeginMap;
        out << YAML::Key << "name" << YAML::Value << state_name;
        write(out, state_key, state);
        if constexpr (role == Role::Contact) write(out, "history", history_before);
        out << YAML::Key << "expected" << YAML::Value << YAML::BeginMap;
        Writer w{out};
        visit(w, result);
        if constexpr (role == Role::Contact) w.nested("history", history);
        out << YAML::EndMap;
        out << YAML::EndMap;
    }
    out << YAML::EndSeq << YAML::EndMap;
    ASSERT_TRUE(out.good()) << out.GetLastError();
    if (regenerate) {
        const std::string text = header_of(file) + out.c_str() + "\n";
        std::ofstream(file, std::ios::binary) << text;
        std::cout << "rewrote " << file.string() << "\n";
    }
}

void PrintTo(const Case& c, std::ostream* os) { *os << c.family << "/" << c.model; }

template <class Model, Role role>
void add(std::vector<Case>& cases, const char* family, const char* id) {
    cases.push_back({family, id, role, &run_file<Model, role>});
}

// Every model of the registry, by expanding its X-lists: a model added there without a
// reference file (or without its visit() in reference_params.hpp) fails here.
std::vector<Case> all_cases() {
    std::vector<Case> cases;
#define KIESEL_X_PP_CONTACT(Type, id) add<models::Type, Role::Contact>(cases, "pp", #id);
#define KIESEL_X_PP_ADDITIVE(Type, id) add<models::Type, Role::Additive>(cases, "pp", #id);
#define KIESEL_X_PW_CONTACT(Type, id) add<models::Type, Role::Contact>(cases, "pw", #id);
#define KIESEL_X_PW_ADDITIVE(Type, id) add<models::Type, Role::Additive>(cases, "pw", #id);
#define KIESEL_X_FIELD(Type, id) add<models::Type, Role::Field>(cases, "ef", #id);
    KIESEL_PP_MODELS(KIESEL_X_PP_CONTACT, KIESEL_X_PP_ADDITIVE)
    KIESEL_PW_MODELS(KIESEL_X_PW_CONTACT, KIESEL_X_PW_ADDITIVE)
    KIESEL_FIELD_MODELS(KIESEL_X_FIELD)
#undef KIESEL_X_PP_CONTACT
#undef KIESEL_X_PP_ADDITIVE
#undef KIESEL_X_PW_CONTACT
#undef KIESEL_X_PW_ADDITIVE
#undef KIESEL_X_FIELD
    return cases;
}

class ModelReference : public ::testing::TestWithParam<Case> {};

TEST_P(ModelReference, OneEvaluatePerState) {
    const Case& c = GetParam();
    const fs::path file = reference_dir() / c.family / (c.model + ".yaml");
    ASSERT_TRUE(fs::exists(file)) << "no reference file " << file.string() << " for the " << c.family << " "
                                  << role_name(c.role) << " model " << c.model;
    try {
        c.run(c, file);
    } catch (const std::exception& e) {
        FAIL() << e.what();
    }
}

INSTANTIATE_TEST_SUITE_P(Reference, ModelReference, ::testing::ValuesIn(all_cases()),
                         [](const ::testing::TestParamInfo<Case>& info) {
                             return info.param.family + "_" + info.param.model;
                         });

// And no file without a model (a renamed or removed model leaves none behind).
TEST(ReferenceFiles, EachBelongsToAModelOfTheRegistry) {
    std::set<std::string> known;
    for (const Case& c : all_cases()) known.insert(c.family + "/" + c.model + ".yaml");
    std::size_t files = 0;
    for (const auto& entry : fs::recursive_directory_iterator(reference_dir())) {
        if (entry.path().extension() != ".yaml") continue;
        ++files;
        const std::string rel = fs::relative(entry.path(), reference_dir()).generic_string();
        EXPECT_TRUE(known.count(rel)) << rel << " names no model of models/model_list.hpp";
    }
    EXPECT_EQ(files, known.size());
}

}  // namespace
}  // namespace kiesel::reference
