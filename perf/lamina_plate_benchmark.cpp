// Benchmark: the lamina bond model on a laminate plate at the paper's resolution (0.141 in in
// plane, IM7/8552 [45/0/-45/90]3s smeared into 8 node layers, horizon 2.015 dx), both passes
// (dilatation and layer frames, then forces) with failure checks, and in the same process and
// thread count the PMB cube kernel for the cost-per-bond ratio.
//
// usage: pdimpact_bench_lamina_plate [nodes per side in plane] [steps] [horizon / dx] [smearing]
//        (defaults 180: 259,200 nodes, 100 steps, 2.015, "By Angle"; the shipped paper decks
//        since 2026-12-24: 3.015 Homogeneous; threads: OMP_NUM_THREADS)
#include <Kokkos_Core.hpp>
#include <Teuchos_GlobalMPISession.hpp>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "bench_support.hpp"

namespace {

using bench::list;
using bench::param;

std::string plate_deck(int side, long steps, const std::string& horizon,
                       const std::string& smearing) {
  const std::string length = std::to_string(0.141 * side) + " in";
  return list(
      "pdimpact",
      list("Discretization",
           param("Grid Spacing", "0.141 in") + param("Horizon", horizon + " dx")) +
          list(
              "Materials",
              list("IM7_8552", param("Model", "Lamina") + param("Density", "98.6 lb/ft^3") +
                                   param("E11", "22.05 Msi") + param("E22", "1.355 Msi") +
                                   param("Nu12", "0.356", "double") + param("G12", "0.68 Msi") +
                                   param("Fiber Compression Failure Strain", "-0.01229", "double") +
                                   param("Fiber Tension Failure Strain", "0.01578", "double") +
                                   param("Matrix Compression Failure Strain", "-0.0294", "double") +
                                   param("Matrix Tension Failure Strain", "0.00715", "double") +
                                   param("Matrix Shear Failure Strain", "0.01944", "double") +
                                   param("Mode I Toughness", "1.14 in-lbf/in^2") +
                                   param("Mode II Toughness", "3.52 in-lbf/in^2"))) +
          list(
              "Laminates",
              list("skin", param("Material", "IM7_8552") + param("Layup", "[45/0/-45/90]3s") +
                               param("Ply Thickness", "0.0072 in") + param("Smearing", smearing))) +
          list("Regions", list("plate", param("Shape", "Laminate") + param("Laminate", "skin") +
                                            param("Length", length) + param("Width", length))) +
          bench::expansion_run(steps));
}

}  // namespace

int main(int argc, char* argv[]) {
  Teuchos::GlobalMPISession mpi(&argc, &argv, nullptr);
  const int side = argc > 1 ? std::atoi(argv[1]) : 180;
  const long steps = argc > 2 ? std::atol(argv[2]) : 100;
  const std::string horizon = argc > 3 ? argv[3] : "2.015";
  const std::string smearing = argc > 4 ? argv[4] : "By Angle";
  Kokkos::ScopeGuard kokkos(argc, argv);
  bench::quiet_other_ranks();
  const int threads = pdimpact::ExecSpace().concurrency();
  std::printf(
      "Lamina plate %d x %d x 8 layers, horizon %s dx, smearing %s, %d threads, %ld steps\n", side,
      side, horizon.c_str(), smearing.c_str(), threads, steps);
  const bench::Timing lamina =
      bench::time_steps(plate_deck(side, steps, horizon, smearing), steps, true);
  std::printf("  stored bonds per node %.2f\n", lamina.stored_bonds / lamina.nodes);
  std::printf("PMB cube 40^3 (reference, same process and threads), 30 steps\n");
  const bench::Timing pmb = bench::time_steps(bench::pmb_cube_deck(40, 30), 30, false);
  std::printf(
      "Cost per stored bond and step, bond-force kernels: lamina %.2f ns, PMB %.2f ns, "
      "ratio %.2f\n",
      lamina.kernel_ns_per_bond(), pmb.kernel_ns_per_bond(),
      lamina.kernel_ns_per_bond() / pmb.kernel_ns_per_bond());
  std::printf(
      "Cost per stored bond and step, whole steps:        lamina %.2f ns, PMB %.2f ns, "
      "ratio %.2f\n",
      lamina.ns_per_bond(), pmb.ns_per_bond(), lamina.ns_per_bond() / pmb.ns_per_bond());
  std::printf("Peak RSS %.1f MiB\n", bench::peak_rss_bytes() / 1048576.0);
  return 0;
}
