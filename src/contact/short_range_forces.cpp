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
                                   const ScalarField& stiffness, const ScalarField& volume,
                                   const IndexField& global_id, int owned)
    : settings_(settings),
      owned_(owned),
      own_spacing_(spacing),
      own_stiffness_(stiffness),
      own_volume_(volume),
      own_id_(global_id) {
  const auto h = spacing;
  double largest = 0;
  Kokkos::parallel_reduce(
      "pdimpact::max_spacing", NodeRange(0, owned),
      KOKKOS_LAMBDA(int i, double& m) { m = h(i) > m ? h(i) : m; }, Kokkos::Max<double>(largest));
  max_spacing_ = comm::max(largest);
}

void ShortRangeForces::rebuild() {
  const double reach = settings_.radius_factor * max_spacing_ * (1 + settings_.skin_factor);
  const int ranks = comm::size();
  // Contact ghosts: owned nodes within reach of each other rank's box, with their constants.
  std::vector<Halo::Neighbor> neighbors;
  std::vector<std::vector<double>> send(ranks);
  if (ranks > 1) {
    auto y = Kokkos::create_mirror_view_and_copy(
        HostSpace(), Kokkos::subview(position_, std::make_pair(0, owned_), Kokkos::ALL));
    std::vector<double> box(6);
    for (int d = 0; d < 3; ++d) {
      box[d] = 1e300;
      box[3 + d] = -1e300;
    }
    for (int i = 0; i < owned_; ++i) {
      for (int d = 0; d < 3; ++d) {
        box[d] = std::min(box[d], y(i, d));
        box[3 + d] = std::max(box[3 + d], y(i, d));
      }
    }
    const std::vector<double> boxes = comm::all_gather(box);
    auto h = Kokkos::create_mirror_view_and_copy(HostSpace(), own_spacing_);
    auto k = Kokkos::create_mirror_view_and_copy(HostSpace(), own_stiffness_);
    auto v = Kokkos::create_mirror_view_and_copy(HostSpace(), own_volume_);
    auto id = Kokkos::create_mirror_view_and_copy(HostSpace(), own_id_);
    for (int q = 0; q < ranks; ++q) {
      if (q == comm::rank()) continue;
      Halo::Neighbor n;
      n.rank = q;
      for (int i = 0; i < owned_; ++i) {
        bool near = true;
        for (int d = 0; d < 3; ++d) {
          near = near && y(i, d) >= boxes[6 * q + d] - reach &&
                 y(i, d) <= boxes[6 * q + 3 + d] + reach;
        }
        if (!near) continue;
        n.send.push_back(i);
        for (double value : {static_cast<double>(id(i)), h(i), k(i), v(i)}) {
          send[q].push_back(value);
        }
      }
      neighbors.push_back(n);
    }
  }
  const auto received = comm::exchange(send);
  int total = owned_;
  for (auto& n : neighbors) {
    n.receive_begin = total;
    n.receive_count = static_cast<int>(received[n.rank].size() / 4);
    total += n.receive_count;
  }
  const VectorField current = position_;
  spacing_ = ScalarField("pdimpact::contact_spacing", total);
  stiffness_ = ScalarField("pdimpact::contact_stiffness", total);
  volume_ = ScalarField("pdimpact::contact_volume", total);
  id_ = IndexField("pdimpact::contact_global_id", total);
  position_ = VectorField("pdimpact::contact_position", total);
  const auto rows = std::make_pair(0, owned_);
  Kokkos::deep_copy(Kokkos::subview(spacing_, rows), Kokkos::subview(own_spacing_, rows));
  Kokkos::deep_copy(Kokkos::subview(stiffness_, rows), Kokkos::subview(own_stiffness_, rows));
  Kokkos::deep_copy(Kokkos::subview(volume_, rows), Kokkos::subview(own_volume_, rows));
  Kokkos::deep_copy(Kokkos::subview(id_, rows), Kokkos::subview(own_id_, rows));
  Kokkos::deep_copy(Kokkos::subview(position_, rows, Kokkos::ALL),
                    Kokkos::subview(current, rows, Kokkos::ALL));
  {
    auto h = Kokkos::create_mirror_view_and_copy(HostSpace(), spacing_);
    auto k = Kokkos::create_mirror_view_and_copy(HostSpace(), stiffness_);
    auto v = Kokkos::create_mirror_view_and_copy(HostSpace(), volume_);
    auto id = Kokkos::create_mirror_view_and_copy(HostSpace(), id_);
    for (const auto& n : neighbors) {
      const auto& in = received[n.rank];
      for (int g = 0; g < n.receive_count; ++g) {
        const int row = n.receive_begin + g;
        id(row) = static_cast<int>(in[4 * g]);
        h(row) = in[4 * g + 1];
        k(row) = in[4 * g + 2];
        v(row) = in[4 * g + 3];
      }
    }
    Kokkos::deep_copy(spacing_, h);
    Kokkos::deep_copy(stiffness_, k);
    Kokkos::deep_copy(volume_, v);
    Kokkos::deep_copy(id_, id);
  }
  halo_ = Halo(std::move(neighbors));
  halo_.exchange(position_);
  built_at_ = VectorField("pdimpact::short_range_built_at", total);
  Kokkos::deep_copy(built_at_, position_);
  pairs_ = build_bond_list(built_at_, reach);
  // Partners in global id order: the same sums on any number of ranks.
  const auto offsets = pairs_.offsets;
  const auto partners = pairs_.neighbors;
  const auto gid = id_;
  Kokkos::parallel_for(
      "pdimpact::short_range_sort", NodeRange(0, owned_), KOKKOS_LAMBDA(int i) {
        for (auto a = offsets(i) + 1; a < offsets(i + 1); ++a) {
          const int v = partners(a);
          auto b = a - 1;
          while (b >= offsets(i) && gid(partners(b)) > gid(v)) {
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
  if (rebuilds_ == 0) position_ = VectorField("pdimpact::contact_position", n);
  const auto rows = std::make_pair(0, n);
  Kokkos::deep_copy(Kokkos::subview(position_, rows, Kokkos::ALL),
                    Kokkos::subview(y, rows, Kokkos::ALL));
  const double half_skin = 0.5 * settings_.skin_factor * settings_.radius_factor;
  const auto h = own_spacing_;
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
          const double limit = half_skin * h(i);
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
  const auto volume = volume_;
  const PairRule rule{position_, spacing_, stiffness_, settings_.radius_factor,
                      settings_.stiffness_factor};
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

double ShortRangeForces::energy() const {
  if (rebuilds_ == 0) return 0;
  const auto offsets = pairs_.offsets;
  const auto partners = pairs_.neighbors;
  const auto volume = volume_;
  const PairRule rule{position_, spacing_, stiffness_, settings_.radius_factor,
                      settings_.stiffness_factor};
  double e = 0;
  Kokkos::parallel_reduce(
      "pdimpact::short_range_energy", NodeRange(0, owned_),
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
  const auto k = own_stiffness_;
  const auto volume = own_volume_;
  const auto h = own_spacing_;
  const double radius = settings_.radius_factor, scale = settings_.stiffness_factor;
  double worst = 0;
  Kokkos::parallel_reduce(
      "pdimpact::short_range_stiffness", NodeRange(0, owned_),
      KOKKOS_LAMBDA(int i, double& m) {
        const double s = 12.0 * scale * k(i) * volume(i) / (radius * h(i));
        m = s > m ? s : m;
      },
      Kokkos::Max<double>(worst));
  return comm::max(worst);
}

}  // namespace pdimpact
