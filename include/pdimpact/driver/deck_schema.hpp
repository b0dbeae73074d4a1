#pragma once
// The whole deck's valid parameters, composed from each component's schema.
#include "pdimpact/input/schema.hpp"

namespace pdimpact {

input::SchemaPtr deck_schema();

/// The parameter reference (Markdown), generated from deck_schema(): `pdimpact help`.
std::string parameter_reference();

}  // namespace pdimpact
