#include "pdimpact/geometry/node_set.hpp"

#include <cmath>

namespace pdimpact {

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
  for (int i = 0; i < nodes.owned; ++i) {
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
