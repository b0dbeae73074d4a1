// Benchmark: how close the PMB bond loop runs to what this machine can do with the same memory
// traffic. On the PMB cube (as pdimpact_bench_pmb_cube builds it), three loops over the same
// full bond list, each node summing its own bonds, timed over the same sweeps:
//   production  the bond-force kernel (compute_bond_forces: stretch, sqrt, failure test, force);
//   gathers     the same loads (per bond: neighbour, 1/|xi|, flag; per neighbour: position,
//               volume, micromodulus, critical stretch) and a sum that uses each of them, with
//               no sqrt, division or failure test: the ceiling of the loop's memory traffic;
//   stream      the per-bond arrays alone (neighbour, 1/|xi|, flag), no gathers: the ceiling of
//               streaming 13 B per bond.
// Prints bond updates per second (stored bonds x sweeps / wall time) of each, best of three.
//
// usage: pdimpact_bench_bond_loop_ceiling <nodes per side> [sweeps]   (threads: OMP_NUM_THREADS)
#include <Kokkos_Core.hpp>
#include <Teuchos_GlobalMPISession.hpp>
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <functional>

#include "bench_support.hpp"
#include "pdimpact/solver/pmb_bond_force.hpp"

namespace {

using pdimpact::BondKernelData;
using pdimpact::Flag;
using pdimpact::NodeRange;
using pdimpact::VectorField;

/// The production loop's loads, each used, nothing else.
void gather_loop(const BondKernelData& d, const VectorField& out, int count) {
  Kokkos::parallel_for(
      "bench::gathers", NodeRange(0, count), KOKKOS_LAMBDA(int i) {
        const double* __restrict y = d.y.data();
        const double* __restrict volume = d.volume.data();
        const double* __restrict stiffness = d.stiffness.data();
        const double* __restrict critical = d.critical_stretch.data();
        const int* __restrict neighbors = d.neighbors.data();
        const double* __restrict inv_length = d.inv_length.data();
        const Flag* __restrict broken = d.broken.data();
        double f0 = 0, f1 = 0, f2 = 0;
        PDIMPACT_SIMD_SUM(f0, f1, f2)
        for (std::int64_t b = d.offsets(i); b < d.offsets(i + 1); ++b) {
          const std::size_t j = neighbors[b];
          const double scale = (volume[j] + stiffness[j] + critical[j] + broken[b]) * inv_length[b];
          f0 += scale * y[3 * j];
          f1 += scale * y[3 * j + 1];
          f2 += scale * y[3 * j + 2];
        }
        out(i, 0) = f0;
        out(i, 1) = f1;
        out(i, 2) = f2;
      });
}

/// The per-bond arrays alone.
void stream_loop(const BondKernelData& d, const VectorField& out, int count) {
  Kokkos::parallel_for(
      "bench::stream", NodeRange(0, count), KOKKOS_LAMBDA(int i) {
        const int* __restrict neighbors = d.neighbors.data();
        const double* __restrict inv_length = d.inv_length.data();
        const Flag* __restrict broken = d.broken.data();
        double f0 = 0, f1 = 0, f2 = 0;
        PDIMPACT_SIMD_SUM(f0, f1, f2)
        for (std::int64_t b = d.offsets(i); b < d.offsets(i + 1); ++b) {
          f0 += inv_length[b];
          f1 += neighbors[b];
          f2 += broken[b];
        }
        out(i, 0) = f0;
        out(i, 1) = f1;
        out(i, 2) = f2;
      });
}

/// Best of three timings of `sweeps` calls [s].
double best_of_three(long sweeps, const std::function<void()>& sweep) {
  double best = 1e300;
  for (int round = 0; round < 3; ++round) {
    sweep();  // warm-up
    Kokkos::fence();
    Kokkos::Timer timer;
    for (long s = 0; s < sweeps; ++s) sweep();
    Kokkos::fence();
    best = std::min(best, timer.seconds());
  }
  return best;
}

}  // namespace

int main(int argc, char* argv[]) {
  Teuchos::GlobalMPISession mpi(&argc, &argv, nullptr);
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s <nodes per side> [sweeps]\n", argv[0]);
    return 2;
  }
  const int side = std::atoi(argv[1]);
  const long sweeps = argc > 2 ? std::atol(argv[2]) : 50;
  Kokkos::ScopeGuard kokkos(argc, argv);
  const auto deck = pdimpact::input::Deck::parse(bench::pmb_cube_deck(side, 1), "benchmark",
                                                 *pdimpact::deck_schema());
  pdimpact::Simulation sim(deck);
  sim.step();  // positions off the lattice, as in a run
  const BondKernelData d = sim.bond_data();
  const int n = sim.nodes().owned;
  const double bonds = static_cast<double>(sim.bonds().count());
  const VectorField out("bench::out", n);
  std::printf(
      "PMB cube %d^3, %d threads, %.0f stored bonds (%.1f per node), %ld sweeps, best of 3\n", side,
      pdimpact::ExecSpace().concurrency(), bonds, bonds / n, sweeps);
  struct Loop {
    const char* name;
    std::function<void()> sweep;
  };
  const Loop loops[] = {
      {"production", [&] { pdimpact::compute_bond_forces(d, out, n); }},
      {"gathers", [&] { gather_loop(d, out, n); }},
      {"stream", [&] { stream_loop(d, out, n); }},
  };
  double production = 0;
  for (const Loop& loop : loops) {
    const double seconds = best_of_three(sweeps, loop.sweep);
    const double rate = bonds * sweeps / seconds;
    if (production == 0) production = rate;
    std::printf("  %-11s %.3e bond updates/s  %.3f ns per stored bond  (production / this %.2f)\n",
                loop.name, rate, 1e9 / rate, production / rate);
  }
  return 0;
}
