#include "pdimpact/contact/short_range_forces.hpp"

#include "pdimpact/core/math.hpp"
#include "pdimpact/solver/pmb_bond_force.hpp"

namespace pdimpact {
namespace {

/// One pair's geometry and constants: the overlap d_ij - r (> 0 when repelling), the separation
/// vector e = y_j - y_i, r, d_ij and c_ij.
struct PairOverlap {
  double e[3], r, contact, c;
  double overlap() const { return contact - r; }
};

struct PairRule {
  VectorField y;
  ScalarField spacing, stiffness;
  double radius, scale;

  KOKKOS_INLINE_FUNCTION PairOverlap operator()(int i, int j) const {
    PairOverlap p;
    for (int d = 0; d < 3; ++d) p.e[d] = y(j, d) - y(i, d);
    p.r = sqrt_(p.e[0] * p.e[0] + p.e[1] * p.e[1] + p.e[2] * p.e[2]);
    p.contact = radius * (spacing(i) < spacing(j) ? spacing(i) : spacing(j));
    p.c = scale * bond_stiffness(stiffness(i), stiffness(j));
    return p;
  }
};

}  // namespace

input::SchemaPtr short_range_schema() {
  using namespace input;
  auto s = std::make_shared<Schema>(
      "Repulsion between nodes closer than a contact distance, bonded or not (broken material, "
      "fragments, the plug ahead of a projectile). Absent: off.");
  s->real("Radius Factor", "Contact distance as a fraction of the smaller lattice spacing", "0.9",
          Range{0.0, 1.0, true, false})
      .real("Skin Factor", "Pair-list skin as a fraction of the contact distance", "0.5",
            positive())
      .real("Stiffness Factor", "Repulsion micromodulus as a multiple of the bonds'", "1",
            positive());
  return s;
}

ShortRangeSettings read_short_range(const input::Section& s) {
  return {s.real("Radius Factor"), s.real("Skin Factor"), s.real("Stiffness Factor")};
}

ShortRangeForces::ShortRangeForces(const ShortRangeSettings& settings, const ScalarField& spacing,
                                   const ScalarField& stiffness, const ScalarField& volume)
    : settings_(settings), spacing_(spacing), stiffness_(stiffness), volume_(volume) {
  const auto h = spacing_;
  Kokkos::parallel_reduce(
      "pdimpact::max_spacing", NodeRange(0, static_cast<int>(h.extent(0))),
      KOKKOS_LAMBDA(int i, double& m) { m = h(i) > m ? h(i) : m; },
      Kokkos::Max<double>(max_spacing_));
  built_at_ = VectorField("pdimpact::short_range_built_at", h.extent(0));
}

void ShortRangeForces::rebuild(const VectorField& y) {
  Kokkos::deep_copy(built_at_, y);
  const double reach = settings_.radius_factor * max_spacing_ * (1 + settings_.skin_factor);
  pairs_ = build_bond_list(built_at_, reach);
  ++rebuilds_;
}

void ShortRangeForces::add_forces(const VectorField& y, const VectorField& force) {
  const int n = static_cast<int>(y.extent(0));
  const double half_skin = 0.5 * settings_.skin_factor * settings_.radius_factor;
  const auto h = spacing_;
  const auto built = built_at_;
  // Rebuild when some node moved more than half the skin of its own contact distance (max is
  // exact in any order, so the decision does not depend on threads).
  int stale = rebuilds_ == 0;
  if (!stale) {
    Kokkos::parallel_reduce(
        "pdimpact::short_range_stale", NodeRange(0, n),
        KOKKOS_LAMBDA(int i, int& s) {
          double d2 = 0;
          for (int d = 0; d < 3; ++d) d2 += (y(i, d) - built(i, d)) * (y(i, d) - built(i, d));
          const double limit = half_skin * h(i);
          const int moved = d2 > limit * limit ? 1 : 0;
          s = moved > s ? moved : s;
        },
        Kokkos::Max<int>(stale));
  }
  if (stale > 0) rebuild(y);

  const auto offsets = pairs_.offsets;
  const auto partners = pairs_.neighbors;
  const auto volume = volume_;
  const PairRule rule{y, spacing_, stiffness_, settings_.radius_factor, settings_.stiffness_factor};
  Kokkos::parallel_for(
      "pdimpact::short_range_forces", NodeRange(0, n), KOKKOS_LAMBDA(int i) {
        double f[3] = {0, 0, 0};
        for (auto b = offsets(i); b < offsets(i + 1); ++b) {
          const int j = partners(b);
          const PairOverlap p = rule(i, j);
          if (!(p.overlap() > 0) || !(p.r > 0)) continue;
          const double push = p.c * p.overlap() / p.contact * volume(j) / p.r;
          for (int d = 0; d < 3; ++d) f[d] -= push * p.e[d];
        }
        for (int d = 0; d < 3; ++d) force(i, d) += f[d];
      });
}

double ShortRangeForces::energy(const VectorField& y) const {
  if (rebuilds_ == 0) return 0;
  const auto offsets = pairs_.offsets;
  const auto partners = pairs_.neighbors;
  const auto volume = volume_;
  const PairRule rule{y, spacing_, stiffness_, settings_.radius_factor, settings_.stiffness_factor};
  double e = 0;
  Kokkos::parallel_reduce(
      "pdimpact::short_range_energy", NodeRange(0, static_cast<int>(y.extent(0))),
      KOKKOS_LAMBDA(int i, double& sum) {
        for (auto b = offsets(i); b < offsets(i + 1); ++b) {
          const PairOverlap p = rule(i, partners(b));
          if (!(p.overlap() > 0)) continue;
          // Each pair is listed at both ends: half the pair energy each.
          sum +=
              0.25 * p.c * p.overlap() * p.overlap() / p.contact * volume(i) * volume(partners(b));
        }
      },
      e);
  return e;
}

double ShortRangeForces::stable_step_stiffness() const {
  const auto k = stiffness_;
  const auto volume = volume_;
  const auto h = spacing_;
  const double radius = settings_.radius_factor, scale = settings_.stiffness_factor;
  double worst = 0;
  Kokkos::parallel_reduce(
      "pdimpact::short_range_stiffness", NodeRange(0, static_cast<int>(k.extent(0))),
      KOKKOS_LAMBDA(int i, double& m) {
        const double s = 12.0 * scale * k(i) * volume(i) / (radius * h(i));
        m = s > m ? s : m;
      },
      Kokkos::Max<double>(worst));
  return worst;
}

}  // namespace pdimpact
