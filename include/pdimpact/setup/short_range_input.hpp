#pragma once
// Deck schema and reader of the Short-Range Forces section.
#include <string>
#include <utility>
#include <vector>

#include "pdimpact/contact/short_range_forces.hpp"
#include "pdimpact/input/schema.hpp"
#include "pdimpact/input/section.hpp"

namespace pdimpact {

input::SchemaPtr short_range_schema();
ShortRangeSettings read_short_range(const input::Section& s);

}  // namespace pdimpact
