#include "pdimpact/input/validate.hpp"

#include <cmath>
#include <sstream>

#include "pdimpact/core/error.hpp"

namespace pdimpact::input {
namespace {

std::string join(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "'" : ", '") + n + "'";
  return out;
}

std::string child_path(const std::string& path, const std::string& name) {
  return path.empty() ? name : path + "/" + name;
}

std::string xml_type(const Teuchos::ParameterEntry& e) {
  if (e.isType<std::string>()) return "string";
  if (e.isType<double>()) return "double";
  if (e.isType<int>()) return "int";
  if (e.isType<bool>()) return "bool";
  return e.getAny().typeName();
}

/// The XML type attribute a parameter of this kind must carry.
std::string expected_xml_type(const Parameter& p) {
  switch (p.kind) {
    case Kind::Real:
      return "double";
    case Kind::Integer:
      return "int";
    case Kind::Boolean:
      return "bool";
    default:
      return "string";
  }
}

void write_default(Teuchos::ParameterList& list, const Parameter& p) {
  switch (p.kind) {
    case Kind::Real:
      list.set(p.name, std::stod(p.default_value), p.doc);
      break;
    case Kind::Integer:
      list.set(p.name, std::stoi(p.default_value), p.doc);
      break;
    case Kind::Boolean:
      list.set(p.name, p.default_value == "true", p.doc);
      break;
    default:
      list.set(p.name, p.default_value, p.doc);
  }
  // Marked as a default, for `pdimpact check` (set() itself records every value as given).
  Teuchos::ParameterEntry& e = list.getEntry(p.name);
  e.setAnyValue(e.getAny(), true);
  e.setDocString(p.doc);
}

/// Empty when the value is acceptable, else what is wrong.
std::string check_value(const Teuchos::ParameterEntry& e, const Parameter& p) {
  const std::string got = xml_type(e);
  const std::string want = expected_xml_type(p);
  const bool int_for_real = p.kind == Kind::Real && e.isType<int>();
  if (got != want && !int_for_real) {
    std::string hint;
    if (p.kind == Kind::Quantity || p.kind == Kind::Vector) {
      hint = ": quantities carry units, e.g. type=\"string\" value=" +
             units::examples(p.dimension).substr(0, units::examples(p.dimension).find(" or"));
    }
    return "has type '" + got + "', expected type '" + want + "' (" + p.type_name() + ")" + hint;
  }
  std::ostringstream os;
  switch (p.kind) {
    case Kind::Quantity:
    case Kind::Vector: {
      const auto& text = Teuchos::getValue<std::string>(e);
      double multiple = 0;
      if (p.grid_multiple && parse_grid_multiple(text, multiple)) {
        if (!(multiple > 0)) return "grid multiple must be > 0, got '" + text + "'";
        return "";
      }
      std::vector<double> values;
      try {
        values = units::parse(text, p.dimension, p.components);
      } catch (const std::invalid_argument& err) {
        return err.what() + std::string(p.grid_multiple ? " (or '<number> dx')" : "");
      }
      for (double v : values) {
        if (!p.range.contains(v)) {
          return "value " + quoted(text) + " = " + units::format(v, p.dimension) +
                 " is out of range " + p.range.describe(p.dimension);
        }
      }
      return "";
    }
    case Kind::Real:
    case Kind::Integer: {
      const double v = e.isType<int>() ? Teuchos::getValue<int>(e) : Teuchos::getValue<double>(e);
      if (!std::isfinite(v)) return "must be a finite number";
      if (!p.range.contains(v)) {
        os << "value " << v << " is out of range " << p.range.describe(units::kDimensionless);
        return os.str();
      }
      return "";
    }
    case Kind::Choice: {
      const auto& v = Teuchos::getValue<std::string>(e);
      for (const auto& c : p.choices) {
        if (c == v) return "";
      }
      const auto near = near_names(v, p.choices);
      return quoted(v) + " is not a valid choice" +
             (near.empty() ? "" : "; did you mean '" + near.front() + "'?") +
             " Valid: " + join(p.choices);
    }
    default:
      return "";
  }
}

}  // namespace

bool parse_grid_multiple(const std::string& text, double& multiple) {
  std::istringstream in(text);
  std::string unit, rest;
  if (!(in >> multiple >> unit) || unit != "dx" || (in >> rest)) return false;
  return true;
}

std::vector<Issue> validate(Teuchos::ParameterList& list, const Schema& base,
                            const std::string& path) {
  std::vector<Issue> issues;

  // A variant adds the chosen option's parameters to the base ones.
  std::vector<const Parameter*> params;
  std::vector<std::pair<std::string, SchemaPtr>> sublists = base.sublists();
  for (const auto& p : base.parameters()) params.push_back(&p);
  if (const Parameter* key = base.variant_key()) {
    std::string chosen = key->default_value;
    if (list.isParameter(key->name) && list.isType<std::string>(key->name)) {
      chosen = list.get<std::string>(key->name);
    }
    auto it = base.variant_options().find(chosen);
    if (it != base.variant_options().end()) {
      for (const auto& p : it->second->parameters()) params.push_back(&p);
      for (const auto& s : it->second->sublists()) sublists.push_back(s);
    }
  }

  std::vector<std::string> valid_names;
  for (const auto* p : params) valid_names.push_back(p->name);
  for (const auto& s : sublists) valid_names.push_back(s.first);

  for (auto it = list.begin(); it != list.end(); ++it) {
    const std::string& name = list.name(it);
    const Teuchos::ParameterEntry& entry = list.entry(it);
    const std::string where = child_path(path, name);
    if (entry.isList()) {
      bool known = false;
      for (const auto& [sub_name, sub_schema] : sublists) {
        if (sub_name == name) {
          auto more = validate(list.sublist(name), *sub_schema, where);
          issues.insert(issues.end(), more.begin(), more.end());
          known = true;
        }
      }
      if (!known && base.entries_schema()) {
        auto more = validate(list.sublist(name), *base.entries_schema(), where);
        issues.insert(issues.end(), more.begin(), more.end());
        known = true;
      }
      if (!known) {
        const auto near = near_names(name, valid_names);
        issues.push_back(
            {where, "unknown sublist" +
                        (near.empty() ? "." : "; did you mean '" + near.front() + "'?") +
                        (valid_names.empty() ? " This list takes no sublists."
                                             : " Valid here: " + join(valid_names))});
      }
      continue;
    }
    const Parameter* spec = nullptr;
    for (const auto* p : params) {
      if (p->name == name) spec = p;
    }
    if (!spec) {
      const auto near = near_names(name, valid_names);
      std::string message = "unknown parameter";
      message += near.empty() ? "." : "; did you mean '" + near.front() + "'?";
      message += valid_names.empty() ? " This list takes no parameters."
                                     : " Valid here: " + join(valid_names);
      if (base.entries_schema()) {
        message += " (each " + base.entries_what() + " is a sublist)";
      }
      issues.push_back({where, message});
      continue;
    }
    if (const std::string problem = check_value(entry, *spec); !problem.empty()) {
      issues.push_back({where, problem});
    }
  }

  for (const auto* p : params) {
    if (list.isParameter(p->name)) continue;
    if (p->required) {
      issues.push_back({child_path(path, p->name),
                        "missing required parameter (" + p->type_name() + "): " + p->doc});
    } else if (p->has_default) {
      write_default(list, *p);
    }
  }
  for (const auto& [name, schema] : sublists) {
    if (list.isSublist(name) || base.is_optional_sublist(name)) continue;
    auto more = validate(list.sublist(name), *schema, child_path(path, name));
    issues.insert(issues.end(), more.begin(), more.end());
  }
  return issues;
}

}  // namespace pdimpact::input
