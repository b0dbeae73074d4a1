#pragma once
// Deck schema and reader of a node set's shape (Node Sets section).
#include <string>
#include <utility>
#include <vector>

#include "pdimpact/geometry/node_set.hpp"
#include "pdimpact/input/schema.hpp"
#include "pdimpact/input/section.hpp"

namespace pdimpact {

input::SchemaPtr node_set_schema();
Shape read_shape(const input::Section& s);

}  // namespace pdimpact
