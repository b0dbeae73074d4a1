// Must show 7: bad decks give messages that name the file, the parameter's path and what was
// expected (the CLI's non-zero exit for the same decks is checked by tests/regression).
#include <gtest/gtest.h>

#include "deck_text.hpp"
#include "pdimpact/core/error.hpp"
#include "pdimpact/driver/simulation.hpp"

namespace pdimpact {
namespace {

using test::list;
using test::param;

/// The message a deck's validation and setup give, or "" when the deck is accepted.
std::string error_of(const std::string& xml) {
  try {
    const auto deck = input::Deck::parse(xml, "bad.xml", *deck_schema());
    Simulation sim(deck);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::string with_material(const std::string& material_body) {
  test::CubeDeck d;
  std::string xml = d.xml();
  const std::string from = "<ParameterList name=\"solid\">\n";
  const auto begin = xml.find(from) + from.size();
  const auto end = xml.find("</ParameterList>", begin);
  return xml.replace(begin, end - begin, material_body);
}

const std::string kGoodMaterial =
    param("Model", "PMB") + param("Density", "2440 kg/m^3") + param("Bulk Modulus", "48 GPa");

TEST(DeckErrors, GoodDeckIsAccepted) {
  EXPECT_EQ(error_of(with_material(kGoodMaterial)), "");
}

TEST(DeckErrors, UnknownParameter) {
  const auto m = error_of(with_material(kGoodMaterial + param("Colour", "red")));
  EXPECT_NE(m.find("bad.xml: Materials/solid/Colour: unknown parameter"), std::string::npos) << m;
  EXPECT_NE(m.find("Valid here: 'File', 'Model', 'Density'"), std::string::npos) << m;
}

TEST(DeckErrors, MisspelledParameterSuggestsTheNearName) {
  const auto m = error_of(with_material(param("Model", "PMB") + param("Densty", "2440 kg/m^3") +
                                        param("Bulk Modulus", "48 GPa")));
  EXPECT_NE(m.find("Materials/solid/Densty: unknown parameter; did you mean 'Density'?"),
            std::string::npos)
      << m;
  // ... and the required Density is then reported missing, in the same pass.
  EXPECT_NE(m.find("Materials/solid/Density: missing required parameter"), std::string::npos) << m;
}

TEST(DeckErrors, WrongType) {
  const auto m = error_of(with_material(param("Model", "PMB") + param("Density", "2440", "double") +
                                        param("Bulk Modulus", "48 GPa")));
  EXPECT_NE(m.find("Materials/solid/Density: has type 'double', expected type 'string'"),
            std::string::npos)
      << m;
  EXPECT_NE(m.find("quantities carry units"), std::string::npos) << m;
}

TEST(DeckErrors, UnknownUnit) {
  const auto m = error_of(with_material(param("Model", "PMB") + param("Density", "2440 kg/m^3") +
                                        param("Bulk Modulus", "48 Gpa")));
  EXPECT_NE(m.find("Materials/solid/Bulk Modulus: unknown unit 'Gpa'"), std::string::npos) << m;
}

TEST(DeckErrors, WrongDimension) {
  const auto m = error_of(with_material(param("Model", "PMB") + param("Density", "2440 kg/m^2") +
                                        param("Bulk Modulus", "48 GPa")));
  EXPECT_NE(m.find("Materials/solid/Density: 'kg/m^2' is a"), std::string::npos) << m;
  EXPECT_NE(m.find("expected a density [kg/m^3]"), std::string::npos) << m;
}

TEST(DeckErrors, MissingUnit) {
  const auto m = error_of(with_material(param("Model", "PMB") + param("Density", "2440") +
                                        param("Bulk Modulus", "48 GPa")));
  EXPECT_NE(m.find("Materials/solid/Density: '2440' has no unit"), std::string::npos) << m;
}

TEST(DeckErrors, OutOfRange) {
  const auto negative = error_of(with_material(
      param("Model", "PMB") + param("Density", "-2440 kg/m^3") + param("Bulk Modulus", "48 GPa")));
  EXPECT_NE(negative.find("Materials/solid/Density: value '-2440 kg/m^3' = -2440 kg/m^3 is out of "
                          "range > 0 kg/m^3"),
            std::string::npos)
      << negative;
  test::CubeDeck d;
  d.solver = param("Number of Steps", "10", "int") + param("Safety Factor", "1.5", "double");
  const auto safety = error_of(d.xml());
  EXPECT_NE(safety.find("Solver/Safety Factor: value 1.5 is out of range (0, 1]"),
            std::string::npos)
      << safety;
}

TEST(DeckErrors, HorizonNotLargerThanGridSpacing) {
  test::CubeDeck d;
  d.horizon = "0.8 mm";
  const auto m = error_of(d.xml());
  EXPECT_NE(m.find("Discretization/Horizon: horizon 0.0008 m must be larger than the lattice "
                   "spacing 0.001 m"),
            std::string::npos)
      << m;
}

TEST(DeckErrors, MissingRequired) {
  const auto m = error_of(with_material(param("Model", "PMB") + param("Density", "2440 kg/m^3")));
  EXPECT_NE(m.find("Materials/solid/Bulk Modulus: missing required parameter"), std::string::npos)
      << m;
}

TEST(DeckErrors, MalformedXml) {
  const auto m = error_of(
      "<ParameterList name=\"pdimpact\">\n<ParameterList name=\"Solver\">\n"
      "</ParameterList>\n");
  EXPECT_NE(m.find("bad.xml: malformed XML deck"), std::string::npos) << m;
}

TEST(DeckErrors, BadChoiceSuggests) {
  const auto m = error_of(with_material(kGoodMaterial + param("Micromodulus", "Lattise")));
  EXPECT_NE(m.find("'Lattise' is not a valid choice; did you mean 'Lattice'?"), std::string::npos)
      << m;
}

TEST(DeckErrors, UnknownReferenceNamesTheDefinedOnes) {
  test::CubeDeck d;
  std::string xml = d.xml();
  xml.replace(xml.find("value=\"solid\""), 13, "value=\"steel\"");
  const auto m = error_of(xml);
  EXPECT_NE(m.find("Regions/cube/Material: no material named 'steel' Defined: 'solid'"),
            std::string::npos)
      << m;
}

TEST(DeckErrors, TimeStepAboveStableIsRefusedUnlessForced) {
  test::CubeDeck d;
  d.solver = param("Number of Steps", "10", "int") + param("Time Step", "1 ms");
  const auto m = error_of(d.xml());
  EXPECT_NE(m.find("Solver/Time Step: 0.001 s exceeds Safety Factor x stable step"),
            std::string::npos)
      << m;
  d.solver += param("Force Time Step", "true", "bool");
  EXPECT_EQ(error_of(d.xml()), "");
}

TEST(DeckErrors, AllProblemsReportedAtOnce) {
  const auto m = error_of(with_material(param("Model", "PMB") + param("Densty", "1 kg/m^3") +
                                        param("Bulk Modulus", "48 psf")));
  EXPECT_NE(m.find("3 problems in the deck"), std::string::npos) << m;
}

TEST(DeckErrors, IncludedMaterialFileMustExist) {
  const auto m = error_of(with_material(param("File", "no/such/material.xml")));
  EXPECT_NE(m.find("bad.xml: Materials/solid/File: './no/such/material.xml' cannot be opened"),
            std::string::npos)
      << m;
}

TEST(DeckErrors, LaminaNeedsItsParametersAndCannotFillARegionYet) {
  const std::string lamina = param("Model", "Lamina") + param("Density", "98.6 lb/ft^3") +
                             param("E11", "22.05 Msi") + param("E22", "1.355 Msi") +
                             param("Nu12", "0.356", "double") + param("G12", "0.68 Msi");
  const auto missing = error_of(with_material(lamina));
  EXPECT_NE(missing.find("Materials/solid/Mode I Toughness: missing required parameter"),
            std::string::npos)
      << missing;
  const std::string complete = lamina + param("Fiber Tension Failure Strain", "0.01578", "double") +
                               param("Fiber Compression Failure Strain", "-0.01229", "double") +
                               param("Matrix Tension Failure Strain", "0.00715", "double") +
                               param("Matrix Compression Failure Strain", "-0.0294", "double") +
                               param("Matrix Shear Failure Strain", "0.01944", "double") +
                               param("Mode I Toughness", "1.14 in-lbf/in^2") +
                               param("Mode II Toughness", "3.52 in-lbf/in^2");
  const auto region = error_of(with_material(complete));
  EXPECT_NE(region.find("Regions/cube/Material: 'solid' is a Lamina material"), std::string::npos)
      << region;
}

}  // namespace
}  // namespace pdimpact
