#include "pdimpact/setup/short_range_input.hpp"

namespace pdimpact {

input::SchemaPtr short_range_schema() {
  using namespace input;
  auto s = std::make_shared<Schema>(
      "Repulsion between nodes closer than a contact distance, bonded or not (broken material, "
      "fragments, the plug ahead of a projectile). Absent: off.");
  s->real("Radius Factor", "Contact distance as a fraction of the smaller lattice spacing", "0.9",
          Range{0.0, 1.0, true, false})
      .real("Skin Factor", "Pair-list skin as a fraction of the contact distance", "0.5",
            positive())
      .real("Stiffness Factor", "Repulsion micromodulus as a multiple of the bonds'", "1",
            positive());
  return s;
}

ShortRangeSettings read_short_range(const input::Section& s) {
  return {s.real("Radius Factor"), s.real("Skin Factor"), s.real("Stiffness Factor")};
}

}  // namespace pdimpact
