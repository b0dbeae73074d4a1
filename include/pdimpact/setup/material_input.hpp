#pragma once
// Deck schemas and readers of the Materials section: PMB and Lamina materials.
#include <string>
#include <utility>
#include <vector>

#include "pdimpact/input/schema.hpp"
#include "pdimpact/input/section.hpp"
#include "pdimpact/material/lamina.hpp"
#include "pdimpact/material/pmb.hpp"

namespace pdimpact {

/// Parameters of a material with Model = PMB.
input::SchemaPtr pmb_schema();
PmbMaterial read_pmb(const input::Section& s);

/// Parameters of a material with Model = Lamina.
input::SchemaPtr lamina_schema();
LaminaMaterial read_lamina(const input::Section& s);

}  // namespace pdimpact
