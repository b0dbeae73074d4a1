#include "pdimpact/setup/node_set_input.hpp"

namespace pdimpact {

input::SchemaPtr node_set_schema() {
  using namespace input;
  using units::kLength;
  auto all = std::make_shared<Schema>("Every node of the model.");
  auto box = std::make_shared<Schema>("Nodes inside an axis-aligned box (boundary included).");
  box->vector("Lower Corner", kLength, 3, "Minimum x, y, z", "", true)
      .vector("Upper Corner", kLength, 3, "Maximum x, y, z", "", true);
  auto cylinder = std::make_shared<Schema>("Nodes inside a finite cylinder.");
  cylinder->vector("Center", kLength, 3, "Centre of the cylinder", "", true)
      .choice("Axis", "Cylinder axis", {"x", "y", "z"}, "z")
      .quantity("Radius", kLength, "Cylinder radius", "", positive(), true)
      .quantity("Length", kLength, "Length along the axis, centred on Center", "", positive(),
                true);
  auto frame = std::make_shared<Schema>(
      "Nodes of an outer box that lie outside a window in x-y: the area under a picture frame.");
  frame->vector("Lower Corner", kLength, 3, "Outer box minimum x, y, z", "", true)
      .vector("Upper Corner", kLength, 3, "Outer box maximum x, y, z", "", true)
      .vector("Window Lower", kLength, 2, "Window minimum x, y", "", true)
      .vector("Window Upper", kLength, 2, "Window maximum x, y", "", true);
  auto set = std::make_shared<Schema>("A named set of nodes for boundary conditions.");
  set->variant("Shape", "Which nodes",
               {{"All", all}, {"Box", box}, {"Cylinder", cylinder}, {"Frame", frame}}, "Box");
  return set;
}

Shape read_shape(const input::Section& s) {
  Shape shape;
  const std::string type = s.text("Shape");
  if (type == "All") {
    shape.type = Shape::Type::All;
  } else if (type == "Box" || type == "Frame") {
    shape.type = type == "Box" ? Shape::Type::Box : Shape::Type::Frame;
    shape.lower = s.vector3("Lower Corner", units::kLength);
    shape.upper = s.vector3("Upper Corner", units::kLength);
    for (int d = 0; d < 3; ++d) {
      if (shape.upper[d] < shape.lower[d]) s.fail("Upper Corner", "must not be below Lower Corner");
    }
    if (shape.type == Shape::Type::Frame) {
      const auto lo = s.vector("Window Lower", units::kLength, 2);
      const auto hi = s.vector("Window Upper", units::kLength, 2);
      shape.window_lower = {lo[0], lo[1]};
      shape.window_upper = {hi[0], hi[1]};
      if (hi[0] <= lo[0] || hi[1] <= lo[1]) s.fail("Window Upper", "must exceed Window Lower");
    }
  } else {
    shape.type = Shape::Type::Cylinder;
    shape.center = s.vector3("Center", units::kLength);
    shape.axis = s.text("Axis")[0] - 'x';
    shape.radius = s.quantity("Radius", units::kLength);
    shape.length = s.quantity("Length", units::kLength);
  }
  return shape;
}

}  // namespace pdimpact
