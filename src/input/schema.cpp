#include "pdimpact/input/schema.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <sstream>

namespace pdimpact::input {

bool Range::contains(double v) const {
  if (min_open ? !(v > min) : !(v >= min)) return false;
  if (max_open ? !(v < max) : !(v <= max)) return false;
  return true;
}

bool Range::bounded() const {
  return std::isfinite(min) || std::isfinite(max);
}

std::string Range::describe(const units::Dimension& d) const {
  auto fmt = [&](double v) { return units::format(v, d); };
  std::ostringstream os;
  if (std::isfinite(min) && std::isfinite(max)) {
    os << (min_open ? "(" : "[") << fmt(min) << ", " << fmt(max) << (max_open ? ")" : "]");
  } else if (std::isfinite(min)) {
    os << (min_open ? "> " : ">= ") << fmt(min);
  } else if (std::isfinite(max)) {
    os << (max_open ? "< " : "<= ") << fmt(max);
  }
  return os.str();
}

Range positive() {
  return Range{0.0, std::numeric_limits<double>::infinity(), true, false};
}
Range non_negative() {
  return Range{0.0, std::numeric_limits<double>::infinity(), false, false};
}
Range at_least(double min) {
  return Range{min, std::numeric_limits<double>::infinity(), false, false};
}
Range between(double min, double max) {
  return Range{min, max, false, false};
}
Range above_zero_at_most(double max) {
  return Range{0.0, max, true, false};
}

std::string Parameter::type_name() const {
  switch (kind) {
    case Kind::Quantity:
      return grid_multiple ? "string: length, or '<number> dx'"
                           : "string: " + units::describe(dimension);
    case Kind::Vector:
      return "string: " + std::to_string(components) + " x " + units::describe(dimension);
    case Kind::Real:
      return "double";
    case Kind::Integer:
      return "int";
    case Kind::Boolean:
      return "bool";
    case Kind::Choice:
      return "string: one of the choices";
    case Kind::Text:
      return "string";
  }
  return "";
}

namespace {
Parameter make(const std::string& name, Kind kind, const std::string& doc, const std::string& def,
               bool required) {
  Parameter p;
  p.name = name;
  p.kind = kind;
  p.doc = doc;
  p.has_default = !def.empty();
  p.default_value = def;
  p.required = required;
  return p;
}
}  // namespace

Schema& Schema::quantity(const std::string& name, units::Dimension d, const std::string& doc,
                         const std::string& def, Range range, bool required) {
  Parameter p = make(name, Kind::Quantity, doc, def, required);
  p.dimension = d;
  p.range = range;
  parameters_.push_back(p);
  return *this;
}

Schema& Schema::length_or_grid_multiple(const std::string& name, const std::string& doc,
                                        const std::string& def) {
  Parameter p = make(name, Kind::Quantity, doc, def, false);
  p.dimension = units::kLength;
  p.range = positive();
  p.grid_multiple = true;
  parameters_.push_back(p);
  return *this;
}

Schema& Schema::vector(const std::string& name, units::Dimension d, int components,
                       const std::string& doc, const std::string& def, bool required) {
  Parameter p = make(name, Kind::Vector, doc, def, required);
  p.dimension = d;
  p.components = components;
  parameters_.push_back(p);
  return *this;
}

Schema& Schema::real(const std::string& name, const std::string& doc, const std::string& def,
                     Range range, bool optional) {
  Parameter p = make(name, Kind::Real, doc, def, def.empty() && !optional);
  p.range = range;
  parameters_.push_back(p);
  return *this;
}

Schema& Schema::integer(const std::string& name, const std::string& doc, const std::string& def,
                        Range range, bool optional) {
  Parameter p = make(name, Kind::Integer, doc, def, def.empty() && !optional);
  p.range = range;
  parameters_.push_back(p);
  return *this;
}

Schema& Schema::boolean(const std::string& name, const std::string& doc, bool def) {
  parameters_.push_back(make(name, Kind::Boolean, doc, def ? "true" : "false", false));
  return *this;
}

Schema& Schema::choice(const std::string& name, const std::string& doc,
                       std::vector<std::string> choices, const std::string& def) {
  Parameter p = make(name, Kind::Choice, doc, def, def.empty());
  p.choices = std::move(choices);
  parameters_.push_back(p);
  return *this;
}

Schema& Schema::text(const std::string& name, const std::string& doc, const std::string& def,
                     bool required) {
  Parameter p = make(name, Kind::Text, doc, def, required);
  // A text default may legitimately be empty ("no title"): keep it a default, not "required".
  p.has_default = !required;
  parameters_.push_back(p);
  return *this;
}

Schema& Schema::sublist(const std::string& name, SchemaPtr schema) {
  sublists_.emplace_back(name, std::move(schema));
  return *this;
}

Schema& Schema::optional_sublist(const std::string& name, SchemaPtr schema) {
  optional_sublists_.push_back(name);
  return sublist(name, std::move(schema));
}

bool Schema::is_optional_sublist(const std::string& name) const {
  for (const auto& n : optional_sublists_) {
    if (n == name) return true;
  }
  return false;
}

Schema& Schema::entries(const std::string& what, SchemaPtr schema) {
  entries_what_ = what;
  entries_ = std::move(schema);
  return *this;
}

Schema& Schema::variant(const std::string& key, const std::string& doc,
                        std::map<std::string, SchemaPtr> options, const std::string& def) {
  std::vector<std::string> names;
  for (const auto& [option, schema] : options) names.push_back(option);
  choice(key, doc, names, def);
  variant_key_ = key;
  variant_options_ = std::move(options);
  return *this;
}

const Parameter* Schema::variant_key() const {
  return variant_key_.empty() ? nullptr : find(variant_key_);
}

const Parameter* Schema::find(const std::string& name) const {
  for (const auto& p : parameters_) {
    if (p.name == name) return &p;
  }
  return nullptr;
}

namespace {
std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const bool same = std::tolower(static_cast<unsigned char>(a[i - 1])) ==
                        std::tolower(static_cast<unsigned char>(b[j - 1]));
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (same ? 0 : 1)});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}
}  // namespace

std::vector<std::string> near_names(const std::string& name,
                                    const std::vector<std::string>& candidates) {
  std::vector<std::pair<std::size_t, std::string>> scored;
  const std::size_t limit = std::max<std::size_t>(2, name.size() / 3);
  for (const auto& c : candidates) {
    const std::size_t d = edit_distance(name, c);
    if (d <= limit) scored.emplace_back(d, c);
  }
  std::stable_sort(scored.begin(), scored.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<std::string> out;
  for (const auto& s : scored) out.push_back(s.second);
  return out;
}

}  // namespace pdimpact::input
