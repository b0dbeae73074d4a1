// Checkpoint and restart: everything the time loop carries from one step to the next.
#include <vector>

#include "pdimpact/core/error.hpp"
#include "pdimpact/driver/simulation.hpp"
#include "pdimpact/output/atomic_file.hpp"
#include "pdimpact/output/hdf5_file.hpp"

namespace pdimpact {
namespace {

const char* const kFields[] = {"displacement", "velocity", "position", "force"};
constexpr int kImpactorValues = 11;  // position, velocity, force, contact energy, peak force

}  // namespace

void Simulation::write_checkpoint(const std::string& path) const {
  const VectorField fields[] = {u_, v_, y_, f_};
  output::write_atomically(path, [&](const std::string& temporary) {
    output::H5File file(temporary, output::H5File::Mode::Create);
    file.attribute("step", static_cast<double>(step_));
    file.attribute("time", time_);
    file.attribute("time_step", dt_);
    file.attribute("nodes", nodes_.count);
    file.attribute("stored_bonds", static_cast<double>(bonds_.count()));
    for (int k = 0; k < 4; ++k) {
      auto host = Kokkos::create_mirror_view_and_copy(HostSpace(), fields[k]);
      file.dataset(kFields[k], H5T_NATIVE_DOUBLE, host.data(), nodes_.count, 3);
    }
    auto broken = Kokkos::create_mirror_view_and_copy(HostSpace(), bonds_.broken);
    file.dataset("broken", H5T_NATIVE_UINT8, broken.data(), bonds_.count(), 1);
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
  output::H5File file(path, output::H5File::Mode::Read);
  if (file.read_attribute("nodes") != nodes_.count ||
      file.read_attribute("stored_bonds") != static_cast<double>(bonds_.count()) ||
      file.read_attribute("time_step") != dt_) {
    throw RunError(path +
                   " was written by another model (node or bond count or time step "
                   "differ from this deck's)");
  }
  const VectorField fields[] = {u_, v_, y_, f_};
  for (int k = 0; k < 4; ++k) {
    auto host = Kokkos::create_mirror_view(fields[k]);
    file.read(kFields[k], H5T_NATIVE_DOUBLE, host.data(), nodes_.count, 3);
    Kokkos::deep_copy(fields[k], host);
  }
  auto broken = Kokkos::create_mirror_view(bonds_.broken);
  file.read("broken", H5T_NATIVE_UINT8, broken.data(), bonds_.count(), 1);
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
