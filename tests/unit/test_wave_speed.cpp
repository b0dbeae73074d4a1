// Must show 4: an elastic pulse in a slender bar travels at the bar speed sqrt(E/rho), with
// E = 1.5 K for 3-D PMB, within 3 %.
//
// A half-sine velocity pulse enters at x = 0; the speed is the distance between two stations
// over the difference of the pulse's arrival times there (time of flight, so the start-up at the
// loaded end cancels). The pulse is 40 grid spacings long, 7 times the bar's
// width (12 spacings), so lateral-inertia (Pochhammer) dispersion is below 1 %.
#include <gtest/gtest.h>

#include <cmath>

#include "deck_text.hpp"
#include "pdimpact/driver/simulation.hpp"

namespace pdimpact {
namespace {

using test::list;
using test::param;

double measured_bar_speed(const std::string& micromodulus, int width) {
  const int length = 240;
  const double h = 1e-3;
  const double c0 = std::sqrt(1.5 * 48e9 / 2440);
  const double duration = 40 * h / c0;
  const std::string w = std::to_string(width);
  const std::string xml = list(
      "pdimpact",
      list("Discretization", param("Grid Spacing", "1 mm")) +
          list("Materials",
               list("solid", param("Density", "2440 kg/m^3") + param("Bulk Modulus", "48 GPa") +
                                 param("Micromodulus", micromodulus))) +
          list("Regions",
               list("bar", param("Material", "solid") + param("Lower Corner", "0 0 0 mm") +
                               param("Upper Corner",
                                     std::to_string(length) + " " + w + " " + w + " mm"))) +
          list("Node Sets", list("end", param("Lower Corner", "0 0 0 mm") +
                                            param("Upper Corner", "1 " + w + " " + w + " mm"))) +
          list("Boundary Conditions",
               list("pulse", param("Type", "Prescribed Velocity") + param("Node Set", "end") +
                                 param("Components", "x") + param("Velocity", "0.1 0 0 m/s") +
                                 param("Profile", "Half Sine") +
                                 param("Duration", std::to_string(duration) + " s"))) +
          list("Solver", param("End Time", std::to_string(220 * h / c0) + " s")) +
          list("Output", param("Snapshots", "0", "int")));
  Simulation sim(input::Deck::parse(xml, "bar.xml", *deck_schema()));

  // Stations: the cross-sections at x = 60.5 and 160.5 mm. The arrival time at a station is
  // the centroid in time of its mean axial velocity, t = int t v dt / int v dt, which is robust
  // to the pulse's dispersive spreading.
  const double stations[2] = {60.5e-3, 160.5e-3};
  double moment[2] = {0, 0}, area[2] = {0, 0};
  auto x = Kokkos::create_mirror_view_and_copy(HostSpace(), sim.nodes().x);
  while (sim.step_count() < sim.total_steps()) {
    sim.step();
    auto v = Kokkos::create_mirror_view_and_copy(HostSpace(), sim.velocity());
    for (int s = 0; s < 2; ++s) {
      double sum = 0;
      int count = 0;
      for (int i = 0; i < sim.nodes().count; ++i) {
        if (std::fabs(x(i, 0) - stations[s]) < 1e-6) {
          sum += v(i, 0);
          ++count;
        }
      }
      moment[s] += sim.time() * sum / count;
      area[s] += sum / count;
    }
  }
  const double arrival[2] = {moment[0] / area[0], moment[1] / area[1]};
  return (stations[1] - stations[0]) / (arrival[1] - arrival[0]) / c0;
}

TEST(WaveSpeed, PulseTravelsAtBarSpeed) {
  // Default (Node Family) micromodulus, 12 x 12 grid spacings cross-section: measured 1.020.
  // The per-node calibration corrects the surface nodes' missing bonds for dilatation, which
  // over-stiffens the axial bonds of thin bars: 1.038 at 8 x 8, 1.071 at 6 x 6. Without it
  // (Lattice) the missing bonds make a 12 x 12 bar 12 % slow (0.882).
  const double ratio = measured_bar_speed("Node Family", 12);
  EXPECT_NEAR(ratio, 1.0, 0.03);
}

}  // namespace
}  // namespace pdimpact
