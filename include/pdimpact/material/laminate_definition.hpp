#pragma once
// A laminate of the deck: a lamina material, a layup and its smearing into sublaminates, with the
// classical-lamination-theory report `pdimpact check` prints.
#include <iosfwd>
#include <string>
#include <vector>

#include "pdimpact/material/lamina.hpp"
#include "pdimpact/material/laminate.hpp"

namespace pdimpact {

struct LaminateDefinition {
  std::string name;
  std::string layup;
  int material = 0;                         // index into the lamina materials
  std::vector<laminate::Ply> plies;         // the real stack, top down
  std::vector<laminate::Ply> sublaminates;  // the smeared stack the model discretises
  // Smearing = Homogeneous: every sublaminate is the layup's mix of angles (its sublaminates'
  // angle is then 0, the layer frame's axis). Empty for By Angle (one angle per sublaminate).
  std::vector<laminate::AngleShare> mix;
};

/// A, B, D and engineering constants of the real and the smeared stack, and their mismatch.
void print_laminate_report(std::ostream& os, const LaminateDefinition& laminate,
                           const LaminaMaterial& lamina);

}  // namespace pdimpact
