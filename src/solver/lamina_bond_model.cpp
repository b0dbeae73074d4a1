#include "pdimpact/solver/lamina_bond_model.hpp"

#include <stdexcept>
#include <type_traits>

#include "pdimpact/solver/lamina_damage.hpp"
#include "pdimpact/solver/lamina_forces.hpp"

namespace pdimpact {

void LaminaBondModel::compute_forces(const BondModelInput& in, const VectorField& force, bool add) {
  if (add) throw std::logic_error("LaminaBondModel: the lamina model must be a deck's first");
  compute_lamina_forces(*m_, in.x, in.y, in.volume, force, in.owned, *in.halo, in.y_previous);
}

double LaminaBondModel::strain_energy(const BondModelInput& in) const {
  return lamina_strain_energy(*m_, in.x, in.y, in.volume, in.owned, *in.halo);
}

double LaminaBondModel::stable_time_step(const ScalarField& density, const ScalarField& volume,
                                         int count, double node_spring, double extra_per_volume,
                                         const ScalarField& extra_per_node) const {
  return lamina_stable_time_step(*m_, density, volume, count, node_spring, extra_per_volume,
                                 extra_per_node);
}

void LaminaBondModel::node_stiffness(const ScalarField& volume, const ScalarField& stiffness,
                                     int count) const {
  compute_lamina_node_stiffness(*m_, volume, stiffness, count);
}

double LaminaBondModel::max_node_stiffness(const ScalarField& volume, int count) const {
  return lamina_max_node_stiffness(*m_, volume, count);
}

std::vector<NamedNodeField> LaminaBondModel::family_damage(int count) const {
  const bool bondline = m_->bondline_bonds > 0;
  const FamilyDamage d{ScalarField("pdimpact::fiber_damage", count),
                       ScalarField("pdimpact::matrix_damage", count),
                       ScalarField("pdimpact::delamination", count),
                       ScalarField("pdimpact::disbond", bondline ? count : 0)};
  compute_lamina_damage(*m_, d, count);
  std::vector<NamedNodeField> fields = {
      {"fiber_damage", d.fiber}, {"matrix_damage", d.matrix}, {"delamination", d.delamination}};
  if (bondline) fields.push_back({"disbond", d.disbond});
  return fields;
}

std::vector<BondState> LaminaBondModel::checkpoint_state() const {
  std::vector<BondState> state;
  for_each_array(*m_, [&](const char* name, const auto& view, ArrayRows rows, ArrayRole role) {
    if (role != ArrayRole::State) return;
    if constexpr (std::is_same_v<std::decay_t<decltype(view)>, ScalarField>) {
      if (rows == ArrayRows::Bond) {
        state.push_back({name, view});
        return;
      }
    }
    throw std::logic_error(std::string("LaminaBondModel: no checkpoint for state array ") + name +
                           " (only per-bond doubles)");
  });
  return state;
}

namespace {

template <class View>
std::size_t bytes_of(const View& v) {
  return v.span() * sizeof(typename View::value_type);
}

}  // namespace

std::size_t LaminaBondModel::node_bytes() const {
  std::size_t bytes = bytes_of(m_->bonds.offsets) + bytes_of(m_->interply_begin) +
                      bytes_of(m_->interply_slot) + bytes_of(m_->group_offsets);
  for_each_array(*m_, [&](const char*, const auto& view, ArrayRows rows, ArrayRole) {
    if (rows == ArrayRows::Node) bytes += bytes_of(view);
  });
  return bytes;
}

std::size_t LaminaBondModel::bond_bytes() const {
  std::size_t bytes = bytes_of(m_->bonds.neighbors) + bytes_of(m_->bonds.inv_length) +
                      bytes_of(m_->bonds.broken) + bytes_of(m_->interply_pair) +
                      bytes_of(m_->group_bond);
  for_each_array(*m_, [&](const char*, const auto& view, ArrayRows rows, ArrayRole) {
    if (rows != ArrayRows::Node) bytes += bytes_of(view);
  });
  return bytes;
}

}  // namespace pdimpact
