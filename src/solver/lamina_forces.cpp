#include "pdimpact/solver/lamina_forces.hpp"

#include <limits>

#include "pdimpact/core/matrix3.hpp"

namespace pdimpact {
namespace {

/// Everything a lamina kernel reads, captured by value.
struct LaminaView {
  LaminaModel m;
  VectorField x, y;
  ScalarField volume;
  VectorField v;  // empty: no rate term (energy evaluation)

  KOKKOS_INLINE_FUNCTION bool interply(std::int64_t b) const {
    return m.family(b) == kInterplyBond;
  }

  /// Pass 1 for node i.
  KOKKOS_INLINE_FUNCTION void kinematics(int i) const {
    double dil = 0, k[9] = {0}, nmat[9] = {0};
    bool vertical = false;
    for (auto b = m.bonds.offsets(i); b < m.bonds.offsets(i + 1); ++b) {
      if (m.bonds.broken(b)) continue;
      const int j = m.bonds.neighbors(b);
      double xi[3], yy[3];
      for (int d = 0; d < 3; ++d) {
        xi[d] = x(j, d) - x(i, d);
        yy[d] = y(j, d) - y(i, d);
      }
      const double length = 1.0 / m.bonds.inv_length(b);
      if (!interply(b)) {
        const double r = sqrt_(yy[0] * yy[0] + yy[1] * yy[1] + yy[2] * yy[2]);
        dil += length * (r - length) * volume(j);
      } else {
        vertical = true;
      }
      for (int p = 0; p < 3; ++p)
        for (int q = 0; q < 3; ++q) {
          k[3 * p + q] += xi[p] * xi[q] * volume(j);
          nmat[3 * p + q] += yy[p] * xi[q] * volume(j);
        }
    }
    m.theta(i) = m.weighted_volume(i) > 0 ? 2.0 * dil / m.weighted_volume(i) : 0.0;
    double kinv[9], f[9], r[9];
    const double scale = k[0] + k[4] + k[8];
    if (vertical && invert3(k, kinv, 1e-12 * scale * scale * scale)) {
      multiply3(nmat, kinv, f);
      polar_rotation3(f, r);
    } else {
      for (int q = 0; q < 9; ++q) r[q] = q % 4 == 0 ? 1.0 : 0.0;  // unused: no intact interply bond
    }
    for (int q = 0; q < 9; ++q) m.rotation(i, q) = r[q];
  }

  /// Shear micromodulus tensor (x-y block) of node i: c13 a a^T + c23 b b^T.
  KOKKOS_INLINE_FUNCTION void shear_tensor(int i, double s[4]) const {
    const double c = m.fiber_cos(i), sn = m.fiber_sin(i), c13 = m.shear13(i), c23 = m.shear23(i);
    s[0] = c13 * c * c + c23 * sn * sn;
    s[1] = s[2] = (c13 - c23) * c * sn;
    s[3] = c13 * sn * sn + c23 * c * c;
  }

  /// Interply shear of bond i -> j: the frame R_ij, the tangential stretch gamma (in that frame)
  /// and the shear stress tau = S gamma.
  KOKKOS_INLINE_FUNCTION void interply_shear(int i, int j, const double yy[3], double length,
                                             double rot[9], double gamma[3], double tau[3]) const {
    double mean[9];
    for (int q = 0; q < 9; ++q) mean[q] = 0.5 * (m.rotation(i, q) + m.rotation(j, q));
    polar_rotation3(mean, rot);
    double local[3], xi[3];
    for (int d = 0; d < 3; ++d) {
      local[d] = rot[d] * yy[0] + rot[3 + d] * yy[1] + rot[6 + d] * yy[2];  // R^T Y
      xi[d] = x(j, d) - x(i, d);
    }
    double g[3] = {local[0] - xi[0], local[1] - xi[1], local[2] - xi[2]};
    const double along = (g[0] * xi[0] + g[1] * xi[1] + g[2] * xi[2]) / (length * length);
    for (int d = 0; d < 3; ++d) gamma[d] = (g[d] - along * xi[d]) / length;
    double si[4], sj[4];
    shear_tensor(i, si);
    shear_tensor(j, sj);
    tau[0] = 0.5 * ((si[0] + sj[0]) * gamma[0] + (si[1] + sj[1]) * gamma[1]);
    tau[1] = 0.5 * ((si[2] + sj[2]) * gamma[0] + (si[3] + sj[3]) * gamma[1]);
    tau[2] = 0;
  }

  /// In-layer bond micromodulus at strain eps (matrix bonds soften in tension), and the
  /// micro-potential per unit length that goes with it.
  KOKKOS_INLINE_FUNCTION double in_layer_stiffness(std::int64_t b, int i, double eps) const {
    const double c = m.micromodulus(b);
    return m.family(b) == kMatrixBond && eps > 0 ? c / (1.0 + eps / m.softening(i)) : c;
  }
  KOKKOS_INLINE_FUNCTION double in_layer_potential(std::int64_t b, int i, double eps) const {
    const double c = m.micromodulus(b), e0 = m.softening(i);
    if (m.family(b) == kMatrixBond && eps > 0) return c * e0 * (eps - e0 * log1p_(eps / e0));
    return 0.5 * c * eps * eps;
  }
  KOKKOS_INLINE_FUNCTION static double log1p_(double v) {
#if KOKKOS_VERSION >= 30700
    return Kokkos::log1p(v);
#else
    return Kokkos::Experimental::log1p(v);
#endif
  }

  /// The deformed bond i -> j of bond b: Y = y_j - y_i, its length r, reference length and strain.
  struct Bond {
    int j;
    double yy[3], r, length, eps;
  };
  KOKKOS_INLINE_FUNCTION Bond bond(int i, std::int64_t b) const {
    Bond s;
    s.j = m.bonds.neighbors(b);
    for (int d = 0; d < 3; ++d) s.yy[d] = y(s.j, d) - y(i, d);
    s.r = sqrt_(s.yy[0] * s.yy[0] + s.yy[1] * s.yy[1] + s.yy[2] * s.yy[2]);
    s.length = 1.0 / m.bonds.inv_length(b);
    s.eps = s.r / s.length - 1.0;
    return s;
  }

  /// Pass 2 for node i.
  KOKKOS_INLINE_FUNCTION void forces(int i, const VectorField& force) const {
    double f[3] = {0, 0, 0};
    const double ki = m.dilatation(i), ti = m.theta(i), mi = m.weighted_volume(i);
    for (auto b = m.bonds.offsets(i); b < m.bonds.offsets(i + 1); ++b) {
      if (m.bonds.broken(b)) continue;
      const Bond s = bond(i, b);
      if (!(s.r > 0)) continue;
      const int j = s.j;
      const double* yy = s.yy;
      const double r = s.r, length = s.length, eps = s.eps;
      const double vj = volume(j);
      // Rate term: tau c eps-dot with the unsoftened micromodulus and tau the mean of the ends.
      double viscous = 0;
      if (v.extent(0) > 0) {
        const double rate = ((v(j, 0) - v(i, 0)) * yy[0] + (v(j, 1) - v(i, 1)) * yy[1] +
                             (v(j, 2) - v(i, 2)) * yy[2]) /
                            (r * length);
        viscous = 0.5 * (m.rate_time(i) + m.rate_time(j)) * m.micromodulus(b) * rate;
      }
      double axial;
      if (!interply(b)) {
        // Irreversible failure; both copies of the bond see the same strain and limits.
        if (eps > m.limit_tension(b) || eps < m.limit_compression(b)) {
          m.bonds.broken(b) = 1;
          continue;
        }
        const double mj = m.weighted_volume(j);
        axial = in_layer_stiffness(b, i, eps) * eps + viscous +
                2.0 * length * (ki * ti / mi + (mj > 0 ? m.dilatation(j) * m.theta(j) / mj : 0.0));
      } else {
        axial = m.micromodulus(b) * eps + viscous;
        double rot[9], gamma[3], tau[3];
        interply_shear(i, j, yy, length, rot, gamma, tau);
        const double limit = m.limit_compression(b);
        const double slide2 =
            (gamma[0] * gamma[0] + gamma[1] * gamma[1] + gamma[2] * gamma[2]) / (limit * limit);
        const double open = eps > 0 ? eps / m.limit_tension(b) : 0.0;
        if (open * open + slide2 >= 1.0) {
          m.bonds.broken(b) = 1;
          continue;
        }
        for (int d = 0; d < 3; ++d) {
          f[d] += (rot[3 * d] * tau[0] + rot[3 * d + 1] * tau[1] + rot[3 * d + 2] * tau[2]) * vj;
        }
      }
      for (int d = 0; d < 3; ++d) f[d] += axial * vj * yy[d] / r;
    }
    for (int d = 0; d < 3; ++d) force(i, d) = f[d];
  }

  KOKKOS_INLINE_FUNCTION double energy_density(int i) const {
    double w = 0;
    for (auto b = m.bonds.offsets(i); b < m.bonds.offsets(i + 1); ++b) {
      if (m.bonds.broken(b)) continue;
      const Bond s = bond(i, b);
      const int j = s.j;
      const double length = s.length, eps = s.eps;
      double wb;
      if (!interply(b)) {
        wb = in_layer_potential(b, i, eps);
      } else {
        double rot[9], gamma[3], tau[3];
        interply_shear(i, j, s.yy, length, rot, gamma, tau);
        wb = 0.5 * m.micromodulus(b) * eps * eps + 0.5 * (gamma[0] * tau[0] + gamma[1] * tau[1]);
      }
      w += 0.5 * wb * length * volume(j);
    }
    return w + 0.5 * m.dilatation(i) * m.theta(i) * m.theta(i);
  }
};

}  // namespace

void compute_lamina_forces(const LaminaModel& model, const VectorField& x, const VectorField& y,
                           const VectorField& velocity, const ScalarField& volume,
                           const VectorField& force, int count) {
  const LaminaView v{model, x, y, volume, velocity};
  Kokkos::parallel_for(
      "pdimpact::lamina_kinematics", NodeRange(0, count),
      KOKKOS_LAMBDA(int i) { v.kinematics(i); });
  Kokkos::parallel_for(
      "pdimpact::lamina_forces", NodeRange(0, count), KOKKOS_LAMBDA(int i) { v.forces(i, force); });
}

void compute_lamina_energy_density(const LaminaModel& model, const VectorField& x,
                                   const VectorField& y, const ScalarField& volume,
                                   const ScalarField& energy, int count) {
  const LaminaView v{model, x, y, volume, VectorField()};
  Kokkos::parallel_for(
      "pdimpact::lamina_kinematics", NodeRange(0, count),
      KOKKOS_LAMBDA(int i) { v.kinematics(i); });
  Kokkos::parallel_for(
      "pdimpact::lamina_energy", NodeRange(0, count),
      KOKKOS_LAMBDA(int i) { energy(i) = v.energy_density(i); });
}

double lamina_strain_energy(const LaminaModel& model, const VectorField& x, const VectorField& y,
                            const ScalarField& volume, int count) {
  ScalarField w("pdimpact::lamina_energy_density", count);
  compute_lamina_energy_density(model, x, y, volume, w, count);
  double total = 0;
  Kokkos::parallel_reduce(
      "pdimpact::lamina_total_energy", NodeRange(0, count),
      KOKKOS_LAMBDA(int i, double& s) { s += w(i) * volume(i); }, total);
  return total;
}

double lamina_stable_time_step(const LaminaModel& model, const ScalarField& density,
                               const ScalarField& volume, int count, double node_spring,
                               double extra_per_volume) {
  const LaminaModel m = model;
  double dt = std::numeric_limits<double>::infinity();
  Kokkos::parallel_reduce(
      "pdimpact::lamina_stable_time_step", NodeRange(0, count),
      KOKKOS_LAMBDA(int i, double& low) {
        double sum = 0, moment = 0;
        for (auto b = m.bonds.offsets(i); b < m.bonds.offsets(i + 1); ++b) {
          const int j = m.bonds.neighbors(b);
          double c = m.micromodulus(b);
          if (m.family(b) == kInterplyBond) {
            const double s = m.shear13(i) > m.shear23(i) ? m.shear13(i) : m.shear23(i);
            c = c > s ? c : s;
          } else {
            moment += volume(j) / m.bonds.inv_length(b);
          }
          sum += volume(j) * c * m.bonds.inv_length(b);
        }
        const double mi = m.weighted_volume(i);
        const double k = m.dilatation(i) < 0 ? -m.dilatation(i) : m.dilatation(i);
        if (mi > 0) sum += 8.0 * k * moment * moment / (mi * mi);
        sum += node_spring / volume(i) + extra_per_volume;
        if (sum > 0) {
          const double undamped = sqrt_(2.0 * density(i) / sum);
          const double zeta = m.rate_time(i) / undamped;
          const double dt_i = undamped * (sqrt_(1.0 + zeta * zeta) - zeta);
          low = dt_i < low ? dt_i : low;
        }
      },
      Kokkos::Min<double>(dt));
  return dt;
}

double lamina_max_node_stiffness(const LaminaModel& model, const ScalarField& volume, int count) {
  const LaminaModel m = model;
  double k = 0;
  Kokkos::parallel_reduce(
      "pdimpact::lamina_max_node_stiffness", NodeRange(0, count),
      KOKKOS_LAMBDA(int i, double& high) {
        double sum = 0;
        for (auto b = m.bonds.offsets(i); b < m.bonds.offsets(i + 1); ++b) {
          sum += volume(m.bonds.neighbors(b)) * m.micromodulus(b) * m.bonds.inv_length(b);
        }
        high = sum * volume(i) > high ? sum * volume(i) : high;
      },
      Kokkos::Max<double>(k));
  return k;
}

}  // namespace pdimpact
