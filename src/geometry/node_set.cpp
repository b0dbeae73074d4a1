#include "pdimpact/geometry/node_set.hpp"

#include <cmath>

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

bool Shape::contains(const std::array<double, 3>& p, double tol) const {
  auto in_box = [&](const std::array<double, 3>& lo, const std::array<double, 3>& hi) {
    for (int d = 0; d < 3; ++d) {
      if (p[d] < lo[d] - tol || p[d] > hi[d] + tol) return false;
    }
    return true;
  };
  switch (type) {
    case Type::All:
      return true;
    case Type::Box:
      return in_box(lower, upper);
    case Type::Frame: {
      const bool in_window = p[0] > window_lower[0] + tol && p[0] < window_upper[0] - tol &&
                             p[1] > window_lower[1] + tol && p[1] < window_upper[1] - tol;
      return in_box(lower, upper) && !in_window;
    }
    case Type::Cylinder: {
      double r2 = 0;
      for (int d = 0; d < 3; ++d) {
        if (d != axis) r2 += (p[d] - center[d]) * (p[d] - center[d]);
      }
      return std::fabs(p[axis] - center[axis]) <= 0.5 * length + tol &&
             std::sqrt(r2) <= radius + tol;
    }
  }
  return false;
}

NodeSet select_nodes(const std::string& name, const Shape& shape, const Nodes& nodes,
                     double tolerance) {
  auto x = Kokkos::create_mirror_view_and_copy(HostSpace(), nodes.x);
  std::vector<int> chosen;
  for (int i = 0; i < nodes.count; ++i) {
    if (shape.contains({x(i, 0), x(i, 1), x(i, 2)}, tolerance)) chosen.push_back(i);
  }
  NodeSet set;
  set.name = name;
  set.nodes = IndexField("pdimpact::node_set", chosen.size());
  auto host = Kokkos::create_mirror_view(set.nodes);
  for (std::size_t k = 0; k < chosen.size(); ++k) host(k) = chosen[k];
  Kokkos::deep_copy(set.nodes, host);
  return set;
}

}  // namespace pdimpact
