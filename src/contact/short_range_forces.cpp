#include "pdimpact/contact/short_range_forces.hpp"

#include <algorithm>
#include <vector>

#include "pdimpact/core/math.hpp"
#include "pdimpact/parallel/comm.hpp"
#include "pdimpact/solver/pmb_bond_force.hpp"

namespace pdimpact {
namespace {

/// One pair's geometry and constants: the overlap d_ij - r (> 0 when repelling), the separation
/// vector e = y_j - y_i, r, d_ij and c_ij.
struct PairOverlap {
  double e[3], r, contact, c;
  double overlap() const { return contact - r; }
};

using Constants = ShortRangeForces::Constants;
constexpr int kId = 0, kSpacing = 1, kStiffness = 2, kVolume = 3;

struct PairRule {
  VectorField y;
  Constants node;
  double radius, scale;

  KOKKOS_INLINE_FUNCTION PairOverlap operator()(int i, int j) const {
    PairOverlap p;
    for (int d = 0; d < 3; ++d) p.e[d] = y(j, d) - y(i, d);
    p.r = sqrt_(p.e[0] * p.e[0] + p.e[1] * p.e[1] + p.e[2] * p.e[2]);
    const double hi = node(i, kSpacing), hj = node(j, kSpacing);
    p.contact = radius * (hi < hj ? hi : hj);
    p.c = scale * bond_stiffness(node(i, kStiffness), node(j, kStiffness));
    return p;
  }
};

/// The contact halo: to every other rank, the owned nodes (rows of `position` below `owned`)
/// within `reach` of the bounding box of that rank's owned nodes; from it, the ones it sends,
/// placed after the owned rows in rank order.
std::vector<Halo::Neighbor> contact_neighbors(const VectorField& position, int owned,
                                              double reach) {
  const int ranks = comm::size();
  if (ranks == 1) return {};
  auto y = Kokkos::create_mirror_view_and_copy(
      HostSpace(), Kokkos::subview(position, std::make_pair(0, owned), Kokkos::ALL));
  std::vector<double> box = {1e300, 1e300, 1e300, -1e300, -1e300, -1e300};
  for (int i = 0; i < owned; ++i) {
    for (int d = 0; d < 3; ++d) {
      box[d] = std::min(box[d], y(i, d));
      box[3 + d] = std::max(box[3 + d], y(i, d));
    }
  }
  const std::vector<double> boxes = comm::all_gather(box);
  std::vector<Halo::Neighbor> neighbors;
  std::vector<std::vector<std::int64_t>> counts(ranks);
  for (int q = 0; q < ranks; ++q) {
    if (q == comm::rank()) continue;
    Halo::Neighbor n;
    n.rank = q;
    const double* b = &boxes[6 * q];
    for (int i = 0; i < owned; ++i) {
      bool near = true;
      for (int d = 0; d < 3; ++d)
        near = near && y(i, d) >= b[d] - reach && y(i, d) <= b[3 + d] + reach;
      if (near) n.send.push_back(i);
    }
    counts[q] = {static_cast<std::int64_t>(n.send.size())};
    neighbors.push_back(n);
  }
  const auto received = comm::exchange(counts);
  int row = owned;
  for (auto& n : neighbors) {
    n.receive_begin = row;
    n.receive_count = static_cast<int>(received[n.rank][0]);
    row += n.receive_count;
  }
  return neighbors;
}

/// The pairs of `all` (built at the current positions with the largest nodes' reach) that can
/// overlap before the next build: between builds node i moves at most half its skin, s rho h_i / 2
/// (add_forces' rule), so a pair built farther apart than rho min(h_i, h_j) + s rho (h_i + h_j) / 2
/// stays apart, and dropping it changes no force. Where spacings differ (a resin noodle's beside
/// thin plies) the common reach holds many times the pairs that matter.
BondList reachable_pairs(const BondList& all, const Constants& node, double radius, double skin) {
  const int rows = static_cast<int>(all.offsets.extent(0)) - 1;
  const auto offsets = all.offsets;
  const auto neighbors = all.neighbors;
  const auto inv_length = all.inv_length;
  auto reachable = KOKKOS_LAMBDA(int i, std::int64_t b) {
    const double hi = node(i, kSpacing), hj = node(neighbors(b), kSpacing);
    const double cutoff = radius * ((hi < hj ? hi : hj) + 0.5 * skin * (hi + hj));
    return cutoff * inv_length(b) >= 1.0 - 1e-12;  // r <= cutoff, with a margin for rounding
  };
  BondList kept;
  kept.offsets = OffsetField("pdimpact::short_range_offsets", rows + 1);
  const auto out = kept.offsets;
  Kokkos::parallel_for(
      "pdimpact::short_range_count", NodeRange(0, rows), KOKKOS_LAMBDA(int i) {
        std::int64_t count = 0;
        for (auto b = offsets(i); b < offsets(i + 1); ++b) count += reachable(i, b) ? 1 : 0;
        out(i + 1) = count;
      });
  Kokkos::parallel_scan(
      "pdimpact::short_range_offsets", Kokkos::RangePolicy<ExecSpace>(1, rows + 1),
      KOKKOS_LAMBDA(int i, std::int64_t& sum, bool last) {
        sum += out(i);
        if (last) out(i) = sum;
      });
  std::int64_t total = 0;
  Kokkos::deep_copy(total, Kokkos::subview(out, rows));
  kept.neighbors = IndexField("pdimpact::short_range_partners", total);
  const auto partners = kept.neighbors;
  Kokkos::parallel_for(
      "pdimpact::short_range_keep", NodeRange(0, rows), KOKKOS_LAMBDA(int i) {
        auto k = out(i);
        for (auto b = offsets(i); b < offsets(i + 1); ++b) {
          if (reachable(i, b)) partners(k++) = neighbors(b);
        }
      });
  return kept;
}

}  // namespace

ShortRangeForces::ShortRangeForces(const ShortRangeSettings& settings, const ScalarField& spacing,
                                   const ScalarField& stiffness, const ScalarField& volume,
                                   const IndexField& global_id, int owned)
    : settings_(settings), owned_(owned), own_("pdimpact::short_range_constants", owned) {
  const auto c = own_;
  double largest = 0;
  Kokkos::parallel_reduce(
      "pdimpact::short_range_constants", NodeRange(0, owned),
      KOKKOS_LAMBDA(int i, double& m) {
        c(i, kId) = global_id(i);
        c(i, kSpacing) = spacing(i);
        c(i, kStiffness) = stiffness(i);
        c(i, kVolume) = volume(i);
        m = spacing(i) > m ? spacing(i) : m;
      },
      Kokkos::Max<double>(largest));
  max_spacing_ = comm::max(largest);
}

void ShortRangeForces::rebuild() {
  const double reach = settings_.radius_factor * max_spacing_ * (1 + settings_.skin_factor);
  std::vector<Halo::Neighbor> neighbors = contact_neighbors(position_, owned_, reach);
  int rows = owned_;
  for (const auto& n : neighbors) rows += n.receive_count;
  const VectorField current = position_;
  node_ = Constants("pdimpact::contact_constants", rows);
  position_ = VectorField("pdimpact::contact_position", rows);
  const auto owned = std::make_pair(0, owned_);
  Kokkos::deep_copy(Kokkos::subview(node_, owned, Kokkos::ALL), own_);
  Kokkos::deep_copy(Kokkos::subview(position_, owned, Kokkos::ALL),
                    Kokkos::subview(current, owned, Kokkos::ALL));
  halo_ = Halo(std::move(neighbors));
  halo_.exchange(node_);
  halo_.exchange(position_);
  built_at_ = VectorField("pdimpact::short_range_built_at", rows);
  Kokkos::deep_copy(built_at_, position_);
  pairs_ = reachable_pairs(build_bond_list(built_at_, reach, Binning::Bulk), node_,
                           settings_.radius_factor, settings_.skin_factor);
  // Partners in global id order: the same sums on any number of ranks.
  const auto offsets = pairs_.offsets;
  const auto partners = pairs_.neighbors;
  const auto node = node_;
  Kokkos::parallel_for(
      "pdimpact::short_range_sort", NodeRange(0, owned_), KOKKOS_LAMBDA(int i) {
        for (auto a = offsets(i) + 1; a < offsets(i + 1); ++a) {
          const int v = partners(a);
          auto b = a - 1;
          while (b >= offsets(i) && node(partners(b), kId) > node(v, kId)) {
            partners(b + 1) = partners(b);
            --b;
          }
          partners(b + 1) = v;
        }
      });
  ++rebuilds_;
}

void ShortRangeForces::add_forces(const VectorField& y, const VectorField& force) {
  const int n = owned_;
  restored_energy_.reset();
  if (rebuilds_ == 0) position_ = VectorField("pdimpact::contact_position", n);
  const auto rows = std::make_pair(0, n);
  Kokkos::deep_copy(Kokkos::subview(position_, rows, Kokkos::ALL),
                    Kokkos::subview(y, rows, Kokkos::ALL));
  const double half_skin = 0.5 * settings_.skin_factor * settings_.radius_factor;
  const auto c = own_;
  const auto built = built_at_;
  const auto p = position_;
  // Rebuild when some node moved more than half the skin of its own contact distance (max is
  // exact in any order, so the decision does not depend on threads or ranks).
  int stale = rebuilds_ == 0;
  if (!stale) {
    Kokkos::parallel_reduce(
        "pdimpact::short_range_stale", NodeRange(0, n),
        KOKKOS_LAMBDA(int i, int& s) {
          double d2 = 0;
          for (int d = 0; d < 3; ++d) d2 += (p(i, d) - built(i, d)) * (p(i, d) - built(i, d));
          const double limit = half_skin * c(i, kSpacing);
          const int moved = d2 > limit * limit ? 1 : 0;
          s = moved > s ? moved : s;
        },
        Kokkos::Max<int>(stale));
    stale = comm::max(stale);
  }
  if (stale > 0) {
    rebuild();
  } else {
    halo_.exchange(position_);
  }

  const auto offsets = pairs_.offsets;
  const auto partners = pairs_.neighbors;
  const auto node = node_;
  const PairRule rule{position_, node_, settings_.radius_factor, settings_.stiffness_factor};
  Kokkos::parallel_for(
      "pdimpact::short_range_forces", NodeRange(0, n), KOKKOS_LAMBDA(int i) {
        double f[3] = {0, 0, 0};
        for (auto b = offsets(i); b < offsets(i + 1); ++b) {
          const int j = partners(b);
          const PairOverlap p = rule(i, j);
          if (!(p.overlap() > 0) || !(p.r > 0)) continue;
          const double push = p.c * p.overlap() / p.contact * node(j, kVolume) / p.r;
          for (int d = 0; d < 3; ++d) f[d] -= push * p.e[d];
        }
        for (int d = 0; d < 3; ++d) force(i, d) += f[d];
      });
}

double ShortRangeForces::energy() const {
  if (restored_energy_) return *restored_energy_;
  if (rebuilds_ == 0) return 0;
  const auto offsets = pairs_.offsets;
  const auto partners = pairs_.neighbors;
  const auto node = node_;
  const PairRule rule{position_, node_, settings_.radius_factor, settings_.stiffness_factor};
  double e = 0;
  Kokkos::parallel_reduce(
      "pdimpact::short_range_energy", NodeRange(0, owned_),
      KOKKOS_LAMBDA(int i, double& sum) {
        for (auto b = offsets(i); b < offsets(i + 1); ++b) {
          const PairOverlap p = rule(i, partners(b));
          if (!(p.overlap() > 0)) continue;
          // Each pair is listed at both ends: half the pair energy each.
          sum += 0.25 * p.c * p.overlap() * p.overlap() / p.contact * node(i, kVolume) *
                 node(partners(b), kVolume);
        }
      },
      e);
  return e;
}

double ShortRangeForces::stable_step_stiffness() const {
  const auto c = own_;
  const double radius = settings_.radius_factor, scale = settings_.stiffness_factor;
  double worst = 0;
  Kokkos::parallel_reduce(
      "pdimpact::short_range_stiffness", NodeRange(0, owned_),
      KOKKOS_LAMBDA(int i, double& m) {
        const double s =
            12.0 * scale * c(i, kStiffness) * c(i, kVolume) / (radius * c(i, kSpacing));
        m = s > m ? s : m;
      },
      Kokkos::Max<double>(worst));
  return comm::max(worst);
}

}  // namespace pdimpact
