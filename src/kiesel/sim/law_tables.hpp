#pragma once
#include <string>
#include <vector>

#include "kiesel/core/scene.hpp"
#include "kiesel/models/contact_law.hpp"
#include "kiesel/models/field_law.hpp"

namespace kiesel::sim {

// The scene's models turned into the POD tables the engines read: the
// particle-particle law of every ordered material pair, row-major
// [a * materials + b]; the particle-wall law of every (particle material,
// wall material); and the one external-field law. Plus what the engines
// must carry for them.
struct LawTables {
    std::vector<models::PairLaw::Params> pair;
    std::vector<models::WallLaw::Params> wall;
    models::FieldLaw::Params field;
    bool temperatures = false;           // particles carry temperatures (a model reads or changes them)
    bool heat = false;                   // a model exchanges heat: temperatures are integrated
    bool aux = false;                    // a contact model keeps PairHistory::aux (saved for restarts)
    bool rolling = false;                // a contact model keeps PairHistory::rolling (rolling_model: epsd)
    std::vector<std::string> host_only;  // models that cannot run on a GPU (plugins)
};

// Throws InputError for a model list the engines cannot run (unknown names,
// two contact models in a family, missing material properties).
LawTables make_law_tables(const Scene& scene);

}  // namespace kiesel::sim
