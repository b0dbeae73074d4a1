#include "pdimpact/setup/material_input.hpp"

namespace pdimpact {

input::SchemaPtr pmb_schema() {
  using namespace input;
  auto pmb = std::make_shared<Schema>(
      "Isotropic bond-based PMB solid: c = 18K/(pi delta^4), nu = 1/4, E = 1.5 K.");
  pmb->quantity("Density", units::kDensity, "Mass density", "", positive(), true)
      .quantity("Bulk Modulus", units::kPressure, "Bulk modulus K", "", positive(), true)
      .quantity("Fracture Energy", units::kEnergyPerArea,
                "Critical energy release rate G0; sets s0 = sqrt(5 G0/(9 K delta)). Give this or "
                "Critical Stretch, or neither for an unbreakable material",
                "", positive())
      .real("Critical Stretch", "Bond stretch at which bonds break (instead of Fracture Energy)",
            "", positive(), true)
      .choice("Micromodulus",
              "Continuum: c = 18K/(pi delta^4). Lattice: c scaled so an interior node of the "
              "lattice stores exactly 4.5 K eps^2 under dilatation eps. Node Family: scaled per "
              "node on its own family (also removes the softening of surface nodes)",
              {"Continuum", "Lattice", "Node Family"}, "Node Family");
  return pmb;
}

PmbMaterial read_pmb(const input::Section& s) {
  PmbMaterial m;
  m.name = s.name();
  m.density = s.quantity("Density", units::kDensity);
  m.bulk_modulus = s.quantity("Bulk Modulus", units::kPressure);
  if (s.has("Fracture Energy") && s.has("Critical Stretch")) {
    s.fail("Critical Stretch", "give either Fracture Energy or Critical Stretch, not both");
  }
  if (s.has("Fracture Energy"))
    m.fracture_energy = s.quantity("Fracture Energy", units::kEnergyPerArea);
  if (s.has("Critical Stretch")) m.critical_stretch = s.real("Critical Stretch");
  const std::string mode = s.text("Micromodulus");
  m.micromodulus = mode == "Continuum" ? Micromodulus::Continuum
                   : mode == "Lattice" ? Micromodulus::Lattice
                                       : Micromodulus::NodeFamily;
  return m;
}

input::SchemaPtr lamina_schema() {
  using namespace input;
  using units::kEnergyPerArea;
  using units::kPressure;
  auto s = std::make_shared<Schema>(
      "Orthotropic composite lamina, axes 1 = fibre, 2 = in-plane transverse, 3 = through the "
      "thickness. Values the paper does not give default to transverse isotropy about the fibre "
      "(E33 = E22, G13 = G12, nu13 = nu12, G23 = E22 / (2 (1 + nu23))).");
  s->quantity("Density", units::kDensity, "Mass density", "", positive(), true)
      .quantity("E11", kPressure, "Fibre-direction modulus", "", positive(), true)
      .quantity("E22", kPressure, "In-plane transverse modulus", "", positive(), true)
      .real("Nu12", "Major Poisson ratio", "", between(0.0, 0.5))
      .quantity("G12", kPressure, "In-plane shear modulus", "", positive(), true)
      .quantity("E33", kPressure, "Through-thickness modulus; default E22", "", positive())
      .quantity("G13", kPressure, "Transverse shear modulus 1-3; default G12", "", positive())
      .real("Nu13", "Poisson ratio 1-3; default Nu12", "", between(0.0, 0.5), true)
      .real("Nu23", "Poisson ratio 2-3 (not in the paper; 0.5 is typical of carbon/epoxy)", "0.5",
            between(0.0, 0.99))
      .quantity("G23", kPressure, "Transverse shear modulus 2-3; default E22 / (2 (1 + Nu23))", "",
                positive())
      .real("Fiber Tension Failure Strain", "e_ft0, from 0 degree tension", "", positive())
      .real("Fiber Compression Failure Strain", "e_fc0 (negative), from 0 degree compression", "",
            Range{-1.0, 0.0, false, true})
      .real("Matrix Tension Failure Strain", "e_mt0, from 90 degree tension", "", positive())
      .real("Matrix Compression Failure Strain", "e_mc0 (negative), from 90 degree compression", "",
            Range{-1.0, 0.0, false, true})
      .real("Matrix Shear Failure Strain", "e_ms0, from +-45 degree tension", "", positive())
      .quantity("Mode I Toughness", kEnergyPerArea, "G_Ic, from the DCB test", "", positive(), true)
      .quantity("Mode II Toughness", kEnergyPerArea, "G_IIc, from the ENF test", "", positive(),
                true)
      .quantity(
          "Interlaminar Normal Strength", kPressure,
          "N, the interply traction at which a delamination starts to open (not in the "
          "paper; 60 MPa is typical of the interlaminar tensile strength of "
          "carbon/toughened-epoxy tape such as IM7/8552). Used as min(N, the mesh-size "
          "adjusted strength, sqrt(2 G_Ic K_n)) with K_n = E33 / t the pair's penalty stiffness: "
          "see Cohesive Zone Pairs",
          "60 MPa", positive())
      .quantity("Interlaminar Shear Strength", kPressure,
                "S, the interply shear traction at which a delamination starts to slide (not in "
                "the paper; 90 MPa is typical of IM7/8552-class tape). Used as min(S, the "
                "mesh-size adjusted strength, sqrt(2 G_IIc K_s))",
                "90 MPa", positive())
      .real("Mixed Mode Exponent",
            "eta of the Benzeggagh-Kenane rule G_c = G_Ic + (G_IIc - G_Ic) B^eta, B the shear "
            "share of the energy (not in the paper; 2.1 is the value fitted for IM7/8552 in NASA's "
            "mixed-mode delamination benchmarks)",
            "2.1", between(0.5, 20.0))
      .real("Cohesive Zone Pairs",
            "Interply pairs the cohesive zone should span: where the grid is coarser than the "
            "zone length 9 pi E33 G_c / (32 strength^2) over this many spacings, the strength is "
            "lowered to sqrt(9 pi E33 G_c / (32 pairs dx)) so that delaminations grow at G_c "
            "whatever the grid (Turon et al., Eng. Fract. Mech. 74, 2007). Default 0: no "
            "adjustment (at the paper's 0.141 in grid, 3 pairs would give 12 / 22 MPa, and an "
            "impact then delaminates most of a panel)",
            "0", between(0.0, 100.0))
      .real("Softening Strain",
            "eps_0 of the matrix softening C_m = C_m0 / (1 + eps / eps_0) (not in the paper; "
            "0.02 makes matrix bonds 26 % softer at e_mt0 = 0.00715)",
            "0.02", positive())
      .quantity("Rate Time", units::kTime,
                "tau of the rate term D eps-dot, D = tau x stiffness (not in the paper): a "
                "Kelvin-Voigt dashpot tau c on each intact fibre, matrix and interply bond (on "
                "the bond force, as in the paper; not on the dilatation term, nor on the "
                "interply shear). Default 0: off. Integrated exactly as a split step of its own "
                "(solver/viscous_step.hpp), so the time step does not depend on it; it costs a "
                "pass over the bonds per term of a Chebyshev series (`pdimpact check` prints "
                "the count: 10 a step on the paper's flat panel). 1 us adds 1e-3 of the modulus to "
                "the stress per "
                "1000/s",
                "0 s", non_negative())
      .real("Hourglass Stiffness",
            "beta of the control of the layers' zero-energy modes (solver/layer_fit.hpp): a "
            "penalty, with modulus beta (G13 + G23) / 2, on the part of the transverse "
            "displacements of each node's in-layer bonds that a quadratic fit cannot follow. "
            "It leaves every locally quadratic deformation (homogeneous strain, bending) and all "
            "in-plane fields untouched, so no elastic constant changes. Without it (0) a "
            "transverse displacement alternating from one node column to the next stores no "
            "energy, and a crack tip or a contact zone kinks between two columns. The default "
            "4 gives a wave 2 spacings long the continuum's transverse shear energy (0.96 of "
            "it) and waves of 3 to 16 spacings 0.50 to 0.81 of it (0.02 to 0.80 without: "
            "tests/unit/test_transverse_modes.cpp). Acts on nodes with interply bonds (a lone "
            "layer has no frame)",
            "4", between(0.0, 10.0));
  return s;
}

LaminaMaterial read_lamina(const input::Section& s) {
  using units::kPressure;
  LaminaMaterial m;
  m.name = s.name();
  m.density = s.quantity("Density", units::kDensity);
  m.E11 = s.quantity("E11", kPressure);
  m.E22 = s.quantity("E22", kPressure);
  m.nu12 = s.real("Nu12");
  m.G12 = s.quantity("G12", kPressure);
  m.E33 = s.has("E33") ? s.quantity("E33", kPressure) : m.E22;
  m.G13 = s.has("G13") ? s.quantity("G13", kPressure) : m.G12;
  m.nu13 = s.has("Nu13") ? s.real("Nu13") : m.nu12;
  m.nu23 = s.real("Nu23");
  m.G23 = s.has("G23") ? s.quantity("G23", kPressure) : m.E22 / (2.0 * (1.0 + m.nu23));
  m.fiber_tension = s.real("Fiber Tension Failure Strain");
  m.fiber_compression = s.real("Fiber Compression Failure Strain");
  m.matrix_tension = s.real("Matrix Tension Failure Strain");
  m.matrix_compression = s.real("Matrix Compression Failure Strain");
  m.matrix_shear = s.real("Matrix Shear Failure Strain");
  m.mode_I_toughness = s.quantity("Mode I Toughness", units::kEnergyPerArea);
  m.mode_II_toughness = s.quantity("Mode II Toughness", units::kEnergyPerArea);
  m.interlaminar_normal_strength = s.quantity("Interlaminar Normal Strength", kPressure);
  m.interlaminar_shear_strength = s.quantity("Interlaminar Shear Strength", kPressure);
  m.mixed_mode_exponent = s.real("Mixed Mode Exponent");
  m.cohesive_zone_pairs = s.real("Cohesive Zone Pairs");
  m.softening_strain = s.real("Softening Strain");
  m.rate_time = s.quantity("Rate Time", units::kTime);
  m.hourglass_stiffness = s.real("Hourglass Stiffness");
  // Positive definiteness of the orthotropic compliance (nu_ij^2 < E_i / E_j and det > 0).
  const double nu21 = m.nu12 * m.E22 / m.E11, nu31 = m.nu13 * m.E33 / m.E11,
               nu32 = m.nu23 * m.E33 / m.E22;
  const double det = 1 - m.nu12 * nu21 - m.nu23 * nu32 - m.nu13 * nu31 - 2 * nu21 * nu32 * m.nu13;
  if (!(det > 0)) {
    s.fail("Nu23",
           "the Poisson ratios make the lamina's stiffness indefinite (1 - nu12 nu21 - "
           "nu23 nu32 - nu13 nu31 - 2 nu21 nu32 nu13 = " +
               std::to_string(det) + " <= 0)");
  }
  return m;
}

namespace {

struct MaterialModel {
  const char* name;
  input::SchemaPtr (*schema)();
  void (*read)(const input::Section& s, DeckMaterials& into);
};

const MaterialModel material_models[] = {
    {"PMB", pmb_schema,
     [](const input::Section& s, DeckMaterials& into) {
       into.pmb.push_back(read_pmb(s));
       into.pmb_names.push_back(s.name());
     }},
    {"Lamina", lamina_schema,
     [](const input::Section& s, DeckMaterials& into) { into.laminae.push_back(read_lamina(s)); }},
};

}  // namespace

std::vector<std::pair<std::string, input::SchemaPtr>> material_model_schemas() {
  std::vector<std::pair<std::string, input::SchemaPtr>> choices;
  for (const MaterialModel& m : material_models) choices.emplace_back(m.name, m.schema());
  return choices;
}

DeckMaterials read_materials(const input::Section& materials) {
  if (materials.sublist_names().empty()) materials.fail("", "the deck defines no material");
  DeckMaterials out;
  for (const auto& name : materials.sublist_names()) {
    const input::Section m = materials.sublist(name);
    const std::string model = m.text("Model");  // validated: one of the registry's names
    for (const MaterialModel& entry : material_models) {
      if (model == entry.name) entry.read(m, out);
    }
  }
  return out;
}

}  // namespace pdimpact
