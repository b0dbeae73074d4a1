#pragma once
// Deck schema and reader of the Strength Scatter section.
#include <string>
#include <utility>
#include <vector>

#include "pdimpact/input/schema.hpp"
#include "pdimpact/input/section.hpp"
#include "pdimpact/material/strength_scatter.hpp"

namespace pdimpact {

input::SchemaPtr strength_scatter_schema();
StrengthScatter read_strength_scatter(const input::Section& s);

}  // namespace pdimpact
