#include "pdimpact/contact/impactor_shapes.hpp"

namespace pdimpact {
std::string shape_name(const ImpactorShape& s) {
  std::string name;
  impactor_registry::visit(s.type, ImpactorShapes{},
                           [&](auto kind) { name = decltype(kind)::name(); });
  return name;
}

double shape_volume(const ImpactorShape& s) {
  double v = 0;
  impactor_registry::visit(s.type, ImpactorShapes{},
                           [&](auto kind) { v = decltype(kind)::volume(s); });
  return v;
}

double shape_rear(const ImpactorShape& s) {
  double r = 0;
  impactor_registry::visit(s.type, ImpactorShapes{},
                           [&](auto kind) { r = decltype(kind)::rear(s); });
  return r;
}

ImpactorProfile shape_profile(const ImpactorShape& s) {
  ImpactorProfile p;
  impactor_registry::visit(s.type, ImpactorShapes{},
                           [&](auto kind) { p = decltype(kind)::profile(s); });
  return p;
}

}  // namespace pdimpact
