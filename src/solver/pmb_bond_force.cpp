#include "pdimpact/solver/pmb_bond_force.hpp"

#include <cmath>
#include <limits>

namespace pdimpact {
namespace {

/// Functor form (kokkos-kernels style) so the hot loop is one readable struct. `Accumulate`:
/// add to the force (a mixed deck's PMB part after the lamina's) instead of writing it.
template <bool Accumulate>
struct BondForceKernel {
  BondKernelData m_data;
  VectorField m_force;

  /// Node i's bond force sum; `Shared`: its neighbours' constants are its own (not gathered).
  template <bool Shared>
  KOKKOS_INLINE_FUNCTION void sum_bonds(int i, double f[3]) const {
    // Raw restrict pointers: the flag store must not be taken to alias the double arrays, or
    // the bond loop cannot vectorise.
    const double* __restrict y = m_data.y.data();
    const double* __restrict volume = m_data.volume.data();
    const double* __restrict stiffness = m_data.stiffness.data();
    const double* __restrict critical = m_data.critical_stretch.data();
    const int* __restrict neighbors = m_data.neighbors.data();
    const double* __restrict inv_length = m_data.inv_length.data();
    Flag* __restrict broken = m_data.broken.data();

    const double yi0 = y[3 * i], yi1 = y[3 * i + 1], yi2 = y[3 * i + 2];
    const double ki = stiffness[i], si = critical[i], vi = volume[i];
    double f0 = 0, f1 = 0, f2 = 0;
    const std::int64_t begin = m_data.offsets(i), end = m_data.offsets(i + 1);
    // A SIMD reduction reassociates the sums, in an order fixed by the bond list alone, so
    // results still do not depend on the thread count.
    PDIMPACT_SIMD_SUM(f0, f1, f2)
    for (std::int64_t b = begin; b < end; ++b) {
      const std::size_t j = neighbors[b];
      const double e0 = y[3 * j] - yi0, e1 = y[3 * j + 1] - yi1, e2 = y[3 * j + 2] - yi2;
      const double r = sqrt_(e0 * e0 + e1 * e1 + e2 * e2);
      const double stretch = r * inv_length[b] - 1.0;
      const bool was_broken = broken[b];
      // Shared constants: min(s_i, s_j) = s_i, V_j = V_i, (k_i + k_j) / 2 = k_i to the tolerance.
      const double limit = Shared ? si : bond_critical_stretch(si, critical[j]);
      const bool alive = !was_broken & (stretch <= limit) & (r > 0);
      if (!alive & !was_broken) broken[b] = 1;  // irreversible; stores only on failure
      const double c = Shared ? ki : bond_stiffness(ki, stiffness[j]);
      const double scale = alive ? c * stretch * (Shared ? vi : volume[j]) / r : 0.0;
      f0 += scale * e0;
      f1 += scale * e1;
      f2 += scale * e2;
    }
    f[0] = f0;
    f[1] = f1;
    f[2] = f2;
  }

  KOKKOS_INLINE_FUNCTION void operator()(int i) const {
    double f[3];
    if (m_data.shared_constants.extent(0) > 0 && m_data.shared_constants(i)) {
      sum_bonds<true>(i, f);
    } else {
      sum_bonds<false>(i, f);
    }
    for (int d = 0; d < 3; ++d) {
      if (Accumulate) {
        m_force(i, d) += f[d];
      } else {
        m_force(i, d) = f[d];
      }
    }
  }
};

/// A node's spring stiffness per volume on its intact bonds, sum_j V_j c_ij / |xi_ij|.
KOKKOS_INLINE_FUNCTION double intact_bond_stiffness(const BondKernelData& d, int i) {
  double sum = 0;
  for (auto b = d.offsets(i); b < d.offsets(i + 1); ++b) {
    if (d.broken(b)) continue;
    const int j = d.neighbors(b);
    sum += d.volume(j) * bond_stiffness(d.stiffness(i), d.stiffness(j)) * d.inv_length(b);
  }
  return sum;
}

}  // namespace

FlagField mark_shared_constants(const BondKernelData& d, int count) {
  FlagField shared("pdimpact::shared_constants", count);
  Kokkos::parallel_for(
      "pdimpact::mark_shared_constants", NodeRange(0, count), KOKKOS_LAMBDA(int i) {
        bool same = true;
        const double ki = d.stiffness(i);
        for (auto b = d.offsets(i); b < d.offsets(i + 1); ++b) {
          const int j = d.neighbors(b);
          same &= d.volume(j) == d.volume(i) && d.critical_stretch(j) == d.critical_stretch(i) &&
                  std::fabs(d.stiffness(j) - ki) <= kSharedStiffnessTolerance * std::fabs(ki);
        }
        shared(i) = same;
      });
  return shared;
}

void compute_bond_forces(const BondKernelData& data, const VectorField& force, int count) {
  Kokkos::parallel_for("pdimpact::bond_forces", NodeRange(0, count),
                       BondForceKernel<false>{data, force});
}

void add_bond_forces(const BondKernelData& data, const VectorField& force, int count) {
  Kokkos::parallel_for("pdimpact::add_bond_forces", NodeRange(0, count),
                       BondForceKernel<true>{data, force});
}

void compute_strain_energy_density(const BondKernelData& d, const ScalarField& energy, int count) {
  Kokkos::parallel_for(
      "pdimpact::strain_energy_density", NodeRange(0, count), KOKKOS_LAMBDA(int i) {
        double w = 0;
        for (auto b = d.offsets(i); b < d.offsets(i + 1); ++b) {
          if (d.broken(b)) continue;
          const int j = d.neighbors(b);
          const double e0 = d.y(j, 0) - d.y(i, 0), e1 = d.y(j, 1) - d.y(i, 1),
                       e2 = d.y(j, 2) - d.y(i, 2);
          const double length = 1.0 / d.inv_length(b);
          const double stretch = sqrt_(e0 * e0 + e1 * e1 + e2 * e2) * d.inv_length(b) - 1.0;
          w += bond_energy(bond_stiffness(d.stiffness(i), d.stiffness(j)), stretch, length) *
               d.volume(j);
        }
        energy(i) = 0.5 * w;
      });
}

double total_strain_energy(const BondKernelData& d, int count) {
  ScalarField energy("pdimpact::strain_energy_density", count);
  compute_strain_energy_density(d, energy, count);
  double total = 0;
  Kokkos::parallel_reduce(
      "pdimpact::total_strain_energy", NodeRange(0, count),
      KOKKOS_LAMBDA(int i, double& sum) { sum += energy(i) * d.volume(i); }, total);
  return total;
}

void compute_node_bond_stiffness(const BondKernelData& d, const ScalarField& stiffness, int count) {
  Kokkos::parallel_for(
      "pdimpact::node_bond_stiffness", NodeRange(0, count),
      KOKKOS_LAMBDA(int i) { stiffness(i) = intact_bond_stiffness(d, i); });
}

double stable_time_step(const BondKernelData& d, const ScalarField& density, int count,
                        double node_spring, double extra_per_volume) {
  double dt = std::numeric_limits<double>::infinity();
  Kokkos::parallel_reduce(
      "pdimpact::stable_time_step", NodeRange(0, count),
      KOKKOS_LAMBDA(int i, double& m) {
        const double sum = intact_bond_stiffness(d, i);
        if (sum > 0) {
          const double dt_i =
              sqrt_(2.0 * density(i) / (sum + node_spring / d.volume(i) + extra_per_volume));
          m = dt_i < m ? dt_i : m;
        }
      },
      Kokkos::Min<double>(dt));
  return dt;
}

double max_node_stiffness(const BondKernelData& d, int count) {
  double k = 0;
  Kokkos::parallel_reduce(
      "pdimpact::max_node_stiffness", NodeRange(0, count),
      KOKKOS_LAMBDA(int i, double& m) {
        double sum = 0;
        for (auto b = d.offsets(i); b < d.offsets(i + 1); ++b) {
          const int j = d.neighbors(b);
          sum += d.volume(j) * bond_stiffness(d.stiffness(i), d.stiffness(j)) * d.inv_length(b);
        }
        m = sum * d.volume(i) > m ? sum * d.volume(i) : m;
      },
      Kokkos::Max<double>(k));
  return k;
}

}  // namespace pdimpact
