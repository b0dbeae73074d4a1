#include "pdimpact/driver/deck_schema.hpp"

#include <sstream>

#include "pdimpact/driver/ballistic_limit.hpp"
#include "pdimpact/setup/boundary_condition_input.hpp"
#include "pdimpact/setup/impactor_input.hpp"
#include "pdimpact/setup/laminate_input.hpp"
#include "pdimpact/setup/material_input.hpp"
#include "pdimpact/setup/node_set_input.hpp"
#include "pdimpact/setup/region_input.hpp"
#include "pdimpact/setup/short_range_input.hpp"
#include "pdimpact/setup/strength_scatter_input.hpp"

namespace pdimpact {
namespace {

input::SchemaPtr discretization_schema() {
  using namespace input;
  auto s = std::make_shared<Schema>("Lattice spacing and peridynamic horizon.");
  s->quantity("Grid Spacing", units::kLength, "Lattice spacing dx of Box regions and in plane", "",
              positive(), true)
      .length_or_grid_multiple("Horizon",
                               "Peridynamic horizon delta: a length, or a multiple of the grid "
                               "spacing ('3.015 dx'); must exceed the largest lattice spacing "
                               "and should not exceed the body",
                               "3.015 dx")
      .integer("Memory Limit MiB",
               "Memory one MPI rank may use for the model; a deck whose estimate (printed by "
               "check) exceeds it is refused before anything is allocated. 0: the host's "
               "available memory shared among its ranks",
               "0", non_negative());
  return s;
}

input::SchemaPtr bond_filter_schema() {
  using namespace input;
  auto s = std::make_shared<Schema>(
      "A pre-crack: the rectangle Corner + s Edge A + t Edge B (s, t in [0, 1]; the edges "
      "perpendicular). No bond whose reference segment crosses it is made, so its two sides "
      "are free crack faces from the start (no damage is counted for them). Place it between "
      "node planes: a node exactly on its plane counts as lying on the side Edge A x Edge B "
      "points away from. `pdimpact check` prints the bonds each filter cuts; one that cuts none "
      "is an error.");
  s->vector("Corner", units::kLength, 3, "One corner of the rectangle", "", true)
      .vector("Edge A", units::kLength, 3, "First edge from the corner (its length included)", "",
              true)
      .vector("Edge B", units::kLength, 3, "Second edge from the corner, perpendicular to Edge A",
              "", true);
  return s;
}

input::SchemaPtr material_schema() {
  const auto models = material_model_schemas();
  auto material = std::make_shared<input::Schema>(
      "A material, referenced by name from regions (PMB) or laminates (Lamina).");
  material
      ->text("File",
             "XML file (a ParameterList) holding this material's parameters, relative to the "
             "deck's directory, e.g. materials/IM7_8552.xml; parameters given here override it",
             "")
      .variant("Model", "Constitutive model", {models.begin(), models.end()}, "PMB");
  return material;
}

input::SchemaPtr solver_schema() {
  using namespace input;
  auto s = std::make_shared<Schema>("Explicit velocity-Verlet time integration.");
  s->quantity("End Time", units::kTime, "Simulated time to run; give this or Number of Steps", "",
              positive())
      .integer("Number of Steps", "Steps to run; 0 runs to End Time", "0", non_negative())
      .quantity("Time Step", units::kTime,
                "Fixed time step; by default Safety Factor x the stable step (Stable Step). A "
                "value above Safety Factor x stable step is refused unless Force Time Step",
                "", positive())
      .choice("Stable Step",
              "How the stable step 2 / omega_max is found. Highest Mode: omega_max of the "
              "bonds' forces linearised about the reference state, by 60 power iterations of "
              "the force kernels at set-up (with each node's contact spring and short-range "
              "stiffness as a spring to the ground, weighted as Silling-Askari counts them); "
              "the same on any number of threads and ranks. Silling-Askari: each node's bound "
              "with every neighbour moving against it along every bond, which no mode does "
              "(shorter by 4-9 % on the paper's laminate decks, whose thin layers set the step, "
              "and by about half on PMB lattices)",
              {"Highest Mode", "Silling-Askari"}, "Highest Mode")
      .real(
          "Interply Inertia",
          "alpha of the interply inertia (solver/interply_inertia.hpp): the mass matrix "
          "gains alpha dt^2 times the interply pairs' stiffness, so that the layers' "
          "through-thickness modes, which set a laminate's step, slow to dt omega < 1 / "
          "sqrt(alpha) and the in-layer modes or contact set it instead; motions with dt omega << "
          "1 change their mass by about alpha (dt omega)^2. Needs Stable Step = Highest Mode "
          "and interply pairs in columns on one rank. 0: off",
          "0", non_negative())
      .integer(
          "Contact Substeps",
          "With an impactor: the contact penalty is integrated in this many substeps a step "
          "(impulse multiple time stepping, r-RESPA: the other forces kick at the step's ends, "
          "the contact at each substep's), so that the stable step is the other forces' "
          "alone. Needs the spring's omega dt = 2 dt / (2 sqrt(rho V / k)) <= 2.5 sqrt(1 - "
          "s^2), s the Safety Factor (beyond, substeps resonate), else refused; `pdimpact "
          "check` prints both. 1: the contact is a force like the others and its spring "
          "enters the stable step",
          "1", at_least(1))
      .real("Safety Factor", "Fraction of the stable time step used", "0.8",
            above_zero_at_most(1.0))
      .boolean("Force Time Step", "Accept a Time Step above the stable limit (unsafe)", false)
      .boolean("Stop When Decided",
               "With an impactor: end the run once the shot is a perforation or a rebound", true)
      .boolean("Rebound At Reversal",
               "With an impactor: call the shot a rebound as soon as the impactor moves "
               "backwards (it can no longer perforate) instead of when it has left the target; "
               "the residual velocity is then the backward speed at that moment, below the "
               "final one. For V50 series on compliant panels, whose spring-back takes "
               "milliseconds",
               false)
      .boolean("Perforation When Path Clear",
               "With an impactor and Friction 0: call the shot a perforation as soon as the "
               "impactor, moving forward, has its widest section past the target's far face and "
               "no target node ahead of that section within its radius (both with one grid "
               "spacing to spare) but fragments flying away faster: a frictionless surface "
               "behind its widest section cannot brake it, so its speed along the axis is the "
               "residual. false: only once its rear has passed the far face (the slower rule, "
               "which also follows the impactor past the petals)",
               true)
      .quantity("Maximum Extension", units::kTime,
                "With an impactor: a shot still undecided at End Time (moving through the "
                "target, or free of it but not yet past its far face) runs on in steps of End "
                "Time / 2 until it is decided or has run this much longer; by default End Time "
                "x 3. A shot undecided after that is reported as undecided. Runs given by "
                "Number of Steps, or with Stop When Decided false, are not extended",
                "", non_negative())
      .real("Rest Speed Fraction",
            "With an impactor: at the end of a run it is embedded (at rest in the target) when "
            "its speed along the flight axis is at most this fraction of the impact speed "
            "(0.05: below 0.25 % of its kinetic energy)",
            "0.05", above_zero_at_most(1.0));
  return s;
}

input::SchemaPtr output_schema() {
  using namespace input;
  auto s = std::make_shared<Schema>("What is written, where and how often.");
  s->text("Directory", "Output directory; empty: '<deck name>_output' in the working directory", "")
      .integer("Snapshots",
               "Field snapshots after the initial one, evenly spaced over End Time (a shot "
               "stopped once decided ends with one); 0: none. By default 10 unless Snapshot "
               "Interval is given",
               "", non_negative(), true)
      .quantity("Snapshot Interval", units::kTime,
                "Instead of Snapshots: simulated time between field snapshots, whatever End "
                "Time, so a shot that stops early or is extended keeps the same frame rate "
                "(and ends with a snapshot of its last step)",
                "", positive())
      .text("Fields",
            "Snapshot fields: any of displacement, velocity, force, damage (with laminate regions "
            "damage also writes fiber_damage, matrix_damage and delamination: broken fractions "
            "by bond family, delamination counting the interply bonds within laminates; with a "
            "hat stringer also disbond, the broken fraction of the skin-stringer bondline's "
            "bonds)",
            "displacement velocity damage")
      .integer("History Interval", "Steps between history rows", "10", at_least(1))
      .integer("Checkpoint Interval",
               "Steps between checkpoints (checkpoint.h5, for `pdimpact run --restart`); 0: none",
               "0", non_negative())
      .quantity("Progress Interval", units::kTime, "Wall-clock time between progress lines", "5 s",
                positive());
  return s;
}

void describe(std::ostream& os, const input::Schema& schema, const std::string& path);

void table(std::ostream& os, const std::vector<input::Parameter>& params) {
  if (params.empty()) return;
  os << "| Parameter | Type | Default | Range / choices | Description |\n"
     << "|---|---|---|---|---|\n";
  for (const auto& p : params) {
    std::string range;
    if (p.kind == input::Kind::Choice) {
      for (const auto& c : p.choices) range += (range.empty() ? "" : ", ") + c;
    } else if (p.range.bounded()) {
      range =
          p.range.describe(p.kind == input::Kind::Quantity ? p.dimension : units::kDimensionless);
    }
    std::string def =
        p.required ? "**required**" : (p.has_default ? "`" + p.default_value + "`" : "optional");
    if (p.has_default && p.default_value.empty()) def = "empty";
    os << "| " << p.name << " | " << p.type_name() << " | " << def << " | " << range << " | "
       << p.doc << " |\n";
  }
  os << "\n";
}

void describe(std::ostream& os, const input::Schema& schema, const std::string& path) {
  os << "### `" << (path.empty() ? "(deck root)" : path) << "`\n\n";
  if (!schema.doc().empty()) os << schema.doc() << "\n\n";
  table(os, schema.parameters());
  for (const auto& [option, sub] : schema.variant_options()) {
    os << "With `" << schema.variant_key()->name << " = " << option << "`: " << sub->doc()
       << "\n\n";
    table(os, sub->parameters());
  }
  for (const auto& [name, sub] : schema.sublists()) {
    if (schema.is_optional_sublist(name)) os << "Optional sublist `" << name << "`:\n\n";
    describe(os, *sub, path.empty() ? name : path + "/" + name);
  }
  if (schema.entries_schema()) {
    describe(os, *schema.entries_schema(), path + "/<" + schema.entries_what() + " name>");
  }
}

}  // namespace

input::SchemaPtr deck_schema() {
  using namespace input;
  auto list_of = [](const std::string& doc, const std::string& what, SchemaPtr entry) {
    auto s = std::make_shared<Schema>(doc);
    s->entries(what, std::move(entry));
    return s;
  };
  auto root = std::make_shared<Schema>(
      "A pdimpact deck: one Teuchos XML ParameterList. Quantities are strings with units, e.g. "
      "`<Parameter name=\"Density\" type=\"string\" value=\"98.6 lb/ft^3\"/>`.");
  root->text("Title", "Free text shown in the summary", "")
      .sublist("Discretization", discretization_schema())
      .sublist("Materials", list_of("Materials by name.", "material", material_schema()))
      .sublist("Laminates", list_of("Laminates by name.", "laminate", laminate_schema()))
      .sublist("Regions",
               list_of("Regions by name; each is one lattice block.", "region", region_schema()))
      .sublist("Bond Filters", list_of("Pre-cracks by name: planar rectangles no bond crosses.",
                                       "bond filter", bond_filter_schema()))
      .sublist("Node Sets", list_of("Node sets by name, for boundary conditions.", "node set",
                                    node_set_schema()))
      .sublist("Boundary Conditions", list_of("Boundary conditions by name.", "boundary condition",
                                              boundary_condition_schema()))
      .optional_sublist("Impactor", impactor_schema())
      .optional_sublist("Short-Range Forces", short_range_schema())
      .optional_sublist("Strength Scatter", strength_scatter_schema())
      .optional_sublist("Ballistic Limit", ballistic_limit_schema())
      .sublist("Solver", solver_schema())
      .sublist("Output", output_schema());
  return root;
}

std::string parameter_reference() {
  std::ostringstream os;
  os << "# pdimpact deck parameters\n\n"
     << "Generated by `pdimpact help` from the code's own parameter declarations; do not edit.\n"
     << "Units: lengths m, cm, mm, um, km, in, ft; masses kg, g, lb; times s, ms, us, ns; forces "
        "N,\n"
     << "kN, lbf; pressures Pa, kPa, MPa, GPa, psi, ksi, Msi; energies J, kJ; combine with `*`,\n"
     << "`-` (product), `/` and `^` (`in-lbf/in^2`, `lb/ft^3`, `1/s`).\n\n";
  describe(os, *deck_schema(), "");
  return os.str();
}

}  // namespace pdimpact
