#include "pdimpact/setup/laminate_input.hpp"

#include <stdexcept>

namespace pdimpact {

input::SchemaPtr laminate_schema() {
  using namespace input;
  auto s = std::make_shared<Schema>(
      "A layup of one lamina material, smeared into sublaminates that keep its total thickness "
      "and A matrix.");
  s->text("Material", "Name of a material with Model = Lamina", "", true)
      .text("Layup",
            "Ply angles in degrees from the top: [45/0/-45/90]3s = 3 repeats, then mirrored; "
            "+-45 stands for 45/-45",
            "", true)
      .quantity("Ply Thickness", units::kLength, "Cured ply thickness", "", positive(), true)
      .integer("Sublaminates", "Sublaminates the plies are smeared into", "8", at_least(1))
      .choice("Smearing",
              "By Angle: each sublaminate holds plies of one angle (an angle's plies regrouped in "
              "depth order; A exact, D not; with as many sublaminates as plies, the ply-by-ply "
              "model); Homogeneous: equal sublaminates, each the whole layup's mix of angles "
              "(fibre bonds along every angle, weighted by its thickness share), so each has "
              "A t/T and D = T^2/12 A, as the reference paper smears its panels",
              {"By Angle", "Homogeneous"}, "By Angle");
  return s;
}

LaminateDefinition read_laminate(const input::Section& s,
                                 const std::vector<LaminaMaterial>& laminae) {
  LaminateDefinition l;
  l.name = s.name();
  std::vector<std::string> names;
  for (const auto& m : laminae) names.push_back(m.name);
  l.material = s.resolve("Material", names, "material with Model = Lamina");
  l.layup = s.text("Layup");
  try {
    l.plies = laminate::parse_layup(l.layup, s.quantity("Ply Thickness", units::kLength));
    if (s.text("Smearing") == "Homogeneous") {
      l.sublaminates = laminate::smear_homogeneous(l.plies, s.integer("Sublaminates"));
      l.mix = laminate::angle_shares(l.plies);
    } else {
      l.sublaminates = laminate::smear(l.plies, s.integer("Sublaminates"));
    }
  } catch (const std::invalid_argument& e) {
    s.fail("Layup", e.what());
  }
  return l;
}

}  // namespace pdimpact
