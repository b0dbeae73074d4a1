// Checkpoint and restart: everything the time loop carries from one step to the next.
#include <algorithm>
#include <filesystem>
#include <vector>

#include "pdimpact/core/error.hpp"
#include "pdimpact/driver/simulation.hpp"
#include "pdimpact/output/atomic_file.hpp"
#include "pdimpact/output/hdf5_file.hpp"
#include "pdimpact/parallel/comm.hpp"
#include "pdimpact/parallel/gather.hpp"

namespace pdimpact {
namespace {

/// The node fields a checkpoint holds (Simulation::checkpoint_fields, in this order).
const char* const kFields[] = {"displacement", "velocity", "position", "force", "contact_force"};
constexpr int kImpactorValues = 11;  // position, velocity, force, contact energy, peak force

/// A bond array's values (one per local bond) in this rank's even block of the global order
/// (`rows`: each local bond's global row).
template <class View>
std::vector<typename View::value_type> bond_block(const View& values,
                                                  const std::vector<std::int64_t>& rows,
                                                  std::int64_t global) {
  auto host = Kokkos::create_mirror_view_and_copy(HostSpace(), values);
  const std::vector<double> local(host.data(), host.data() + host.size());
  const std::vector<double> collected = collect_rows(local.data(), 1, rows, global);
  return std::vector<typename View::value_type>(collected.begin(), collected.end());
}

/// The inverse: reads dataset `name` and sets each local bond's value from its global row.
template <class View>
void read_bond_block(output::H5File& file, const std::string& name, hid_t type, const View& values,
                     const std::vector<std::int64_t>& rows, std::int64_t global) {
  const RowBlock bonds = even_block(global, comm::rank(), comm::size());
  std::vector<typename View::value_type> block(bonds.count);
  file.read_rows(name, type, block.data(), global, 1, bonds.first, bonds.count);
  const std::vector<double> local =
      fetch_rows(std::vector<double>(block.begin(), block.end()), 1, global, rows);
  auto host = Kokkos::create_mirror_view(values);
  for (std::size_t b = 0; b < local.size(); ++b) {
    host(b) = static_cast<typename View::value_type>(local[b]);
  }
  Kokkos::deep_copy(values, host);
}

/// A bond model's arrays in a checkpoint, each under its dataset name.
struct BondBlocks {
  std::vector<std::uint8_t> broken;
  std::vector<std::vector<double>> state;
};

}  // namespace

std::vector<VectorField> Simulation::checkpoint_fields() const {
  // The contact's forces in substeps are its last substep's (friction reads the velocity then).
  if (contact_term_) return {u_, v_, y_, f_, f_contact_};
  return {u_, v_, y_, f_};
}

void Simulation::write_checkpoint(const std::string& path) const {
  // All ranks write one file together (parallel HDF5): each its block of the nodes and of the
  // stored bonds, in global order.
  const int rank = comm::rank(), ranks = comm::size();
  const RowBlock nodes = even_block(global_nodes_, rank, ranks);
  const std::vector<VectorField> fields = checkpoint_fields();
  const int count = static_cast<int>(fields.size());
  std::vector<std::vector<double>> block(count);
  for (int k = 0; k < count; ++k) block[k] = collect_nodes(fields[k], partition_, global_nodes_);
  // Each bond model's broken flags and state, in its own bonds' global order.
  std::vector<BondBlocks> bond_blocks(bond_models_.size());
  for (std::size_t k = 0; k < bond_models_.size(); ++k) {
    const CheckpointRows& r = checkpoint_rows_[k];
    const std::vector<std::int64_t> rows = r.rows ? *r.rows : partition_.global_bonds();
    const std::vector<Flag> broken = bond_block(bond_models_[k]->bonds().broken, rows, r.global);
    bond_blocks[k].broken.assign(broken.begin(), broken.end());  // stored as bytes
    for (const BondState& state : bond_models_[k]->checkpoint_state()) {
      bond_blocks[k].state.push_back(bond_block(state.values, rows, r.global));
    }
  }
  const double dissipation = viscous_dissipation();  // collective
  const double breakage = breakage_dissipation();    // collective
  const double overlap = short_range_energy();       // collective
  const double wall =
      earlier_wall_seconds_ < 0 ? -1.0 : comm::max(earlier_wall_seconds_ + run_timer_.seconds());
  double bytes = count * 3 * 8.0 * global_nodes_ + kImpactorValues * 8.0;
  for (std::size_t k = 0; k < bond_models_.size(); ++k) {
    bytes += checkpoint_rows_[k].global * (1 + 8.0 * bond_blocks[k].state.size());
  }
  output::write_atomically_together(path, bytes, [&](const std::string& temporary) {
    output::H5File file(temporary, output::H5File::Mode::Create, true);
    file.attribute("step", static_cast<double>(step_));
    file.attribute("time", time_);
    file.attribute("time_step", dt_);
    file.attribute("nodes", global_nodes_);
    file.attribute("stored_bonds", static_cast<double>(global_stored_bonds_));
    file.attribute("viscous_dissipation", dissipation);
    file.attribute("breakage_dissipation", breakage);
    file.attribute("short_range_energy", overlap);
    file.attribute("wall_time", wall);  // the run's to here, the slowest rank's (< 0: unknown)
    file.attribute("physics_fingerprint", static_cast<double>(physics_fingerprint_));
    for (int k = 0; k < count; ++k) {
      file.dataset_rows(kFields[k], H5T_NATIVE_DOUBLE, block[k].data(), global_nodes_, 3,
                        nodes.first, nodes.count);
    }
    for (std::size_t k = 0; k < bond_models_.size(); ++k) {
      const CheckpointRows& r = checkpoint_rows_[k];
      const RowBlock bonds = even_block(r.global, rank, ranks);
      file.dataset_rows(r.prefix + "broken", H5T_NATIVE_UINT8, bond_blocks[k].broken.data(),
                        r.global, 1, bonds.first, bonds.count);
      const auto state = bond_models_[k]->checkpoint_state();
      for (std::size_t a = 0; a < state.size(); ++a) {
        file.dataset_rows(r.prefix + state[a].name, H5T_NATIVE_DOUBLE,
                          bond_blocks[k].state[a].data(), r.global, 1, bonds.first, bonds.count);
      }
    }
    if (impactor_) {
      const RigidImpactor& m = *impactor_;
      const double values[kImpactorValues] = {m.position[0],    m.position[1],      m.position[2],
                                              m.velocity[0],    m.velocity[1],      m.velocity[2],
                                              m.force[0],       m.force[1],         m.force[2],
                                              m.contact_energy, shot_->peak_force()};
      file.dataset_rows("impactor", H5T_NATIVE_DOUBLE, values, kImpactorValues, 1, 0,
                        rank == 0 ? kImpactorValues : 0);
    }
    file.close();
  });
}

void Simulation::restore_checkpoint(const std::string& path) {
  // Each rank reads its blocks and fetches the rows it holds from the others' blocks.
  const int rank = comm::rank(), ranks = comm::size();
  const RowBlock nodes = even_block(global_nodes_, rank, ranks);
  output::H5File file(path, output::H5File::Mode::Read, true);
  if (file.read_attribute("nodes") != global_nodes_ ||
      file.read_attribute("stored_bonds") != static_cast<double>(global_stored_bonds_) ||
      file.read_attribute("time_step") != dt_) {
    throw RunError(path +
                   " was written by another model (node or bond count or time step "
                   "differ from this deck's)");
  }
  if (!file.has_attribute("physics_fingerprint") ||
      file.read_attribute("physics_fingerprint") != static_cast<double>(physics_fingerprint_)) {
    throw RunError(path +
                   " was written by a deck with other physics (a material, region, boundary "
                   "condition, impactor or solver value differs; only Output, the Ballistic "
                   "Limit list and the run's length and stopping rules may change for a "
                   "restart), or before checkpoints carried a deck fingerprint");
  }
  const std::vector<std::int64_t> local_nodes(partition_.local_to_global.begin(),
                                              partition_.local_to_global.end());
  const std::vector<VectorField> fields = checkpoint_fields();
  a_current_ = false;  // the accelerations follow from the restored forces
  std::vector<double> block(static_cast<std::size_t>(nodes.count) * 3);
  for (int k = 0; k < static_cast<int>(fields.size()); ++k) {
    file.read_rows(kFields[k], H5T_NATIVE_DOUBLE, block.data(), global_nodes_, 3, nodes.first,
                   nodes.count);
    const std::vector<double> rows = fetch_rows(block, 3, global_nodes_, local_nodes);
    auto host = Kokkos::create_mirror_view(fields[k]);
    std::copy(rows.begin(), rows.end(), host.data());
    Kokkos::deep_copy(fields[k], host);
  }
  for (std::size_t k = 0; k < bond_models_.size(); ++k) {
    const CheckpointRows& r = checkpoint_rows_[k];
    const std::vector<std::int64_t> rows = r.rows ? *r.rows : partition_.global_bonds();
    read_bond_block(file, r.prefix + "broken", H5T_NATIVE_INT32, bond_models_[k]->bonds().broken,
                    rows, r.global);
    for (const BondState& state : bond_models_[k]->checkpoint_state()) {
      read_bond_block(file, r.prefix + state.name, H5T_NATIVE_DOUBLE, state.values, rows, r.global);
    }
  }
  if (impactor_) {
    double values[kImpactorValues];
    file.read("impactor", H5T_NATIVE_DOUBLE, values, kImpactorValues, 1);
    RigidImpactor& m = *impactor_;
    for (int d = 0; d < 3; ++d) {
      m.position[d] = values[d];
      m.velocity[d] = values[3 + d];
      m.force[d] = values[6 + d];
    }
    m.contact_energy = values[9];
    shot_->restore_peak_force(values[10]);
  }
  step_ = static_cast<long>(file.read_attribute("step"));
  time_ = file.read_attribute("time");
  if (viscous_)
    viscous_->set_dissipated(rank == 0 ? file.read_attribute("viscous_dissipation") : 0);
  if (lamina_) {
    Kokkos::deep_copy(lamina_->breakage_energy, 0.0);
    lamina_->breakage_energy_before = rank == 0 ? file.read_attribute("breakage_dissipation") : 0;
  }
  if (inertia_) inertia_->update_links(VectorField(), ScalarField());  // the restored damage
  // The restart step's history row, before any force evaluation (older checkpoints lack it).
  if (short_range_ && file.has_attribute("short_range_energy")) {
    short_range_->restore_energy(rank == 0 ? file.read_attribute("short_range_energy") : 0);
  }
  // A shot's checkpoint may lie in its extension past End Time (run() extends it again).
  const long last = shot_ ? std::max(max_steps_, total_steps_) : total_steps_;
  if (step_ >= last) {
    throw RunError(path + " is at step " + std::to_string(step_) +
                   ", not before the deck's last (" + std::to_string(last) +
                   (shot_ ? ", End Time and its Maximum Extension)" : ")"));
  }
  earlier_wall_seconds_ = file.has_attribute("wall_time") ? file.read_attribute("wall_time") : -1.0;
  continued_directory_ = std::filesystem::path(path).parent_path().string();
  if (continued_directory_.empty()) continued_directory_ = ".";
}

}  // namespace pdimpact
