// Node-set shapes select the nodes a hand count gives on a 10 x 10 x 2 lattice of 1 mm cells
// (node centres at 0.5, 1.5, ... mm).
#include <gtest/gtest.h>

#include "deck_text.hpp"
#include "pdimpact/driver/simulation.hpp"

namespace pdimpact {
namespace {

using test::list;
using test::param;

int set_size(const std::string& shape_body) {
  const std::string xml = list(
      "pdimpact",
      list("Discretization", param("Grid Spacing", "1 mm")) +
          list("Materials",
               list("m", param("Density", "1000 kg/m^3") + param("Bulk Modulus", "1 GPa"))) +
          list("Regions", list("plate", param("Material", "m") + param("Shape", "Plate") +
                                            param("Center", "5 5 1 mm") + param("Length", "10 mm") +
                                            param("Width", "10 mm") + param("Thickness", "2 mm"))) +
          list("Node Sets", list("s", shape_body)) +
          list("Solver", param("Number of Steps", "1", "int")) +
          list("Output", param("Snapshots", "0", "int")));
  Simulation sim(input::Deck::parse(xml, "sets.xml", *deck_schema()));
  return sim.node_sets().front().size();
}

TEST(NodeSets, ShapesSelectTheExpectedNodes) {
  EXPECT_EQ(set_size(param("Shape", "All")), 200);
  EXPECT_EQ(set_size(param("Lower Corner", "0 0 0 mm") + param("Upper Corner", "2 10 2 mm")), 40);
  // A picture frame 2 cells wide: 100 - 6 x 6 = 64 nodes per layer.
  EXPECT_EQ(set_size(param("Shape", "Frame") + param("Lower Corner", "0 0 0 mm") +
                     param("Upper Corner", "10 10 2 mm") + param("Window Lower", "2 2 mm") +
                     param("Window Upper", "8 8 mm")),
            128);
  // Cylinder of radius 1.6 mm about (5, 5) along z: the 12 centres within 1.6 mm (4 at 0.71,
  // 8 at 1.58) per layer.
  EXPECT_EQ(set_size(param("Shape", "Cylinder") + param("Center", "5 5 1 mm") + param("Axis", "z") +
                     param("Radius", "1.6 mm") + param("Length", "2 mm")),
            24);
}

}  // namespace
}  // namespace pdimpact
