#include "pdimpact/solver/interply_inertia.hpp"

#include <algorithm>
#include <array>
#include <stdexcept>
#include <string>
#include <vector>

namespace pdimpact {
namespace {

/// Pair stiffness kappa V_i V_j at full strength [N/m] of interply bond b = i -> j.
double pair_stiffness(double c, double shear_i, double shear_j, double inv_length, double volume_i,
                      double volume_j) {
  const double shear = 0.5 * (shear_i + shear_j);
  return std::max(c, shear) * inv_length * volume_i * volume_j;
}

}  // namespace

InterplyInertia::InterplyInertia(const LaminaModel& model, const ScalarField& density,
                                 const ScalarField& volume, const VectorField& free, double alpha)
    : model_(model), density_(density), volume_(volume), free_(free), alpha_(alpha) {
  const int n = model.owned;
  const auto offsets = Kokkos::create_mirror_view_and_copy(HostSpace(), model.bonds.offsets);
  const auto neighbors = Kokkos::create_mirror_view_and_copy(HostSpace(), model.bonds.neighbors);
  const auto inv_length = Kokkos::create_mirror_view_and_copy(HostSpace(), model.bonds.inv_length);
  const auto first = Kokkos::create_mirror_view_and_copy(HostSpace(), model.interply_begin);
  const auto micro = Kokkos::create_mirror_view_and_copy(HostSpace(), model.micromodulus);
  const auto s13 = Kokkos::create_mirror_view_and_copy(HostSpace(), model.shear13);
  const auto s23 = Kokkos::create_mirror_view_and_copy(HostSpace(), model.shear23);
  const auto vol = Kokkos::create_mirror_view_and_copy(HostSpace(), volume);
  const auto id = Kokkos::create_mirror_view_and_copy(HostSpace(), model.global_id);

  // Each node's interply links: at most two, to owned nodes.
  std::vector<std::array<std::int64_t, 2>> link(n, {-1, -1});
  std::vector<int> degree(n, 0);
  for (int i = 0; i < n; ++i) {
    for (auto b = first(i); b < offsets(i + 1); ++b) {
      const int j = neighbors(b);
      const std::string at = "the node of global id " + std::to_string(id(i));
      if (j >= n) {
        throw std::invalid_argument(at +
                                    " has an interply pair on another rank: its column "
                                    "would cross ranks; run on fewer ranks");
      }
      if (degree[i] == 2) {
        throw std::invalid_argument(at +
                                    " has more than two interply pairs, so its pairs do "
                                    "not form a column");
      }
      link[i][degree[i]++] = b;
    }
  }
  // Columns from their lower-id ends (owned nodes are in ascending global id), then singletons.
  std::vector<std::int64_t> begin{0}, bond_of_entry;
  std::vector<int> order;
  std::vector<double> stiffness;
  std::vector<char> visited(n, 0);
  const auto shear = [&](int i) { return std::max(s13(i), s23(i)); };
  for (int start = 0; start < n; ++start) {
    if (visited[start] || degree[start] == 2) continue;
    int i = start, before = -1;
    std::int64_t through = -1;  // the bond from `before` to i
    while (true) {
      visited[i] = 1;
      order.push_back(i);
      bond_of_entry.push_back(through);
      stiffness.push_back(through < 0 ? 0.0
                                      : pair_stiffness(micro(through), shear(before), shear(i),
                                                       inv_length(through), vol(before), vol(i)));
      std::int64_t next = -1;
      for (int k = 0; k < degree[i]; ++k) {
        if (!visited[neighbors(link[i][k])]) next = link[i][k];
      }
      if (next < 0) break;
      through = next;
      before = i;
      i = neighbors(next);
    }
    begin.push_back(static_cast<std::int64_t>(order.size()));
    longest_ = std::max(longest_, static_cast<int>(begin.back() - begin[begin.size() - 2]));
  }
  for (int i = 0; i < n; ++i) {
    if (!visited[i]) {
      throw std::invalid_argument("the interply pairs through the node of global id " +
                                  std::to_string(id(i)) + " close a loop, not a column");
    }
  }
  // Each entry's link is the bond from the node before (the one walked from); both copies of a
  // pair share their state.
  const auto copy = [](const auto& values, auto& view, const char* name) {
    using View = std::decay_t<decltype(view)>;
    view = View(std::string(name), values.size());
    auto host = Kokkos::create_mirror_view(view);
    for (std::size_t q = 0; q < values.size(); ++q) host(q) = values[q];
    Kokkos::deep_copy(view, host);
  };
  std::vector<std::int64_t> bonds(bond_of_entry.size());
  for (std::size_t q = 0; q < bonds.size(); ++q)
    bonds[q] = std::max<std::int64_t>(0, bond_of_entry[q]);
  copy(begin, column_begin_, "pdimpact::inertia_columns");
  copy(order, order_, "pdimpact::inertia_order");
  copy(bonds, link_bond_, "pdimpact::inertia_link_bond");
  copy(stiffness, link_stiffness_, "pdimpact::inertia_link_stiffness");
  sweep_ = ScalarField("pdimpact::inertia_sweep", order.size());
  link_weight_ = ScalarField("pdimpact::inertia_link_weight", order.size());
  update_links(VectorField(), ScalarField());
}

void InterplyInertia::update_links(const VectorField& v, const ScalarField& released) const {
  const LaminaModel m = model_;
  const OffsetField begin = column_begin_, link_bond = link_bond_;
  const IndexField order = order_;
  const ScalarField stiffness = link_stiffness_, weight = link_weight_;
  const bool tally = released.extent(0) > 0;
  const double half_beta = 0.5 * beta_;
  Kokkos::parallel_for(
      "pdimpact::interply_inertia_links", NodeRange(0, static_cast<int>(columns())),
      KOKKOS_LAMBDA(int c) {
        for (auto k = begin(c) + 1; k < begin(c + 1); ++k) {
          const auto b = link_bond(k);
          const double now = m.bonds.broken(b) ? 0.0 : (1 - m.interply_damage(b)) * stiffness(k);
          if (tally && now != weight(k)) {
            const int i = order(k - 1), j = order(k);
            double dv2 = 0;
            for (int d = 0; d < 3; ++d) dv2 += (v(i, d) - v(j, d)) * (v(i, d) - v(j, d));
            released(i) += half_beta * (weight(k) - now) * dv2;
          }
          weight(k) = now;
        }
      });
}

void InterplyInertia::solve(const VectorField& f, const VectorField& a) const {
  const OffsetField begin = column_begin_;
  const IndexField order = order_;
  const ScalarField weight = link_weight_, sweep = sweep_, density = density_, volume = volume_;
  const VectorField free = free_;
  const double beta = beta_;
  Kokkos::parallel_for(
      "pdimpact::interply_inertia_solve", NodeRange(0, static_cast<int>(columns())),
      KOKKOS_LAMBDA(int c) {
        const auto first = begin(c), last = begin(c + 1);
        for (int d = 0; d < 3; ++d) {
          // Forward sweep: a(i) holds the modified right-hand side, sweep the upper diagonal.
          double upper_before = 0, rhs_before = 0;  // the entry before's, after elimination
          for (auto k = first; k < last; ++k) {
            const int i = order(k);
            const double w_below = k > first ? beta * weight(k) : 0.0;
            const double w_above = k + 1 < last ? beta * weight(k + 1) : 0.0;
            const bool held = free(i, d) == 0;
            const double diag = held ? 1.0 : density(i) * volume(i) + w_below + w_above;
            const bool below_free = k > first && free(order(k - 1), d) != 0;
            const double below = held || !below_free ? 0.0 : -w_below;
            const bool above_free = k + 1 < last && free(order(k + 1), d) != 0;
            const double upper = held || !above_free ? 0.0 : -w_above;
            const double rhs = held ? 0.0 : volume(i) * f(i, d);
            const double denom = diag - below * upper_before;
            sweep(k) = upper / denom;
            a(i, d) = (rhs - below * rhs_before) / denom;
            upper_before = sweep(k);
            rhs_before = a(i, d);
          }
          for (auto k = last - 2; k >= first; --k) {
            a(order(k), d) -= sweep(k) * a(order(k + 1), d);
          }
        }
      });
}

void InterplyInertia::mass_norm_terms(const VectorField& w, const ScalarField& out) const {
  const OffsetField begin = column_begin_;
  const IndexField order = order_;
  const ScalarField weight = link_weight_, density = density_, volume = volume_;
  const double beta = beta_;
  Kokkos::parallel_for(
      "pdimpact::interply_inertia_norm", NodeRange(0, static_cast<int>(columns())),
      KOKKOS_LAMBDA(int c) {
        for (auto k = begin(c); k < begin(c + 1); ++k) {
          const int i = order(k);
          double sum = 0;
          for (int d = 0; d < 3; ++d) sum += density(i) * volume(i) * w(i, d) * w(i, d);
          // Each link's 1/2 k |w_i - w_j|^2 twice, half at each end.
          for (int side = 0; side < 2; ++side) {
            const auto q = side == 0 ? k : k + 1;
            if ((side == 0 && k == begin(c)) || (side == 1 && k + 1 == begin(c + 1))) continue;
            const int j = order(side == 0 ? k - 1 : k + 1);
            const double s = beta * weight(q);
            for (int d = 0; d < 3; ++d) sum += 0.5 * s * (w(i, d) - w(j, d)) * (w(i, d) - w(j, d));
          }
          out(i) = sum;
        }
      });
}

double InterplyInertia::added_kinetic_energy(const VectorField& v) const {
  const OffsetField begin = column_begin_;
  const IndexField order = order_;
  const ScalarField weight = link_weight_;
  const double beta = beta_;
  double energy = 0;
  Kokkos::parallel_reduce(
      "pdimpact::interply_inertia_energy", NodeRange(0, static_cast<int>(columns())),
      KOKKOS_LAMBDA(int c, double& sum) {
        for (auto k = begin(c) + 1; k < begin(c + 1); ++k) {
          const int i = order(k - 1), j = order(k);
          const double s = beta * weight(k);
          for (int d = 0; d < 3; ++d) sum += 0.5 * s * (v(i, d) - v(j, d)) * (v(i, d) - v(j, d));
        }
      },
      energy);
  return energy;
}

std::size_t InterplyInertia::bytes() const {
  return column_begin_.span() * sizeof(std::int64_t) + order_.span() * sizeof(int) +
         link_bond_.span() * sizeof(std::int64_t) +
         (link_stiffness_.span() + link_weight_.span() + sweep_.span()) * sizeof(double);
}

}  // namespace pdimpact
