#pragma once
// Small decks for tests, written as XML text so that tests go through the same validation and
// setup as a user's deck.
#include <string>

#include "pdimpact/driver/deck_schema.hpp"
#include "pdimpact/input/deck.hpp"

namespace pdimpact::test {

inline std::string param(const std::string& name, const std::string& value,
                         const std::string& type = "string") {
  return "<Parameter name=\"" + name + "\" type=\"" + type + "\" value=\"" + value + "\"/>\n";
}

inline std::string list(const std::string& name, const std::string& body) {
  return "<ParameterList name=\"" + name + "\">\n" + body + "</ParameterList>\n";
}

struct CubeDeck {
  int nodes_per_side = 12;
  std::string spacing = "1 mm";
  std::string horizon = "3.015 dx";
  std::string micromodulus = "Node Family";
  std::string breakage = "";    // e.g. param("Fracture Energy", "8 J/m^2")
  std::string node_sets = "";   // body of the Node Sets list
  std::string conditions = "";  // body of the Boundary Conditions list
  std::string solver = param("Number of Steps", "10", "int");
  std::string output = param("Snapshots", "0", "int");

  std::string xml() const {
    const std::string side = std::to_string(nodes_per_side) + " " + std::to_string(nodes_per_side) +
                             " " + std::to_string(nodes_per_side) + " mm";
    return list("pdimpact",
                list("Discretization", param("Grid Spacing", spacing) + param("Horizon", horizon)) +
                    list("Materials",
                         list("solid", param("Model", "PMB") + param("Density", "2440 kg/m^3") +
                                           param("Bulk Modulus", "48 GPa") +
                                           param("Micromodulus", micromodulus) + breakage)) +
                    list("Regions", list("cube", param("Material", "solid") +
                                                     param("Lower Corner", "0 0 0 mm") +
                                                     param("Upper Corner", side))) +
                    list("Node Sets", node_sets) + list("Boundary Conditions", conditions) +
                    list("Solver", solver) + list("Output", output));
  }
  input::Deck deck() const { return input::Deck::parse(xml(), "test.xml", *deck_schema()); }
};

/// A PMB plate in the x-y plane (1 mm grid); `extra` holds further lists (node sets, impactor).
struct PlateDeck {
  std::string center = "0 0 0 mm";
  std::string length = "30 mm", width = "30 mm", thickness = "4 mm";
  std::string density = "2440 kg/m^3", bulk_modulus = "48 GPa";
  std::string extra = "";
  std::string solver = param("Number of Steps", "1", "int");

  std::string xml() const {
    return list(
        "pdimpact",
        list("Discretization", param("Grid Spacing", "1 mm")) +
            list("Materials",
                 list("solid", param("Density", density) + param("Bulk Modulus", bulk_modulus))) +
            list("Regions",
                 list("plate", param("Material", "solid") + param("Shape", "Plate") +
                                   param("Center", center) + param("Length", length) +
                                   param("Width", width) + param("Thickness", thickness))) +
            extra + list("Solver", solver) + list("Output", param("Snapshots", "0", "int")));
  }
  input::Deck deck() const { return input::Deck::parse(xml(), "plate.xml", *deck_schema()); }
};

/// A laminate plate of Table 1's IM7/8552 (xml/materials) at the paper's grid, 0.141 in with a
/// horizon of 2.015 dx; `material` adds parameters to the material, `extra` further lists.
struct LaminateDeck {
  std::string layup = "[0]8", ply_thickness = "0.0216 in", smearing = "By Angle";
  int sublaminates = 8;
  std::string length = "2.82 in", width = "2.82 in";
  std::string material = "";
  std::string extra = "";
  std::string solver = param("Number of Steps", "1", "int");

  std::string xml() const {
    return list(
        "pdimpact",
        list("Discretization", param("Grid Spacing", "0.141 in") + param("Horizon", "2.015 dx")) +
            list("Materials", list("IM7", param("File", std::string(PDIMPACT_SOURCE_DIR) +
                                                            "/xml/materials/IM7_8552.xml") +
                                              material)) +
            list("Laminates",
                 list("stack", param("Material", "IM7") + param("Layup", layup) +
                                   param("Ply Thickness", ply_thickness) +
                                   param("Sublaminates", std::to_string(sublaminates), "int") +
                                   param("Smearing", smearing))) +
            list("Regions", list("plate", param("Shape", "Laminate") + param("Laminate", "stack") +
                                              param("Length", length) + param("Width", width))) +
            extra + list("Solver", solver) + list("Output", param("Snapshots", "0", "int")));
  }
  input::Deck deck() const { return input::Deck::parse(xml(), "laminate.xml", *deck_schema()); }
};

}  // namespace pdimpact::test
