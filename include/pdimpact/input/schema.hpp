#pragma once
// The valid parameters of a deck section: name, type, doc string, default and range. Every
// component declares its own Schema; the deck is validated against their composition before any
// work, and `pdimpact help` prints them, so the reference cannot drift from the code.
#include <limits>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "pdimpact/core/units.hpp"

namespace pdimpact::input {

enum class Kind {
  Quantity,  // string "<number> <unit>"
  Vector,    // string "<n numbers> <unit>"
  Real,      // double
  Integer,   // int
  Boolean,   // bool
  Choice,    // string, one of a list
  Text,      // string
};

struct Range {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_open = false;
  bool max_open = false;
  bool contains(double v) const;
  bool bounded() const;
  std::string describe(const units::Dimension& d) const;
};
Range positive();
Range non_negative();
Range at_least(double min);
Range between(double min, double max);  // closed
Range above_zero_at_most(double max);   // (0, max]

struct Parameter {
  std::string name;
  Kind kind = Kind::Text;
  std::string doc;
  bool has_default = false;
  std::string default_value;  // text form; typed when written into the deck
  bool required = false;      // neither default nor required: optional, absent means "off"
  units::Dimension dimension = units::kDimensionless;
  int components = 1;
  Range range;
  std::vector<std::string> choices;
  bool grid_multiple = false;  // a length may also be written "<number> dx"

  std::string type_name() const;
};

class Schema;
using SchemaPtr = std::shared_ptr<const Schema>;

class Schema {
 public:
  explicit Schema(std::string doc = "") : doc_(std::move(doc)) {}

  // Parameters. `def` empty and `required` false: optional without default.
  Schema& quantity(const std::string& name, units::Dimension d, const std::string& doc,
                   const std::string& def = "", Range range = {}, bool required = false);
  Schema& length_or_grid_multiple(const std::string& name, const std::string& doc,
                                  const std::string& def);
  Schema& vector(const std::string& name, units::Dimension d, int components,
                 const std::string& doc, const std::string& def = "", bool required = false);
  /// `def` empty: required unless `optional`.
  Schema& real(const std::string& name, const std::string& doc, const std::string& def,
               Range range = {}, bool optional = false);
  Schema& integer(const std::string& name, const std::string& doc, const std::string& def,
                  Range range = {}, bool optional = false);
  Schema& boolean(const std::string& name, const std::string& doc, bool def);
  Schema& choice(const std::string& name, const std::string& doc, std::vector<std::string> choices,
                 const std::string& def = "");
  Schema& text(const std::string& name, const std::string& doc, const std::string& def = "",
               bool required = false);

  /// A sublist with a fixed name, created (with its defaults) when the deck omits it.
  Schema& sublist(const std::string& name, SchemaPtr schema);
  /// A sublist with a fixed name that may be absent (the feature is then off).
  Schema& optional_sublist(const std::string& name, SchemaPtr schema);
  bool is_optional_sublist(const std::string& name) const;
  /// Any number of sublists with user-chosen names (materials, regions, ...), each validated
  /// against `schema`. `what` names one entry in messages ("material").
  Schema& entries(const std::string& what, SchemaPtr schema);
  /// The parameter `key` picks one of `options`; the chosen schema's parameters join this one's.
  Schema& variant(const std::string& key, const std::string& doc,
                  std::map<std::string, SchemaPtr> options, const std::string& def = "");

  const std::string& doc() const { return doc_; }
  const std::vector<Parameter>& parameters() const { return parameters_; }
  const std::vector<std::pair<std::string, SchemaPtr>>& sublists() const { return sublists_; }
  const std::string& entries_what() const { return entries_what_; }
  const SchemaPtr& entries_schema() const { return entries_; }
  const Parameter* variant_key() const;
  const std::map<std::string, SchemaPtr>& variant_options() const { return variant_options_; }
  const Parameter* find(const std::string& name) const;

 private:
  std::string doc_;
  std::vector<Parameter> parameters_;
  std::vector<std::pair<std::string, SchemaPtr>> sublists_;
  std::vector<std::string> optional_sublists_;
  std::string entries_what_;
  SchemaPtr entries_;
  std::string variant_key_;
  std::map<std::string, SchemaPtr> variant_options_;
};

/// Names in `candidates` close to `name` (case-insensitive edit distance), best first.
std::vector<std::string> near_names(const std::string& name,
                                    const std::vector<std::string>& candidates);

}  // namespace pdimpact::input
