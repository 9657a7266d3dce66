#pragma once
// The catalogue entry of a built-in model, which its catalogue file
// (catalog/<pp|pw|ef|sb>/<model>.cpp, beside models/<pp|pw|ef|sb>/<model>.hpp)
// defines: what models/model_list.hpp does not say. catalog.cpp adds the
// name (Type::kName), the family and the role from the lists, and the
// builder that sets the model's member of the composite law from `params`.
// Every model of the lists is declared here; one without a definition fails
// to link.
#include <type_traits>

#include "kiesel/catalog/catalog.hpp"

namespace kiesel::catalog {

template <class Model, class Inputs = PairInputs>
struct Entry {
    ModelInfo info;  // law, parameters, material properties, flags, reference (name, family, role: left empty)
    typename Model::Params (*params)(const Inputs&) = nullptr;  // the model's parameters from a scene's values
};

template <class Model>
using Tag = std::type_identity<Model>;

// A contact or additive model's entry for one family (a struct that serves
// both is asked for each).
#define KIESEL_X_PAIR_ENTRY(Type, id) Entry<models::Type> entry(Tag<models::Type>, Family family);
#define KIESEL_X_FIELD_ENTRY(Type, id) Entry<models::Type, FieldInputs> entry(Tag<models::Type>);
#define KIESEL_X_BOND_ENTRY(Type, id) Entry<models::Type, BondMaterialInputs> entry(Tag<models::Type>);
KIESEL_PP_MODELS(KIESEL_X_PAIR_ENTRY, KIESEL_X_PAIR_ENTRY)
KIESEL_PW_MODELS(KIESEL_X_PAIR_ENTRY, KIESEL_X_PAIR_ENTRY)
KIESEL_FIELD_MODELS(KIESEL_X_FIELD_ENTRY)
KIESEL_SB_MODELS(KIESEL_X_BOND_ENTRY, KIESEL_X_BOND_ENTRY)
#undef KIESEL_X_PAIR_ENTRY
#undef KIESEL_X_FIELD_ENTRY
#undef KIESEL_X_BOND_ENTRY

}  // namespace kiesel::catalog
