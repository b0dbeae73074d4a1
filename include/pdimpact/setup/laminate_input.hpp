#pragma once
// Deck schema and reader of a laminate (Laminates section): its layup of lamina plies.
#include <string>
#include <utility>
#include <vector>

#include "pdimpact/input/schema.hpp"
#include "pdimpact/input/section.hpp"
#include "pdimpact/material/laminate_definition.hpp"

namespace pdimpact {

input::SchemaPtr laminate_schema();
LaminateDefinition read_laminate(const input::Section& s,
                                 const std::vector<LaminaMaterial>& laminae);

}  // namespace pdimpact
