#pragma once
// Deck schema and reader of the Impactor section, its Shape choices from the shape registry.
#include <string>
#include <utility>
#include <vector>

#include "pdimpact/contact/impactor_shapes.hpp"
#include "pdimpact/contact/rigid_impactor.hpp"
#include "pdimpact/input/schema.hpp"
#include "pdimpact/input/section.hpp"

namespace pdimpact {

input::SchemaPtr impactor_schema();
/// `default_stiffness` [N/m] is used when the deck gives no Contact Stiffness.
RigidImpactor read_impactor(const input::Section& s, double default_stiffness);

/// The deck's Shape choices, each with its parameters (the Impactor schema's variant).
std::vector<std::pair<std::string, input::SchemaPtr>> impactor_shape_schemas();
/// The shape named by the section's Shape with its dimensions (Radius given to all).
ImpactorShape read_impactor_shape(const input::Section& s);

}  // namespace pdimpact
