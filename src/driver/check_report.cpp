// `pdimpact check`: the derived values a user should see before a long run.
#include <Kokkos_Core.hpp>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <ostream>
#include <sstream>

#include "pdimpact/driver/simulation.hpp"
#include "pdimpact/parallel/comm.hpp"

namespace pdimpact {
namespace {

void print_lamina(std::ostream& os, const LaminaMaterial& m) {
  using units::format;
  using units::kPressure;
  os << "  material " << m.name << " (Lamina): density " << format(m.density, units::kDensity)
     << "\n    E11 " << format(m.E11, kPressure) << ", E22 " << format(m.E22, kPressure) << ", E33 "
     << format(m.E33, kPressure) << "\n    G12 " << format(m.G12, kPressure) << ", G13 "
     << format(m.G13, kPressure) << ", G23 " << format(m.G23, kPressure) << "\n    nu12 " << m.nu12
     << ", nu13 " << m.nu13 << ", nu23 " << m.nu23 << "\n    failure strains: fibre "
     << m.fiber_tension << " / " << m.fiber_compression << ", matrix " << m.matrix_tension << " / "
     << m.matrix_compression << ", shear " << m.matrix_shear << "\n    G_Ic "
     << format(m.mode_I_toughness, units::kEnergyPerArea) << ", G_IIc "
     << format(m.mode_II_toughness, units::kEnergyPerArea) << "; interlaminar strengths N "
     << format(m.interlaminar_normal_strength, kPressure) << ", S "
     << format(m.interlaminar_shear_strength, kPressure) << ", mixed-mode exponent "
     << m.mixed_mode_exponent << ", cohesive zone over " << m.cohesive_zone_pairs
     << " pairs\n    softening strain eps_0 " << m.softening_strain << ", rate time tau "
     << format(m.rate_time, units::kTime) << ", hourglass stiffness beta " << m.hourglass_stiffness
     << "\n";
}

void print_lamina_calibration(std::ostream& os, const LaminaModel& model) {
  for (const auto& r : model.calibrations) {
    const auto& c = r.calibration;
    const auto& a = c.achieved;
    const auto& t = c.target;
    char line[400];
    std::snprintf(line, sizeof line,
                  "  lamina calibration, region %s layer %d, fibre %g deg: C_f %.4g, C_m %.4g + "
                  "%.4g cos^2, k %.4g "
                  "Pa, c_n %.4g, c_s %.4g / %.4g N/m^6\n    achieved / target: E11 %.4f, E22 %.4f, "
                  "nu12 %.4f, G12 %.4f, E33 %.4f, G13 %.4f, G23 %.4f; nu13 %.3f, nu23 %.3f "
                  "(model form: 0)\n",
                  r.region.c_str(), r.layer, r.fiber_angle_deg, c.constants.fiber,
                  c.constants.matrix0, c.constants.matrix2, c.constants.dilatation,
                  c.constants.normal, c.constants.shear13, c.constants.shear23, a.E11 / t.E11,
                  a.E22 / t.E22, a.nu12 / t.nu12, a.G12 / t.G12, a.E33 / t.E33, a.G13 / t.G13,
                  a.G23 / t.G23, a.nu13, a.nu23);
    os << line;
  }
  if (model.normal_strength_max > 0) {
    using units::format;
    os << "  interply cohesive law: effective strengths N "
       << format(model.normal_strength_min, units::kPressure);
    if (model.normal_strength_max > model.normal_strength_min * (1 + 1e-9)) {
      os << " to " << format(model.normal_strength_max, units::kPressure);
    }
    os << ", S " << format(model.shear_strength_min, units::kPressure);
    if (model.shear_strength_max > model.shear_strength_min * (1 + 1e-9)) {
      os << " to " << format(model.shear_strength_max, units::kPressure);
    }
    os << " (the deck's, lowered where Cohesive Zone Pairs asks and so that a pair can store "
          "G_c at onset)\n";
  }
  if (model.bondline_bonds > 0) {
    os << "  skin-stringer bondline: " << model.bondline_bonds
       << " interply bonds (one per flange node of the stringer's innermost layer)\n";
  }
}

}  // namespace

std::string Simulation::output_size_warning() const {
  // Upper bound: every snapshot the schedule allows up to the longest run (End Time plus the
  // Maximum Extension of a shot), node-major doubles of each field.
  const long longest = std::max(total_steps_, max_steps_);
  double snapshots = 0;
  if (output_.snapshot_interval > 0) {
    snapshots = std::min(std::floor(longest * dt_ / output_.snapshot_interval),
                         static_cast<double>(longest)) +
                2;  // at most one a step
  } else if (output_.snapshots > 0) {
    snapshots = std::min<double>(output_.snapshots, static_cast<double>(longest)) + 2;
  }
  int components = 0;
  for (const auto& f : output_.fields) {
    components += f == "damage" ? (lamina_ ? 4 : 1) : 3;
  }
  const double bytes = snapshots * global_nodes_ * components * 8.0;
  std::error_code ec;
  std::filesystem::path where = std::filesystem::absolute(output_.directory, ec);
  while (!where.empty() && !std::filesystem::exists(where, ec)) where = where.parent_path();
  const auto space = std::filesystem::space(where, ec);
  if (ec || bytes <= static_cast<double>(space.available)) return "";
  std::ostringstream os;
  os << std::setprecision(3) << "the snapshots may need up to " << bytes / (1 << 30) << " GiB ("
     << snapshots << " snapshots of " << bytes / snapshots / (1 << 20) << " MiB), more than the "
     << static_cast<double>(space.available) / (1 << 30) << " GiB free under " << where.string()
     << "; a full disk would end the run: raise Output/Snapshot Interval or lower Snapshots";
  return os.str();
}

void Simulation::print_check(std::ostream& os) const {
  using units::format;
  // Over all ranks (collective); memory is this rank's.
  const int n = global_nodes_;
  const auto offsets = bonds_.offsets;
  // A mixed deck's nodes have bonds in both lists.
  const auto more = pmb_part_ ? pmb_part_->bonds.offsets : OffsetField();
  const bool has_more = more.extent(0) > 0;
  auto family = [=] KOKKOS_FUNCTION(int i) {
    return static_cast<int>(offsets(i + 1) - offsets(i) + (has_more ? more(i + 1) - more(i) : 0));
  };
  int min_bonds = 0, max_bonds = 0;
  Kokkos::parallel_reduce(
      "pdimpact::min_family", NodeRange(0, nodes_.owned),
      KOKKOS_LAMBDA(int i, int& m) { m = family(i) < m ? family(i) : m; },
      Kokkos::Min<int>(min_bonds));
  Kokkos::parallel_reduce(
      "pdimpact::max_family", NodeRange(0, nodes_.owned),
      KOKKOS_LAMBDA(int i, int& m) { m = family(i) > m ? family(i) : m; },
      Kokkos::Max<int>(max_bonds));

  min_bonds = comm::min(min_bonds);
  max_bonds = comm::max(max_bonds);
  const std::int64_t stored = global_stored_bonds_ + global_pmb_bonds_;

  os << std::setprecision(6);
  for (const auto& w : warnings_) os << "warning: " << w << "\n";
  if (const std::string w = output_size_warning(); !w.empty()) os << "warning: " << w << "\n";
  os << "Derived values\n"
     << "  nodes:                 " << n << "\n"
     << "  bonds:                 " << stored / 2 << " (" << stored
     << " stored, each at both ends)\n"
     << (pmb_part_ ? "  PMB bonds:             " + std::to_string(global_pmb_bonds_ / 2) +
                         " (mixed deck: every bond with a PMB end), of which " +
                         std::to_string(pmb_part_->interface_bonds / 2) +
                         " between PMB and laminate nodes\n"
                   : std::string())
     << "  family size:           mean " << (n ? static_cast<double>(stored) / n : 0) << ", min "
     << min_bonds << ", max " << max_bonds << "\n"
     << "  grid spacing:          " << format(grid_spacing_, units::kLength) << "\n"
     << "  horizon:               " << format(horizon_, units::kLength) << " = "
     << horizon_ / grid_spacing_ << " grid spacings\n";
  for (const auto& r : regions_) {
    os << "  region " << r.name << ": ";
    if (r.hat()) {
      os << r.counts[0] << " along x x " << r.profile.size() << " along the hat's profile x "
         << r.counts[2] << " nodes";
    } else if (r.is_noodle()) {
      os << r.counts[0] << " along x x " << r.noodle.points.size() / 2
         << " per web foot x 2 nodes (the wedges of " << regions_[r.stringer].name << ", "
         << format(r.noodle.area, {2, 0, 0}) << " each)";
    } else if (r.rotated()) {
      os << r.nodes_per_layer() << " x " << r.counts[2] << " nodes (lattice turned "
         << r.lattice_angle * 180 / 3.14159265358979323846 << " deg)";
    } else {
      os << r.counts[0] << " x " << r.counts[1] << " x " << r.counts[2] << " nodes";
    }
    os << ", spacing " << format(r.spacing[0], units::kLength) << ", "
       << format(r.spacing[1], units::kLength) << ", " << format(r.spacing[2], units::kLength)
       << (r.laminate >= 0
               ? ", laminate " + laminates_[r.laminate].name + " of " + laminae_[r.material].name
               : ", material " + materials_[r.material].name)
       << (r.laminate >= 0 && pmb_part_
               ? ", interface material " + materials_[r.interface_material].name
               : std::string())
       << "\n";
  }
  for (const auto& [name, cut] : filter_cuts_) {
    os << "  bond filter " << name << ": " << cut << " bonds not made (a pre-crack)\n";
  }
  const double continuum = continuum_family_moment(horizon_);
  for (const auto& m : materials_) {
    os << "  material " << m.name << " (PMB): density " << format(m.density, units::kDensity)
       << ", K " << format(m.bulk_modulus, units::kPressure) << ", E = 1.5 K "
       << format(m.youngs_modulus(), units::kPressure) << ", nu 0.25\n"
       << "    continuum micromodulus c = 18K/(pi delta^4): "
       << format(m.continuum_micromodulus(horizon_), {-5, 1, -2}) << "\n";
    for (const auto& r : regions_) {
      if (r.laminate >= 0 || &materials_[r.material] != &m) continue;
      os << "    lattice quadrature of region " << r.name << ": sum |xi| V / (pi delta^4) = "
         << lattice_family_moment(r.spacing, horizon_) / continuum << "\n";
    }
    os << "    micromodulus calibration: "
       << (m.micromodulus == Micromodulus::Continuum ? "Continuum"
           : m.micromodulus == Micromodulus::Lattice ? "Lattice"
                                                     : "Node Family")
       << "\n";
    if (m.breaks()) {
      os << "    critical stretch s0: " << m.critical_stretch_for(horizon_)
         << (m.fracture_energy > 0
                 ? " (from G0 " + format(m.fracture_energy, units::kEnergyPerArea) + ")"
                 : " (given)")
         << "\n";
    } else {
      os << "    critical stretch s0: none (bonds never break)\n";
    }
  }
  for (const auto& l : laminae_) print_lamina(os, l);
  for (const auto& l : laminates_) print_laminate_report(os, l, laminae_[l.material]);
  if (lamina_) print_lamina_calibration(os, *lamina_);
  for (const auto& s : node_sets_) {
    os << "  node set " << s.name << ": " << comm::sum(static_cast<std::int64_t>(s.size()))
       << " nodes\n";
  }
  if (impactor_) {
    const RigidImpactor& m = *impactor_;
    std::string shape = shape_name(m.shape);
    std::transform(shape.begin(), shape.end(), shape.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    const ImpactorPath& path = impactor_path_;
    os << "  impactor: " << shape << ", radius " << format(m.shape.radius, units::kLength)
       << ", mass " << format(m.mass, units::kMass) << ", speed "
       << format(path.speed, units::kVelocity) << ", kinetic energy "
       << format(m.kinetic_energy(), units::kEnergy) << "\n";
    if (path.speed > 0) {
      os << "    no contact before " << format(path.distance_to_target, units::kLength)
         << " of flight (t = " << format(path.distance_to_target / path.speed, units::kTime)
         << ")\n";
    }
    os << "    contact stiffness " << m.contact_stiffness
       << " N/m per node (largest node bond stiffness " << node_stiffness() << " N/m), friction "
       << m.friction << "\n"
       << "    stable step without contact " << format(bond_stable_dt_, units::kTime) << "\n";
  }
  os << "  stable time step:      " << format(stable_dt_, units::kTime) << " ("
     << stable_step_method_ << ", before the safety factor; Silling-Askari "
     << format(silling_askari_dt_, units::kTime) << ")\n"
     << "  time step:             " << format(dt_, units::kTime) << " (safety factor "
     << safety_factor_ << ")\n";
  if (contact_term_) {
    os << "  contact substeps:      " << contact_substeps_ << " of "
       << format(dt_ / contact_substeps_, units::kTime) << "; the penalty spring's omega dt "
       << 2 * dt_ / contact_step_ << " (at most "
       << 2.5 * std::sqrt(1 - safety_factor_ * safety_factor_)
       << "); the stable step above leaves the spring out\n";
  }
  if (inertia_) {
    os << "  interply inertia:      the mass gains " << inertia_->beta() / (dt_ * dt_)
       << " dt^2 K_ip (made for a step of " << format(inertia_made_for_, units::kTime)
       << ", found in " << inertia_rounds_ << " rounds of the estimate); "
       << comm::sum(inertia_->columns()) << " columns of up to "
       << comm::max(static_cast<double>(inertia_->longest_column())) << " nodes\n";
  }
  os << "  steps:                 " << total_steps_
     << " to t = " << format(total_steps_ * dt_, units::kTime) << "\n";
  if (viscous_) {
    const double lambda = viscous_->spectral_bound();
    os << "  rate term:             exact split step exp(-dt M^-1 C), " << viscous_->terms()
       << " Chebyshev terms per step (bound of M^-1 C " << std::setprecision(4) << lambda
       << " 1/s, dt x bound " << dt_ * lambda << "); the step does not depend on it\n"
       << std::setprecision(6);
  }
  os << "  MPI ranks:             " << comm::size() << " (rank 0 owns " << nodes_.owned
     << " nodes and holds " << partition_.ghosts() << " ghost copies)\n"
     << "  memory:                " << std::setprecision(4)
     << (node_bytes() + bond_bytes()) / 1048576.0 << " MiB on rank 0 ("
     << node_bytes() / std::max(nodes_.count, 1) << " B per node, "
     << (bonds_.count() ? bond_bytes() / static_cast<double>(bonds_.count()) : 0)
     << " B per stored bond)\n"
     << "  set-up memory estimate: " << memory_estimate_.bytes / 1048576.0
     << " MiB per rank, made before allocating (" << memory_estimate_.stored_bonds
     << " stored bonds in the largest rank's neighbour list); limit "
     << (memory_limit_ > 0 ? std::to_string(static_cast<long long>(memory_limit_ / 1048576.0)) +
                                 " MiB (Discretization/Memory Limit MiB)"
                           : std::string("unknown"))
     << "\n"
     << "  output directory:      " << output_.directory << "\n";
}

}  // namespace pdimpact
