#include "pdimpact/solver/viscous_step.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "pdimpact/core/math.hpp"
#include "pdimpact/parallel/comm.hpp"

namespace pdimpact {
namespace {

/// e^-x I_k(x) for k = 0 .. n - 1 (modified Bessel functions, scaled), by Miller's backward
/// recurrence I_{k-1} = I_{k+1} + (2k / x) I_k normalised with e^-x (I_0 + 2 sum I_k) = 1: no
/// overflow for any x > 0.
std::vector<double> scaled_bessel_i(double x, int n) {
  const int start = n + 30 + static_cast<int>(std::sqrt(80.0 * x));
  std::vector<double> values(start + 2, 0.0);
  values[start] = 1e-300;
  for (int k = start; k >= 1; --k) {
    values[k - 1] = values[k + 1] + (2.0 * k / x) * values[k];
    if (values[k - 1] > 1e250) {
      for (int q = k - 1; q <= start; ++q) values[q] *= 1e-250;
    }
  }
  double norm = values[0];
  for (int k = 1; k <= start; ++k) norm += 2 * values[k];
  values.resize(n);
  for (double& v : values) v /= norm;
  return values;
}

/// Gauss-Legendre nodes and weights on [0, 1].
void gauss_legendre(int n, std::vector<double>& nodes, std::vector<double>& weights) {
  nodes.resize(n);
  weights.resize(n);
  for (int i = 0; i < n; ++i) {
    double z = std::cos(3.14159265358979323846 * (i + 0.75) / (n + 0.5)), dp = 0;
    for (int iteration = 0; iteration < 100; ++iteration) {
      double p0 = 1, p1 = z;
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2 * k - 1) * z * p1 - (k - 1) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      dp = n * (z * p1 - p0) / (z * z - 1);
      const double step = p1 / dp;
      z -= step;
      if (std::fabs(step) < 1e-16) break;
    }
    nodes[i] = 0.5 * (1 - z);
    weights[i] = 1 / ((1 - z * z) * dp * dp);
  }
}

/// The dashpot of bond b = i -> j per volume of both ends: tau c / |xi| (tau the mean of both
/// ends'), the same for both stored copies.
KOKKOS_INLINE_FUNCTION double dashpot_coefficient(const LaminaModel& m, int i, int j,
                                                  std::int64_t b) {
  return 0.5 * (m.rate_time(i) + m.rate_time(j)) * m.micromodulus(b) * m.bonds.inv_length(b);
}

/// Chebyshev coefficients of exp(-x (1 + t)) on t in [-1, 1].
std::vector<double> exponential_coefficients(double x, int n) {
  std::vector<double> c = scaled_bessel_i(x, n);
  for (int k = 1; k < n; ++k) c[k] *= (k % 2 ? -2.0 : 2.0);
  return c;
}

/// The worst relative error in the per-step decay 1 - p(s) of the series c (its constant term
/// left out: corrected so that p(0) = 1) against 1 - exp(-dt s), over s in (0, lambda]. With
/// t = -cos(theta), (-1)^k - T_k(t) = (-1)^k 2 sin^2(k theta / 2), so both decays are summed
/// without cancellation near s = 0, where they vanish.
double decay_error(const std::vector<double>& c, int terms, double x) {
  const int samples = std::max(256, 8 * terms);
  double worst = 0;
  for (int q = 1; q <= samples; ++q) {
    const double theta = 3.14159265358979323846 * q / samples;
    double decay = 0;
    for (int k = 1; k < terms; ++k) {
      const double half = std::sin(0.5 * k * theta);
      decay += (k % 2 ? -2.0 : 2.0) * c[k] * half * half;
    }
    const double half = std::sin(0.5 * theta);
    const double exact = -std::expm1(-2 * x * half * half);
    worst = std::max(worst, std::fabs(decay - exact) / exact);
  }
  return worst;
}

}  // namespace

ChebyshevExponential chebyshev_exponential(double x, double tolerance) {
  constexpr int kMostTerms = 400;
  const int n = std::min(kMostTerms + 1, 40 + static_cast<int>(2 * std::sqrt(40.0 * x)));
  ChebyshevExponential series;
  series.exponential = exponential_coefficients(x, n);
  int terms = 2;
  while (terms < n && decay_error(series.exponential, terms, x) > tolerance) ++terms;
  if (terms >= std::min(n, kMostTerms)) {
    throw std::invalid_argument("the rate term needs more than " +
                                std::to_string(std::min(n, kMostTerms) - 1) + " terms per step");
  }
  series.exponential.resize(terms);
  // The mean over the step, integral_0^1 exp(-theta x (1 + t)) d theta, term by term.
  std::vector<double> nodes, weights;
  gauss_legendre(64, nodes, weights);
  series.mean.assign(terms, 0.0);
  for (int q = 0; q < 64; ++q) {
    const auto c = exponential_coefficients(nodes[q] * x, terms);
    for (int k = 0; k < terms; ++k) series.mean[k] += weights[q] * c[k];
  }
  // Both are 1 at s = 0 (t = -1, T_k = (-1)^k) exactly, so that motions the dashpots do not
  // resist (rigid translation, zero modes) keep their velocity to round-off, not to the
  // truncation: the constant term takes the truncated tail's value there.
  for (auto* c : {&series.exponential, &series.mean}) {
    double at_zero = 0;
    for (int k = 0; k < terms; ++k) at_zero += (k % 2 ? -1.0 : 1.0) * (*c)[k];
    (*c)[0] += 1.0 - at_zero;
  }
  return series;
}

DashpotList merge_dashpots(const LaminaModel& model) {
  const int n = model.owned;
  const auto offsets = Kokkos::create_mirror_view_and_copy(HostSpace(), model.bonds.offsets);
  const auto neighbors = Kokkos::create_mirror_view_and_copy(HostSpace(), model.bonds.neighbors);
  std::vector<std::int64_t> node_begin(n + 1, 0), first;
  std::vector<int> ends;
  first.reserve(neighbors.extent(0) + 1);
  ends.reserve(neighbors.extent(0));
  for (int i = 0; i < n; ++i) {
    node_begin[i] = static_cast<std::int64_t>(ends.size());
    for (auto b = offsets(i); b < offsets(i + 1); ++b) {
      // Two merge at most: then both ends' sums are the same whatever the order of their terms.
      const bool joins = b > offsets(i) && neighbors(b) == ends.back() && first.back() == b - 1;
      if (joins) continue;
      first.push_back(b);
      ends.push_back(neighbors(b));
    }
  }
  node_begin[n] = static_cast<std::int64_t>(ends.size());
  first.push_back(n > 0 ? offsets(n) : 0);
  DashpotList list;
  list.offsets = OffsetField("pdimpact::dashpot_offsets", n + 1);
  list.first_bond = OffsetField("pdimpact::dashpot_first_bond", first.size());
  list.neighbors = IndexField("pdimpact::dashpot_neighbors", ends.size());
  const auto copy = [](const auto& values, const auto& view) {
    auto host = Kokkos::create_mirror_view(view);
    for (std::size_t q = 0; q < values.size(); ++q) host(q) = values[q];
    Kokkos::deep_copy(view, host);
  };
  copy(node_begin, list.offsets);
  copy(first, list.first_bond);
  copy(ends, list.neighbors);
  return list;
}

ViscousStep::ViscousStep(const LaminaModel& model, const ScalarField& density,
                         const ScalarField& volume, const VectorField& free, double dt)
    : model_(model),
      list_(merge_dashpots(model)),
      density_(density),
      volume_(volume),
      free_(free),
      dt_(dt) {
  const LaminaModel m = model;
  const int owned = m.owned;
  double lambda = 0;
  Kokkos::parallel_reduce(
      "pdimpact::viscous_spectral_bound", NodeRange(0, owned),
      KOKKOS_LAMBDA(int i, double& high) {
        double sum = 0;
        for (auto b = m.bonds.offsets(i); b < m.bonds.offsets(i + 1); ++b) {
          const int j = m.bonds.neighbors(b);
          sum += volume(j) * dashpot_coefficient(m, i, j, b);
        }
        const double bound = 2 * sum / density(i);
        high = bound > high ? bound : high;
      },
      Kokkos::Max<double>(lambda));
  // Single-precision dashpots (DashpotField) may exceed their coefficients by 2^-23 of each:
  // the bound keeps a margin of 1e-6 over that.
  lambda_ = comm::max(lambda) * (1 + 1e-6);
  if (lambda_ > 0) series_ = chebyshev_exponential(0.5 * dt * lambda_, kTolerance);
  const int rows = static_cast<int>(volume.extent(0));
  for (VectorField* w : {&previous_, &current_, &next_, &result_, &mean_, &mean_force_}) {
    *w = VectorField("pdimpact::viscous_scratch", rows);
  }
  dashpot_ = DashpotField("pdimpact::viscous_dashpots", list_.count());
}

void ViscousStep::set_dashpots(const VectorField& y) const {
  // Per dashpot: sqrt(sum over its intact bonds of tau c (1 - d) / |xi|) e, so that its force
  // on node i per its volume is V_j (s . (w_j - w_i)) s.
  const LaminaModel m = model_;
  const DashpotList list = list_;
  const DashpotField s = dashpot_;
  Kokkos::parallel_for(
      "pdimpact::viscous_dashpots", NodeRange(0, m.owned), KOKKOS_LAMBDA(int i) {
        for (auto p = list.offsets(i); p < list.offsets(i + 1); ++p) {
          const int j = list.neighbors(p);
          double g = 0;
          for (auto b = list.first_bond(p); b < list.first_bond(p + 1); ++b) {
            // A softening interply pair's dashpot softens with it (interply_damage is 0 else).
            if (!m.bonds.broken(b))
              g += (1 - m.interply_damage(b)) * dashpot_coefficient(m, i, j, b);
          }
          const double e0 = y(j, 0) - y(i, 0), e1 = y(j, 1) - y(i, 1), e2 = y(j, 2) - y(i, 2);
          const double r2 = e0 * e0 + e1 * e1 + e2 * e2;
          const double scale = r2 > 0 ? sqrt_(g / r2) : 0.0;
          s(p, 0) = static_cast<float>(scale * e0);
          s(p, 1) = static_cast<float>(scale * e1);
          s(p, 2) = static_cast<float>(scale * e2);
        }
      });
}

void ViscousStep::force(const VectorField& w, const VectorField& out) const {
  const DashpotList list = list_;
  const DashpotField s = dashpot_;
  const ScalarField volume = volume_;
  Kokkos::parallel_for(
      "pdimpact::viscous_forces", NodeRange(0, model_.owned), KOKKOS_LAMBDA(int i) {
        double f[3];
        dashpot_force(list, s, volume, w, i, f);
        for (int d = 0; d < 3; ++d) out(i, d) = f[d];
      });
}

void ViscousStep::apply(const VectorField& y, const VectorField& v, const Halo& halo) {
  const int terms = this->terms();
  if (terms == 0) return;
  const DashpotList list = list_;
  const int n = model_.owned;
  set_dashpots(y);
  // The Chebyshev recurrence on A = (2 / lambda) M^-1 C - I: w_0 = v, w_1 = A v,
  // w_{k+1} = 2 A w_k - w_{k-1}; exp(-dt M^-1 C) v = sum c_k w_k, the mean sum d_k w_k. One
  // kernel a term: node i's A w_k from its bonds, then its next w, both sums.
  const double to_a = 2.0 / lambda_;
  const VectorField result = result_, mean = mean_, free = free_;
  const DashpotField s = dashpot_;
  const ScalarField density = density_, volume = volume_;
  VectorField prev = previous_, cur = current_, next = next_;
  Kokkos::deep_copy(cur, v);
  const double c0 = series_.exponential[0], d0 = series_.mean[0];
  Kokkos::parallel_for(
      "pdimpact::viscous_series_start", NodeRange(0, n), KOKKOS_LAMBDA(int i) {
        for (int d = 0; d < 3; ++d) {
          result(i, d) = c0 * cur(i, d);
          mean(i, d) = d0 * cur(i, d);
        }
      });
  for (int k = 1; k < terms; ++k) {
    halo.exchange(cur);
    const double ck = series_.exponential[k], dk = series_.mean[k];
    const bool first = k == 1;  // w_1 = A w_0; then w_k = 2 A w_{k-1} - w_{k-2}
    Kokkos::parallel_for(
        "pdimpact::viscous_series_term", NodeRange(0, n), KOKKOS_LAMBDA(int i) {
          double f[3];  // -C w_{k-1} at node i, per volume
          dashpot_force(list, s, volume, cur, i, f);
          const double scale = to_a / density(i);
          for (int d = 0; d < 3; ++d) {
            const double aw = -scale * free(i, d) * f[d] - cur(i, d);
            const double w = first ? aw : 2 * aw - prev(i, d);
            next(i, d) = w;
            result(i, d) += ck * w;
            mean(i, d) += dk * w;
          }
        });
    const VectorField oldest = prev;
    prev = cur;
    cur = next;
    next = oldest;
  }
  // The supports' share: the mean viscous force on the held components over the substep.
  halo.exchange(mean);
  force(mean, mean_force_);
  const VectorField fbar = mean_force_;
  const double dt = dt_;
  double dissipated = 0;
  Kokkos::parallel_reduce(
      "pdimpact::viscous_update", NodeRange(0, n),
      KOKKOS_LAMBDA(int i, double& sum) {
        for (int d = 0; d < 3; ++d) {
          const double before = v(i, d);
          const double after = free(i, d) > 0 ? result(i, d) : before;
          v(i, d) = after;
          // Kinetic energy lost, plus the work the supports did to hold their components.
          sum += 0.5 * density(i) * volume(i) * (before * before - after * after) -
                 (1.0 - free(i, d)) * dt * volume(i) * fbar(i, d) * before;
        }
      },
      dissipated);
  dissipated_ += dissipated;
}

}  // namespace pdimpact
