// The contact pair list's rebuild on a run's own deformed positions: a snapshot's coordinates
// plus displacements (say late in a perforation, with fragments flung far), binned over all
// nodes' bounding box and over their bulk (Binning), best of `repeats` builds each.
// usage: pdimpact_bench_pair_list RUN_DIR/mesh.h5 RUN_DIR/snapshot_N.h5 REACH_M [repeats]
#include <Kokkos_Core.hpp>
#include <Teuchos_GlobalMPISession.hpp>
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <vector>

#include "pdimpact/family/bond_list.hpp"
#include "pdimpact/output/hdf5_file.hpp"

int main(int argc, char* argv[]) {
  Teuchos::GlobalMPISession mpi(&argc, &argv, nullptr);
  Kokkos::ScopeGuard kokkos(argc, argv);
  if (argc < 4) {
    std::fprintf(stderr, "usage: %s mesh.h5 snapshot.h5 reach_m [repeats]\n", argv[0]);
    return 2;
  }
  const double reach = std::atof(argv[3]);
  const int repeats = argc > 4 ? std::atoi(argv[4]) : 3;
  using pdimpact::output::H5File;
  H5File mesh(argv[1], H5File::Mode::Read), snapshot(argv[2], H5File::Mode::Read);
  const auto n = static_cast<int>(mesh.rows("coordinates"));
  std::vector<double> x(3 * n), u(3 * n);
  mesh.read("coordinates", H5T_NATIVE_DOUBLE, x.data(), n, 3);
  snapshot.read("displacement", H5T_NATIVE_DOUBLE, u.data(), n, 3);
  pdimpact::VectorField y("y", n);
  auto host = Kokkos::create_mirror_view(y);
  for (int i = 0; i < n; ++i) {
    for (int d = 0; d < 3; ++d) host(i, d) = x[3 * i + d] + u[3 * i + d];
  }
  Kokkos::deep_copy(y, host);
  for (const auto binning : {pdimpact::Binning::WholeBox, pdimpact::Binning::Bulk}) {
    double best = std::numeric_limits<double>::max();
    std::int64_t pairs = 0;
    for (int r = 0; r < repeats; ++r) {
      Kokkos::Timer timer;
      const pdimpact::BondList list = pdimpact::build_bond_list(y, reach, binning);
      best = std::min(best, timer.seconds());
      pairs = list.count();
    }
    std::printf("%s binning: %d nodes, %lld stored pairs within %.4g m, best build %.1f ms\n",
                binning == pdimpact::Binning::Bulk ? "bulk" : "whole-box", n,
                static_cast<long long>(pairs), reach, 1e3 * best);
  }
  return 0;
}
