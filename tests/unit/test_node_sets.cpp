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
  test::PlateDeck plate;
  plate.center = "5 5 1 mm";
  plate.length = plate.width = "10 mm";
  plate.thickness = "2 mm";
  plate.extra = list("Node Sets", list("s", shape_body));
  Simulation sim(plate.deck());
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
