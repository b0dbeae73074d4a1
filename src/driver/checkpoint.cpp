// Checkpoint and restart: everything the time loop carries from one step to the next.
#include <vector>

#include "pdimpact/core/error.hpp"
#include "pdimpact/driver/simulation.hpp"
#include "pdimpact/output/atomic_file.hpp"
#include "pdimpact/output/hdf5_file.hpp"
#include "pdimpact/parallel/comm.hpp"
#include "pdimpact/parallel/gather.hpp"

namespace pdimpact {
namespace {

const char* const kFields[] = {"displacement", "velocity", "position", "force"};
constexpr int kImpactorValues = 11;  // position, velocity, force, contact energy, peak force

}  // namespace

void Simulation::write_checkpoint(const std::string& path) const {
  // Rank 0 writes the whole model's state in global order, gathered from the ranks' owned rows.
  const VectorField fields[] = {u_, v_, y_, f_};
  std::vector<double> whole[4];
  for (int k = 0; k < 4; ++k) whole[k] = collect_nodes(fields[k], partition_, global_nodes_, true);
  auto broken = Kokkos::create_mirror_view_and_copy(HostSpace(), bonds_.broken);
  const std::vector<double> flags(broken.data(), broken.data() + broken.size());
  const std::vector<double> collected =
      collect_rows(flags.data(), 1, partition_.global_bonds(), global_stored_bonds_, true);
  if (!comm::root()) return;
  const std::vector<std::uint8_t> all_broken(collected.begin(), collected.end());
  output::write_atomically(path, [&](const std::string& temporary) {
    output::H5File file(temporary, output::H5File::Mode::Create);
    file.attribute("step", static_cast<double>(step_));
    file.attribute("time", time_);
    file.attribute("time_step", dt_);
    file.attribute("nodes", global_nodes_);
    file.attribute("stored_bonds", static_cast<double>(global_stored_bonds_));
    for (int k = 0; k < 4; ++k) {
      file.dataset(kFields[k], H5T_NATIVE_DOUBLE, whole[k].data(), global_nodes_, 3);
    }
    file.dataset("broken", H5T_NATIVE_UINT8, all_broken.data(), global_stored_bonds_, 1);
    if (impactor_) {
      const RigidImpactor& m = *impactor_;
      const double values[kImpactorValues] = {m.position[0],    m.position[1],      m.position[2],
                                              m.velocity[0],    m.velocity[1],      m.velocity[2],
                                              m.force[0],       m.force[1],         m.force[2],
                                              m.contact_energy, shot_->peak_force()};
      file.dataset("impactor", H5T_NATIVE_DOUBLE, values, kImpactorValues, 1);
    }
    file.close();
  });
}

void Simulation::restore_checkpoint(const std::string& path) {
  // Every rank reads the whole file and keeps its rows.
  output::H5File file(path, output::H5File::Mode::Read);
  if (file.read_attribute("nodes") != global_nodes_ ||
      file.read_attribute("stored_bonds") != static_cast<double>(global_stored_bonds_) ||
      file.read_attribute("time_step") != dt_) {
    throw RunError(path +
                   " was written by another model (node or bond count or time step "
                   "differ from this deck's)");
  }
  const VectorField fields[] = {u_, v_, y_, f_};
  std::vector<double> whole(static_cast<std::size_t>(global_nodes_) * 3);
  for (int k = 0; k < 4; ++k) {
    file.read(kFields[k], H5T_NATIVE_DOUBLE, whole.data(), global_nodes_, 3);
    auto host = Kokkos::create_mirror_view(fields[k]);
    for (int i = 0; i < nodes_.count; ++i) {
      for (int d = 0; d < 3; ++d) host(i, d) = whole[3 * partition_.local_to_global[i] + d];
    }
    Kokkos::deep_copy(fields[k], host);
  }
  std::vector<std::uint8_t> all_broken(global_stored_bonds_);
  file.read("broken", H5T_NATIVE_UINT8, all_broken.data(), global_stored_bonds_, 1);
  auto broken = Kokkos::create_mirror_view(bonds_.broken);
  const std::vector<std::int64_t> bond_of = partition_.global_bonds();
  for (std::size_t b = 0; b < bond_of.size(); ++b) {
    broken(b) = all_broken[bond_of[b]];
  }
  Kokkos::deep_copy(bonds_.broken, broken);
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
  if (step_ >= total_steps_) {
    throw RunError(path + " is at step " + std::to_string(step_) +
                   ", not before the deck's last (" + std::to_string(total_steps_) + ")");
  }
}

}  // namespace pdimpact
