// The stable time step from the model's highest mode: velocity Verlet is stable while
// dt <= 2 / omega_max. Silling and Askari's per-node bound takes every neighbour as moving
// against the node along every bond, which no mode of a laminate's family does; the power
// iteration below finds the highest mode of the bonds' forces themselves, of the free model:
// holding components only lowers omega_max (Cauchy's interlacing), so the step holds for any
// boundary conditions (a deck whose every node is held still needs one).
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>

#include "pdimpact/core/random.hpp"
#include "pdimpact/driver/simulation.hpp"
#include "pdimpact/parallel/comm.hpp"
#include "pdimpact/parallel/exact_sum.hpp"

namespace pdimpact {
namespace {

/// Iterations of the power method. Its Rayleigh quotient approaches omega_max^2 from below; where
/// the modes near the top are dense (a lattice's band edge) the shortfall after k iterations is
/// about 1 / (2k) of the band's width there, and a mode that stands a fraction g above the
/// rest but carries only a weight w of the start vector is missed while (1 + g)^(2k) w < 1
/// (w = 1e-6: g up to 12 %, 6 % of the step): both inside the Safety Factor's margin.
constexpr int kIterations = 60;
/// Largest displacement component of the probing mode, in grid spacings: strains of about
/// 1e-7, far below any failure or softening onset, yet far above the positions' round-off.
constexpr double kAmplitude = 1e-8;
constexpr std::uint64_t kStartSeed = 0x5ab1e57e9ULL;
/// With the interply inertia: at most this many estimates, each with the mass made for the
/// step the one before gave, stopping once the step grows by less than kInertiaConverged.
constexpr int kInertiaRounds = 5;
constexpr double kInertiaConverged = 0.02;

/// 1 for every component of `count` nodes: the estimate holds none.
VectorField every_component_free(int count) {
  VectorField free("pdimpact::every_component_free", count);
  Kokkos::deep_copy(free, 1.0);
  return free;
}

double largest_component(const VectorField& u, int count) {
  double high = 0;
  Kokkos::parallel_reduce(
      "pdimpact::mode_largest_component", NodeRange(0, count),
      KOKKOS_LAMBDA(int i, double& h) {
        for (int d = 0; d < 3; ++d) {
          const double a = u(i, d) < 0 ? -u(i, d) : u(i, d);
          h = a > h ? a : h;
        }
      },
      Kokkos::Max<double>(high));
  return comm::max(high);
}

}  // namespace

double Simulation::highest_mode_rate_squared(double node_spring, double extra_per_volume) {
  const int owned = nodes_.owned;
  // A start vector from the nodes' global ids: the same on any partition.
  VectorField mode("pdimpact::mode", owned);
  {
    auto host = Kokkos::create_mirror_view(mode);
    auto id = Kokkos::create_mirror_view_and_copy(HostSpace(), nodes_.global_id);
    for (int i = 0; i < owned; ++i) {
      for (int d = 0; d < 3; ++d) {
        host(i, d) = 2 * random::uniform(kStartSeed, d, static_cast<std::uint64_t>(id(i))) - 1;
      }
    }
    Kokkos::deep_copy(mode, host);
  }

  std::int64_t broken_before = 0;
  for (const auto& model : bond_models_) broken_before += model->broken_bond_copies();

  const ScalarField work("pdimpact::mode_work", owned), mass("pdimpact::mode_mass", owned);
  const auto x = nodes_.x, y = y_, f = f_;
  const auto volume = nodes_.volume, density = properties_.density;
  const double amplitude = kAmplitude * grid_spacing_;
  double rate_squared = 0;
  for (int k = 0; k < kIterations; ++k) {
    const double largest = largest_component(mode, owned);
    // A density or modulus too small or too large to compute with: an infinite omega, which
    // the set-up refuses as a degenerate material.
    if (!std::isfinite(largest)) return std::numeric_limits<double>::infinity();
    if (!(largest > 0)) break;  // no bond moves any node: no mode
    const double unit = 1 / largest;
    Kokkos::parallel_for(
        "pdimpact::mode_positions", NodeRange(0, owned), KOKKOS_LAMBDA(int i) {
          for (int d = 0; d < 3; ++d) y(i, d) = x(i, d) + amplitude * unit * mode(i, d);
        });
    partition_.halo.exchange(y_);
    compute_bond_forces();
    // Rayleigh quotient in the mass inner product, u . K u / u . M u with u = mode / largest
    // and K u = -f / amplitude + D u per volume, D the node's springs as Silling-Askari counts
    // them (2 (k / V + extra)); the next iterate is M^-1 K u (M* with the interply inertia).
    const bool added_mass = inertia_.has_value();
    Kokkos::parallel_for(
        "pdimpact::mode_rayleigh", NodeRange(0, owned), KOKKOS_LAMBDA(int i) {
          const double springs = 2 * (node_spring / volume(i) + extra_per_volume);
          const double inverse = density(i) > 0 ? 1 / density(i) : 0.0;
          double ku = 0, uu = 0;
          for (int d = 0; d < 3; ++d) {
            const double u = unit * mode(i, d), k = springs * u - f(i, d) / amplitude;
            ku += u * k;
            uu += u * u;
            if (added_mass) {
              f(i, d) = k;
              mode(i, d) = u;
            } else {
              mode(i, d) = k * inverse;
            }
          }
          work(i) = volume(i) * ku;
          mass(i) = volume(i) * density(i) * uu;
        });
    if (added_mass) {
      inertia_->mass_norm_terms(mode, mass);
      inertia_->solve(f_, mode);
    }
    rate_squared = exact_sum(work, owned) / exact_sum(mass, owned);
    if (!std::isfinite(rate_squared)) return std::numeric_limits<double>::infinity();
  }
  Kokkos::deep_copy(y_, nodes_.x);
  Kokkos::deep_copy(f_, 0.0);
  a_current_ = false;
  std::int64_t broken_after = 0;
  for (const auto& model : bond_models_) broken_after += model->broken_bond_copies();
  if (comm::sum(broken_after - broken_before) != 0) {
    throw std::logic_error("the stable step's probing mode broke bonds");
  }
  return rate_squared;
}

void Simulation::find_stable_step(const input::Section& solver, double contact_spring,
                                  double short_range_stiffness) {
  stable_step_method_ = solver.text("Stable Step");
  silling_askari_dt_ = stable_step(contact_spring, short_range_stiffness);
  if (stable_step_method_ != "Highest Mode") {
    stable_dt_ = silling_askari_dt_;
    return;
  }
  const auto highest_mode_step = [&](double spring, double extra) {
    return 2 / std::sqrt(highest_mode_rate_squared(spring, extra));
  };
  if (!inertia_) {
    stable_dt_ = highest_mode_step(contact_spring, short_range_stiffness);
    return;
  }
  // The added mass is made for the step before (first Silling-Askari's): each estimate's step
  // is stable with the mass it was found with, and lengthens the next; the last one's mass is
  // kept.
  inertia_->set_free(every_component_free(nodes_.count));
  stable_dt_ = silling_askari_dt_;
  const double safety = solver.real("Safety Factor");
  for (int round = 1; round <= kInertiaRounds && std::isfinite(stable_dt_); ++round) {
    inertia_rounds_ = round;
    inertia_made_for_ = safety * stable_dt_;
    inertia_->set_step(inertia_made_for_);
    stable_dt_ = highest_mode_step(contact_spring, short_range_stiffness);
    if (safety * stable_dt_ < inertia_made_for_ * (1 + kInertiaConverged)) break;
  }
  inertia_->set_free(free_components());
}

void Simulation::find_step_without_contact() {
  if (stable_step_method_ != "Highest Mode") {
    bond_stable_dt_ = stable_step(0, 0);
    return;
  }
  // The estimate holds no component; the run's held ones come back after it.
  if (inertia_) inertia_->set_free(every_component_free(nodes_.count));
  bond_stable_dt_ = 2 / std::sqrt(highest_mode_rate_squared(0, 0));
  if (inertia_) inertia_->set_free(free_components());
}

}  // namespace pdimpact
