#pragma once
// Deck schemas and readers of the Materials section. The material models a deck may name
// (Materials/<name>/Model) are one registry (material_models in material_input.cpp): each with
// its name, its parameters' schema and where its materials go; the deck schema's Model choices
// and read_materials both come from it.
#include <string>
#include <utility>
#include <vector>

#include "pdimpact/input/schema.hpp"
#include "pdimpact/input/section.hpp"
#include "pdimpact/material/lamina.hpp"
#include "pdimpact/material/pmb.hpp"

namespace pdimpact {

/// A deck's materials by model, each list in deck order.
struct DeckMaterials {
  std::vector<PmbMaterial> pmb;
  std::vector<std::string> pmb_names;
  std::vector<LaminaMaterial> laminae;
};

/// The Model choices with their parameters (the Materials schema's variant).
std::vector<std::pair<std::string, input::SchemaPtr>> material_model_schemas();
/// Every material of the Materials section; a section without one is an error.
DeckMaterials read_materials(const input::Section& materials);

/// Parameters of a material with Model = PMB.
input::SchemaPtr pmb_schema();
PmbMaterial read_pmb(const input::Section& s);

/// Parameters of a material with Model = Lamina.
input::SchemaPtr lamina_schema();
LaminaMaterial read_lamina(const input::Section& s);

}  // namespace pdimpact
