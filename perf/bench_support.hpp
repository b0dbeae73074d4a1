#pragma once
// Shared pieces of the benchmarks: deck text builders, a timed run of a simulation and the
// figures every benchmark prints.
#include <sys/resource.h>

#include <Kokkos_Core.hpp>
#include <cstdio>
#include <string>

#include "pdimpact/driver/deck_schema.hpp"
#include "pdimpact/driver/simulation.hpp"

namespace bench {

inline std::string param(const std::string& name, const std::string& value,
                         const std::string& type = "string") {
  return "<Parameter name=\"" + name + "\" type=\"" + type + "\" value=\"" + value + "\"/>";
}
inline std::string list(const std::string& name, const std::string& body) {
  return "<ParameterList name=\"" + name + "\">" + body + "</ParameterList>";
}

/// A node set of all nodes, a small initial expansion that keeps every bond loaded well below
/// failure, a fixed number of steps and no snapshots.
inline std::string expansion_run(long steps) {
  return list("Node Sets", list("all", param("Shape", "All"))) +
         list("Boundary Conditions",
              list("expand", param("Type", "Initial Velocity") + param("Node Set", "all") +
                                 param("Velocity Gradient", "2 0 0 0 2 0 0 0 2 1/s"))) +
         list("Solver", param("Number of Steps", std::to_string(steps), "int")) +
         list("Output", param("Snapshots", "0", "int"));
}

/// A glass-like PMB cube of side^3 nodes (1 mm, K = 48 GPa), horizon 3.015 dx.
inline std::string pmb_cube_deck(int side, long steps) {
  const std::string s = std::to_string(side);
  return list("pdimpact",
              list("Discretization", param("Grid Spacing", "1 mm") + param("Horizon", "3.015 dx")) +
                  list("Materials", list("solid", param("Density", "2440 kg/m^3") +
                                                      param("Bulk Modulus", "48 GPa") +
                                                      param("Fracture Energy", "8 J/m^2"))) +
                  list("Regions",
                       list("cube", param("Material", "solid") + param("Lower Corner", "0 0 0 mm") +
                                        param("Upper Corner", s + " " + s + " " + s + " mm"))) +
                  expansion_run(steps));
}

inline double peak_rss_bytes() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss * 1024.0;
}

struct Timing {
  double setup_seconds = 0, seconds = 0, kernel_seconds = 0, nodes = 0, stored_bonds = 0;
  long steps = 0;
  /// Whole steps, and the bond-force kernels alone, per stored bond and step [ns].
  double ns_per_bond() const { return 1e9 * seconds / (stored_bonds * steps); }
  double kernel_ns_per_bond() const { return 1e9 * kernel_seconds / (stored_bonds * steps); }
};

/// Sets up the deck, takes three untimed warm-up steps, then times `steps` steps.
inline Timing time_steps(const std::string& deck_text, long steps, bool print_phases) {
  const auto deck = pdimpact::input::Deck::parse(deck_text, "benchmark", *pdimpact::deck_schema());
  Timing t;
  Kokkos::Timer setup;
  pdimpact::Simulation sim(deck);
  t.setup_seconds = setup.seconds();
  for (int warm = 0; warm < 3; ++warm) sim.step();
  sim.timers().reset();
  Kokkos::Timer timer;
  for (long s = 0; s < steps; ++s) sim.step();
  t.seconds = timer.seconds();
  t.steps = steps;
  t.nodes = sim.nodes().count;
  t.stored_bonds = static_cast<double>(sim.bonds().count());
  for (const auto& [phase, seconds] : sim.timers().seconds()) {
    if (phase == "bond forces") t.kernel_seconds = seconds;
  }
  std::printf("  setup                 %.2f s\n", t.setup_seconds);
  std::printf("  node-steps/s          %.3e\n", t.nodes * steps / t.seconds);
  std::printf("  bond updates/s        %.3e   (stored bonds x steps / wall time)\n",
              t.stored_bonds * steps / t.seconds);
  std::printf("  time per step         %.3f ms\n", 1e3 * t.seconds / steps);
  if (print_phases) {
    for (const auto& [phase, seconds] : sim.timers().seconds()) {
      std::printf("    %-20s %.3f ms  (%.1f %%)\n", phase.c_str(), 1e3 * seconds / steps,
                  100.0 * seconds / t.seconds);
    }
  }
  std::printf("  broken bonds          %lld (breakage checked every step)\n",
              static_cast<long long>(sim.broken_bonds()));
  std::printf("  model memory          %.1f B/node + %.2f B/stored bond = %.1f MiB\n",
              sim.node_bytes() / t.nodes, sim.bond_bytes() / t.stored_bonds,
              (sim.node_bytes() + sim.bond_bytes()) / 1048576.0);
  return t;
}

}  // namespace bench
