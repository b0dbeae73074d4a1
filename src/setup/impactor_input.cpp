#include "pdimpact/setup/impactor_input.hpp"

#include <cmath>

namespace pdimpact {
namespace {

template <class... Shapes>
std::vector<std::pair<std::string, input::SchemaPtr>> schemas(ShapeList<Shapes...>) {
  return {{Shapes::name(), Shapes::schema()}...};
}

}  // namespace

input::SchemaPtr impactor_schema() {
  using namespace input;
  using units::kLength;
  const auto shapes = impactor_shape_schemas();
  auto s = std::make_shared<Schema>(
      "A rigid impactor (translation only) in penalty contact with all nodes. Absent: none.");
  s->quantity("Radius", kLength, "Radius of the sphere or cylinder", "", positive(), true)
      .quantity("Mass", units::kMass, "Impactor mass; or give Density", "", positive())
      .quantity("Density", units::kDensity, "Density, from which the mass follows", "", positive())
      .vector("Position", kLength, 3, "Nose centre at t = 0 (see Shape)", "", true)
      .vector("Velocity", units::kVelocity, 3, "Initial velocity", "", true)
      .vector("Axis", units::kDimensionless, 3,
              "Direction the nose points; default: along the velocity", "")
      .quantity("Contact Stiffness", units::kStiffness,
                "Penalty stiffness per node; default: the bond stiffness of an interior node "
                "times Contact Stiffness Factor",
                "", positive())
      .real("Contact Stiffness Factor", "Multiplies the default contact stiffness", "1", positive())
      .real("Friction", "Coulomb friction coefficient between impactor and nodes", "0",
            non_negative())
      .variant("Shape", "Impactor solid (contact/impactor_shapes.hpp)",
               {shapes.begin(), shapes.end()}, "Sphere");
  return s;
}

RigidImpactor read_impactor(const input::Section& s, double default_stiffness) {
  RigidImpactor imp;
  imp.shape = read_impactor_shape(s);
  if (s.has("Mass") == s.has("Density")) s.fail("Mass", "give exactly one of Mass and Density");
  if (s.has("Mass")) {
    imp.mass = s.quantity("Mass", units::kMass);
  } else {
    imp.mass = s.quantity("Density", units::kDensity) * shape_volume(imp.shape);
  }
  imp.position = s.vector3("Position", units::kLength);
  imp.velocity = s.vector3("Velocity", units::kVelocity);
  std::array<double, 3> axis = imp.velocity;
  if (s.has("Axis")) axis = s.vector3("Axis", units::kDimensionless);
  const double length = std::sqrt(axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]);
  if (!(length > 0)) {
    s.fail(s.has("Axis") ? "Axis" : "Velocity",
           "the impactor's axis is undefined: give a non-zero Axis (or Velocity)");
  }
  for (int d = 0; d < 3; ++d) imp.axis[d] = axis[d] / length;
  imp.contact_stiffness = s.has("Contact Stiffness")
                              ? s.quantity("Contact Stiffness", units::kStiffness)
                              : default_stiffness * s.real("Contact Stiffness Factor");
  imp.friction = s.real("Friction");
  return imp;
}

std::vector<std::pair<std::string, input::SchemaPtr>> impactor_shape_schemas() {
  return schemas(ImpactorShapes{});
}

ImpactorShape read_impactor_shape(const input::Section& s) {
  ImpactorShape shape;
  shape.radius = s.quantity("Radius", units::kLength);
  const std::string name = s.text("Shape");
  for (int k = 0; k < ImpactorShapes::size; ++k) {
    impactor_registry::visit(k, ImpactorShapes{}, [&](auto kind) {
      if (name != decltype(kind)::name()) return;
      shape.type = k;
      decltype(kind)::read(s, shape);
    });
  }
  return shape;
}

}  // namespace pdimpact
