#include "pdimpact/contact/impactor_shapes.hpp"

namespace pdimpact {
namespace {

template <class... Shapes>
std::vector<std::pair<std::string, input::SchemaPtr>> schemas(ShapeList<Shapes...>) {
  return {{Shapes::name(), Shapes::schema()}...};
}

}  // namespace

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
