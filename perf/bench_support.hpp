#pragma once
// Shared pieces of the benchmarks: deck text builders, a timed run of a simulation and the
// figures every benchmark prints.
#include <sys/resource.h>

#include <Kokkos_Core.hpp>
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>

#include "pdimpact/driver/deck_schema.hpp"
#include "pdimpact/driver/simulation.hpp"
#include "pdimpact/parallel/comm.hpp"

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
  double setup_seconds = 0, setup_cpu_seconds = 0, seconds = 0, kernel_seconds = 0, nodes = 0,
         stored_bonds = 0;
  long steps = 0;
  /// Whole steps, and the bond-force kernels alone, per stored bond and step [ns].
  double ns_per_bond() const { return 1e9 * seconds / (stored_bonds * steps); }
  double kernel_ns_per_bond() const { return 1e9 * kernel_seconds / (stored_bonds * steps); }
};

/// Sets up the deck, takes three untimed warm-up steps, then times `steps` steps. Under MPI the
/// figures are over all ranks (time: the slowest rank's; phases and memory: rank 0's), and only
/// rank 0 prints (the benchmarks send the others' stdout to /dev/null).
inline Timing time_steps(const std::string& deck_text, long steps, bool print_phases) {
  namespace comm = pdimpact::comm;
  const auto deck = pdimpact::input::Deck::parse(deck_text, "benchmark", *pdimpact::deck_schema());
  Timing t;
  Kokkos::Timer setup;
  const std::clock_t setup_cpu = std::clock();
  pdimpact::Simulation sim(deck);
  // The work a rank does (its CPU time, all its threads; with ranks oversubscribed on a few
  // cores, the wall time says more about the machine than about the work per rank).
  t.setup_cpu_seconds = comm::max(static_cast<double>(std::clock() - setup_cpu) / CLOCKS_PER_SEC);
  t.setup_seconds = comm::max(setup.seconds());
  for (int warm = 0; warm < 3; ++warm) sim.step();
  sim.timers().reset();
  const double halo_before = static_cast<double>(sim.partition().halo.doubles_sent());
  comm::max(0.0);  // start together
  Kokkos::Timer timer;
  for (long s = 0; s < steps; ++s) sim.step();
  t.seconds = comm::max(timer.seconds());
  t.steps = steps;
  t.nodes = sim.global_node_count();
  t.stored_bonds = comm::sum(static_cast<double>(sim.bonds().count()));
  for (const auto& [phase, seconds] : sim.timers().seconds()) {
    if (phase == "bond forces") t.kernel_seconds = seconds;
  }
  const double halo = (sim.partition().halo.doubles_sent() - halo_before) / steps;
  const double ghosts = sim.partition().ghosts(), owned = sim.nodes().owned;
  std::printf("  setup                 %.2f s\n", t.setup_seconds);
  std::printf("  setup CPU             %.2f s (the largest rank's)\n", t.setup_cpu_seconds);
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
  if (comm::size() > 1) {
    std::printf("  MPI ranks             %d x %d threads\n", comm::size(),
                pdimpact::ExecSpace().concurrency());
    std::printf("  owned nodes per rank  %.0f .. %.0f\n", comm::min(owned), comm::max(owned));
    std::printf("  ghosts per rank       mean %.0f, max %.0f (%.3f per owned node at most)\n",
                comm::sum(ghosts) / comm::size(), comm::max(ghosts),
                comm::max(ghosts / std::max(owned, 1.0)));
    std::printf("  halo sent per step    mean %.0f B, max %.0f B per rank; %.0f B in all\n",
                8 * comm::sum(halo) / comm::size(), 8 * comm::max(halo), 8 * comm::sum(halo));
  }
  std::printf("  broken bonds          %lld (breakage checked every step)\n",
              static_cast<long long>(sim.broken_bonds()));
  std::printf("  model memory          %.1f B/node + %.2f B/stored bond = %.1f MiB%s\n",
              static_cast<double>(sim.node_bytes()) / sim.nodes().count,
              static_cast<double>(sim.bond_bytes()) / sim.bonds().count(),
              (sim.node_bytes() + sim.bond_bytes()) / 1048576.0,
              comm::size() > 1 ? " on rank 0 (local nodes incl. ghosts)" : "");
  return t;
}

/// Under MPI only rank 0 prints.
inline void quiet_other_ranks() {
  if (pdimpact::comm::rank() != 0 && !std::freopen("/dev/null", "w", stdout)) std::exit(1);
}

}  // namespace bench
