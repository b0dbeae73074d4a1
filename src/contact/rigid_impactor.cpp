#include "pdimpact/contact/rigid_impactor.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "pdimpact/parallel/comm.hpp"

namespace pdimpact {

double RigidImpactor::kinetic_energy() const {
  return 0.5 * mass *
         (velocity[0] * velocity[0] + velocity[1] * velocity[1] + velocity[2] * velocity[2]);
}

void apply_contact(RigidImpactor& imp, const VectorField& y, const VectorField& v,
                   const ScalarField& volume, const VectorField& force, int count,
                   const IndexField& global_id) {
  // Each contact's force and depth, kept per node so that the total can be summed in global
  // node order below, whatever the threads and ranks.
  Kokkos::View<double* [4], Kokkos::LayoutRight, MemSpace> contact(
      Kokkos::view_alloc(Kokkos::WithoutInitializing, "pdimpact::contact"), count);
  const ImpactorShape shape = imp.shape;
  const double c[3] = {imp.position[0], imp.position[1], imp.position[2]};
  const double a[3] = {imp.axis[0], imp.axis[1], imp.axis[2]};
  const double w[3] = {imp.velocity[0], imp.velocity[1], imp.velocity[2]};
  const double k = imp.contact_stiffness, mu = imp.friction;
  int touching = 0;
  Kokkos::parallel_reduce(
      "pdimpact::impactor_contact", NodeRange(0, count),
      KOKKOS_LAMBDA(int i, int& touched) {
        const double p[3] = {y(i, 0) - c[0], y(i, 1) - c[1], y(i, 2) - c[2]};
        double n[3];
        const double depth = shape.penetration(p, a, n);
        contact(i, 3) = 0;  // not touching, unless set below (the array is not zeroed)
        if (depth <= 0) return;
        double f[3] = {k * depth * n[0], k * depth * n[1], k * depth * n[2]};
        if (mu > 0) {
          // Coulomb friction against the sliding velocity, regularised near zero slip.
          double slip[3] = {v(i, 0) - w[0], v(i, 1) - w[1], v(i, 2) - w[2]};
          const double vn = slip[0] * n[0] + slip[1] * n[1] + slip[2] * n[2];
          for (int d = 0; d < 3; ++d) slip[d] -= vn * n[d];
          const double speed = sqrt_(slip[0] * slip[0] + slip[1] * slip[1] + slip[2] * slip[2]);
          const double scale = mu * k * depth / (speed + 1e-3);
          for (int d = 0; d < 3; ++d) f[d] -= scale * slip[d];
        }
        for (int d = 0; d < 3; ++d) {
          force(i, d) += f[d] / volume(i);
          contact(i, d) = f[d];
        }
        contact(i, 3) = depth;
        ++touched;
      },
      touching);
  // The contacts of all ranks as (global id, force on the node, depth), summed in global id
  // order.
  auto host = Kokkos::create_mirror_view_and_copy(HostSpace(), contact);
  auto id = Kokkos::create_mirror_view_and_copy(HostSpace(), global_id);
  std::vector<double> mine;
  mine.reserve(5 * touching);
  for (int i = 0; i < count && touching > 0; ++i) {
    if (!(host(i, 3) > 0)) continue;
    mine.push_back(id(i));
    for (int q = 0; q < 4; ++q) mine.push_back(host(i, q));
  }
  const std::vector<double> all = comm::all_gather(mine);
  std::vector<std::size_t> order(all.size() / 5);
  for (std::size_t q = 0; q < order.size(); ++q) order[q] = 5 * q;
  std::sort(order.begin(), order.end(), [&](auto p, auto q) { return all[p] < all[q]; });
  imp.force = {0, 0, 0};
  imp.contact_energy = 0;
  for (const auto at : order) {
    for (int d = 0; d < 3; ++d) imp.force[d] -= all[at + 1 + d];
    imp.contact_energy += 0.5 * k * all[at + 4] * all[at + 4];
  }
}

}  // namespace pdimpact
