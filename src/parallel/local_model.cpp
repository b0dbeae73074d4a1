#include "pdimpact/parallel/local_model.hpp"

#include <cstring>

#include "pdimpact/core/device_array.hpp"

namespace pdimpact {
namespace {

/// The rows `rows` of a rank-1 or rank-2 LayoutRight view (an empty view stays empty).
template <class View, class Index>
View take_rows(const View& v, const std::vector<Index>& rows) {
  if (v.extent(0) == 0) return v;
  auto from = Kokkos::create_mirror_view_and_copy(HostSpace(), v);
  const std::size_t width = v.span() / v.extent(0);
  View out(v.label(), rows.size());
  auto to = Kokkos::create_mirror_view(out);
  using T = typename View::value_type;
  for (std::size_t k = 0; k < rows.size(); ++k) {
    std::memcpy(to.data() + k * width, from.data() + static_cast<std::size_t>(rows[k]) * width,
                width * sizeof(T));
  }
  Kokkos::deep_copy(out, to);
  return out;
}

}  // namespace

Nodes take_node_rows(const Nodes& nodes, const std::vector<int>& rows, int owned) {
  Nodes local;
  local.count = static_cast<int>(rows.size());
  local.owned = owned;
  local.x = take_rows(nodes.x, rows);
  local.volume = take_rows(nodes.volume, rows);
  local.material = take_rows(nodes.material, rows);
  local.region = take_rows(nodes.region, rows);
  local.layer = take_rows(nodes.layer, rows);
  local.fiber_angle = take_rows(nodes.fiber_angle, rows);
  local.ply = take_rows(nodes.ply, rows);
  local.global_id = take_rows(nodes.global_id, rows);
  return local;
}

Nodes local_nodes(const Nodes& nodes, const Partition& p) {
  return take_node_rows(nodes, p.local_to_global, p.owned);
}

/// The owned nodes' bonds (`bond_of`: their rows in `bonds`) with partners renumbered to local
/// rows.
BondList local_bonds(const BondList& bonds, const Partition& p,
                     const std::vector<std::int64_t>& bond_of) {
  const auto offsets = Kokkos::create_mirror_view_and_copy(HostSpace(), bonds.offsets);
  const auto neighbors = Kokkos::create_mirror_view_and_copy(HostSpace(), bonds.neighbors);
  std::vector<std::int64_t> local_offsets(p.local_count() + 1, 0);
  std::vector<int> local_neighbors;
  local_neighbors.reserve(bond_of.size());
  for (int i = 0; i < p.owned; ++i) {
    const int g = p.local_to_global[i];
    for (auto b = offsets(g); b < offsets(g + 1); ++b) {
      local_neighbors.push_back(p.global_to_local[neighbors(b)]);
    }
    local_offsets[i + 1] = static_cast<std::int64_t>(local_neighbors.size());
  }
  for (int i = p.owned; i < p.local_count(); ++i) local_offsets[i + 1] = local_offsets[i];
  BondList local;
  local.offsets = to_device(local_offsets, bonds.offsets.label());
  local.neighbors = to_device(local_neighbors, bonds.neighbors.label());
  local.inv_length = take_rows(bonds.inv_length, bond_of);
  local.broken = take_rows(bonds.broken, bond_of);
  return local;
}

BondList local_bonds(const BondList& bonds, const Partition& p) {
  return local_bonds(bonds, p, p.global_bonds());
}

NodeProperties local_properties(const NodeProperties& properties, const Partition& p) {
  return NodeProperties{take_rows(properties.density, p.local_to_global),
                        take_rows(properties.stiffness, p.local_to_global),
                        take_rows(properties.critical_stretch, p.local_to_global)};
}

LaminaModel local_lamina_model(const LaminaModel& model, const Partition& p,
                               const IndexField& global_id) {
  const auto& rows = p.local_to_global;
  const std::vector<std::int64_t> bond_of = p.global_bonds();
  LaminaModel m = model;
  m.bonds = local_bonds(model.bonds, p, bond_of);
  m.owned = p.owned;
  m.global_id = global_id;
  for_each_array(m, [&](const char*, auto& view, ArrayRows at, ArrayRole) {
    if (at == ArrayRows::Node) view = take_rows(view, rows);
    if (at == ArrayRows::Bond) view = take_rows(view, bond_of);
  });

  // Interply bonds, slots and pairs: a local pair for each pair with an owned end.
  const auto offsets = Kokkos::create_mirror_view_and_copy(HostSpace(), model.bonds.offsets);
  const auto begin = Kokkos::create_mirror_view_and_copy(HostSpace(), model.interply_begin);
  const auto slot = Kokkos::create_mirror_view_and_copy(HostSpace(), model.interply_slot);
  const auto pair = Kokkos::create_mirror_view_and_copy(HostSpace(), model.interply_pair);
  const auto local_offsets = Kokkos::create_mirror_view_and_copy(HostSpace(), m.bonds.offsets);
  std::vector<std::int64_t> local_begin(p.local_count()), local_slot(p.local_count() + 1, 0);
  std::vector<int> local_pair, pair_of;  // per local slot; per local pair its global pair
  std::vector<int> global_to_local_pair(model.pair_broken.extent(0), -1);
  for (int i = 0; i < p.local_count(); ++i) {
    if (i >= p.owned) {
      local_begin[i] = local_offsets(i);
      local_slot[i + 1] = local_slot[i];
      continue;
    }
    const int g = rows[i];
    local_begin[i] = local_offsets(i) + (begin(g) - offsets(g));
    for (auto b = begin(g); b < offsets(g + 1); ++b) {
      const int q = pair(slot(g) + b - begin(g));
      if (global_to_local_pair[q] < 0) {
        global_to_local_pair[q] = static_cast<int>(pair_of.size());
        pair_of.push_back(q);
      }
      local_pair.push_back(global_to_local_pair[q]);
    }
    local_slot[i + 1] = static_cast<std::int64_t>(local_pair.size());
  }
  m.interply_begin = to_device(local_begin, model.interply_begin.label());
  m.interply_slot = to_device(local_slot, model.interply_slot.label());
  m.interply_pair = to_device(local_pair, model.interply_pair.label());
  for_each_array(m, [&](const char*, auto& view, ArrayRows at, ArrayRole) {
    if (at == ArrayRows::Pair) view = take_rows(view, pair_of);
  });
  set_in_layer_groups(m);
  return m;
}

NodeSet local_node_set(const NodeSet& set, const Partition& p) {
  auto nodes = Kokkos::create_mirror_view_and_copy(HostSpace(), set.nodes);
  std::vector<int> owned;
  for (std::size_t k = 0; k < nodes.extent(0); ++k) {
    const int i = p.global_to_local[nodes(k)];
    if (i >= 0 && i < p.owned) owned.push_back(i);
  }
  return NodeSet{set.name, to_device(owned, set.nodes.label())};
}

}  // namespace pdimpact
