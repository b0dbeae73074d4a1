// Benchmark: a PMB cube on a simple cubic lattice, horizon 3.015 dx, breakage checks on.
// Prints node-steps/s, bond updates/s, time per step by phase and memory per node and bond.
//
// Bond updates: one per stored bond per step. The bond list is full (each bond stored at both
// ends), so one update is one bond-force evaluation with its breakage test, and a physical bond
// costs two.
//
// usage: pdimpact_bench_pmb_cube <nodes per side> [steps]   (threads: OMP_NUM_THREADS)
#include <sys/resource.h>

#include <Kokkos_Core.hpp>
#include <Teuchos_GlobalMPISession.hpp>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "pdimpact/driver/deck_schema.hpp"
#include "pdimpact/driver/simulation.hpp"

namespace {

std::string param(const std::string& name, const std::string& value,
                  const std::string& type = "string") {
  return "<Parameter name=\"" + name + "\" type=\"" + type + "\" value=\"" + value + "\"/>";
}
std::string list(const std::string& name, const std::string& body) {
  return "<ParameterList name=\"" + name + "\">" + body + "</ParameterList>";
}

std::string cube_deck(int side, long steps) {
  const std::string s = std::to_string(side);
  return list("pdimpact",
              list("Discretization", param("Grid Spacing", "1 mm") + param("Horizon", "3.015 dx")) +
                  list("Materials", list("solid", param("Density", "2440 kg/m^3") +
                                                      param("Bulk Modulus", "48 GPa") +
                                                      param("Fracture Energy", "8 J/m^2"))) +
                  list("Regions",
                       list("cube", param("Material", "solid") + param("Lower Corner", "0 0 0 mm") +
                                        param("Upper Corner", s + " " + s + " " + s + " mm"))) +
                  list("Node Sets", list("all", param("Shape", "All"))) +
                  // A small expansion keeps every bond loaded, well below the critical stretch.
                  list("Boundary Conditions",
                       list("expand", param("Type", "Initial Velocity") + param("Node Set", "all") +
                                          param("Velocity Gradient", "2 0 0 0 2 0 0 0 2 1/s"))) +
                  list("Solver", param("Number of Steps", std::to_string(steps), "int")) +
                  list("Output", param("Snapshots", "0", "int")));
}

double peak_rss_bytes() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss * 1024.0;
}

}  // namespace

int main(int argc, char* argv[]) {
  Teuchos::GlobalMPISession mpi(&argc, &argv, nullptr);
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s <nodes per side> [steps]\n", argv[0]);
    return 2;
  }
  const int side = std::atoi(argv[1]);
  const long steps = argc > 2 ? std::atol(argv[2]) : 50;
  Kokkos::ScopeGuard kokkos(argc, argv);
  {
    const auto deck =
        pdimpact::input::Deck::parse(cube_deck(side, steps), "benchmark", *pdimpact::deck_schema());
    Kokkos::Timer setup;
    pdimpact::Simulation sim(deck);
    const double setup_seconds = setup.seconds();
    for (int warm = 0; warm < 3; ++warm) sim.step();
    sim.timers().reset();
    Kokkos::Timer timer;
    for (long s = 0; s < steps; ++s) sim.step();
    const double seconds = timer.seconds();

    const double nodes = sim.nodes().count;
    const double stored = static_cast<double>(sim.bonds().count());
    std::printf("PMB cube %d^3: %.0f nodes, %.1f stored bonds per node, %d threads, %ld steps\n",
                side, nodes, stored / nodes, pdimpact::ExecSpace().concurrency(), steps);
    std::printf("  setup                 %.2f s\n", setup_seconds);
    std::printf("  node-steps/s          %.3e\n", nodes * steps / seconds);
    std::printf("  bond updates/s        %.3e   (stored bonds x steps / wall time)\n",
                stored * steps / seconds);
    std::printf("  time per step         %.3f ms\n", 1e3 * seconds / steps);
    for (const auto& [phase, t] : sim.timers().seconds()) {
      std::printf("    %-20s %.3f ms  (%.1f %%)\n", phase.c_str(), 1e3 * t / steps,
                  100.0 * t / seconds);
    }
    std::printf("  broken bonds          %lld (breakage checked every step)\n",
                static_cast<long long>(sim.broken_bonds()));
    std::printf("  model memory          %.1f B/node + %.2f B/stored bond = %.1f MiB\n",
                sim.node_bytes() / nodes, sim.bond_bytes() / stored,
                (sim.node_bytes() + sim.bond_bytes()) / 1048576.0);
    std::printf("  peak RSS              %.1f MiB = %.1f B/node, %.2f B/stored bond\n",
                peak_rss_bytes() / 1048576.0, peak_rss_bytes() / nodes, peak_rss_bytes() / stored);
  }
  return 0;
}
