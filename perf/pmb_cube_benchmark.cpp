// Benchmark: a PMB cube on a simple cubic lattice, horizon 3.015 dx, breakage checks on.
// Prints node-steps/s, bond updates/s, time per step by phase and memory per node and bond.
//
// Bond updates: one per stored bond per step. The bond list is full (each bond stored at both
// ends), so one update is one bond-force evaluation with its breakage test, and a physical bond
// costs two.
//
// usage: pdimpact_bench_pmb_cube <nodes per side> [steps]   (threads: OMP_NUM_THREADS)
#include <Kokkos_Core.hpp>
#include <Teuchos_GlobalMPISession.hpp>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "bench_support.hpp"

int main(int argc, char* argv[]) {
  Teuchos::GlobalMPISession mpi(&argc, &argv, nullptr);
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s <nodes per side> [steps]\n", argv[0]);
    return 2;
  }
  const int side = std::atoi(argv[1]);
  const long steps = argc > 2 ? std::atol(argv[2]) : 50;
  Kokkos::ScopeGuard kokkos(argc, argv);
  bench::quiet_other_ranks();
  std::printf("PMB cube %d^3, %d rank(s) x %d threads, %ld steps\n", side, pdimpact::comm::size(),
              pdimpact::ExecSpace().concurrency(), steps);
  const bench::Timing t = bench::time_steps(bench::pmb_cube_deck(side, steps), steps, true);
  std::printf("  stored bonds per node %.1f\n", t.stored_bonds / t.nodes);
  // All ranks together (each builds the whole model at set-up, then keeps its part), and the
  // largest rank's: what one rank must hold, which distributed set-up is to cut (issue 17).
  const double own = bench::peak_rss_bytes();
  const double rss = pdimpact::comm::sum(own);
  std::printf("  peak RSS              %.1f MiB = %.1f B/node, %.2f B/stored bond%s\n",
              rss / 1048576.0, rss / t.nodes, rss / t.stored_bonds,
              pdimpact::comm::size() > 1 ? " (sum over ranks)" : "");
  if (pdimpact::comm::size() > 1) {
    std::printf("  peak RSS per rank     %.1f MiB (the largest)\n",
                pdimpact::comm::max(own) / 1048576.0);
  }
  return 0;
}
