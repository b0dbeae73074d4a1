#include "pdimpact/input/deck.hpp"

#include <Teuchos_XMLParameterListCoreHelpers.hpp>
#include <algorithm>
#include <climits>
#include <cstdlib>

#include "pdimpact/core/error.hpp"
#include "pdimpact/input/validate.hpp"
#include "pdimpact/input/xml_check.hpp"

namespace pdimpact::input {

bool Section::has(const std::string& name) const {
  return list_->isParameter(name);
}
bool Section::has_sublist(const std::string& name) const {
  return list_->isSublist(name);
}

std::string Section::path_of(const std::string& name) const {
  return path_.empty() ? name : path_ + "/" + name;
}

void Section::fail(const std::string& name, const std::string& message) const {
  throw InputError(file_, path_of(name), message);
}

int Section::resolve(const std::string& name, const std::vector<std::string>& defined,
                     const std::string& what) const {
  const std::string value = text(name);
  for (std::size_t k = 0; k < defined.size(); ++k) {
    if (defined[k] == value) return static_cast<int>(k);
  }
  std::string list;
  for (const auto& d : defined) list += (list.empty() ? "'" : ", '") + d + "'";
  const auto near = near_names(value, defined);
  fail(name, "no " + what + " named '" + value + "'" +
                 (near.empty() ? "" : "; did you mean '" + near.front() + "'?") +
                 " Defined: " + (list.empty() ? "none" : list));
}

double Section::quantity(const std::string& name, units::Dimension d) const {
  return vector(name, d, 1).front();
}

std::vector<double> Section::vector(const std::string& name, units::Dimension d, int n) const {
  if (!has(name)) fail(name, "missing parameter");
  try {
    return units::parse(list_->get<std::string>(name), d, n);
  } catch (const std::exception& e) {
    fail(name, e.what());
  }
}

std::array<double, 3> Section::vector3(const std::string& name, units::Dimension d) const {
  const auto v = vector(name, d, 3);
  return {v[0], v[1], v[2]};
}

double Section::length_or_grid_multiple(const std::string& name, double grid_spacing) const {
  double multiple = 0;
  if (parse_grid_multiple(text(name), multiple)) return multiple * grid_spacing;
  return quantity(name, units::kLength);
}

double Section::real(const std::string& name) const {
  if (list_->isType<int>(name)) return list_->get<int>(name);
  return list_->get<double>(name);
}

int Section::integer(const std::string& name) const {
  return list_->get<int>(name);
}
bool Section::boolean(const std::string& name) const {
  return list_->get<bool>(name);
}
std::string Section::text(const std::string& name) const {
  if (!has(name)) fail(name, "missing parameter");
  return list_->get<std::string>(name);
}

Section Section::sublist(const std::string& name) const {
  if (!list_->isSublist(name)) fail(name, "missing sublist");
  return Section(list_->sublist(name), path_of(name), file_);
}

std::vector<std::string> Section::sublist_names() const {
  std::vector<std::string> names;
  for (auto it = list_->begin(); it != list_->end(); ++it) {
    if (list_->entry(it).isList()) names.push_back(list_->name(it));
  }
  return names;
}

Deck Deck::load(const std::string& file, const Schema& schema) {
  std::string text, why;
  if (!read_deck_text(file, text, why)) throw InputError(file, "", "the deck file " + why);
  return parse(text, file, schema);
}

Deck Deck::parse(const std::string& xml, const std::string& name, const Schema& schema) {
  check_deck_xml(xml, name);
  return validated(Teuchos::getParametersFromXmlString(xml), name, schema);
}

namespace {

std::string directory_of(const std::string& file) {
  const auto slash = file.rfind('/');
  return slash == std::string::npos ? "." : file.substr(0, slash);
}

/// Sublists with a "File" parameter take the parameters of that XML file (relative to the file
/// that names it) that they do not set themselves; an included file may include others, but not
/// itself (`chain`: the files being included, outermost first). Whether "File" is allowed in a
/// sublist is the schema's business; this only merges.
void merge_included_files(Teuchos::ParameterList& list, const std::string& deck,
                          const std::string& including, const std::string& path,
                          std::vector<std::string>& chain) {
  std::vector<std::string> merged;  // sublists taken from an included file: already expanded
  if (list.isType<std::string>("File") && !list.get<std::string>("File").empty()) {
    const std::string name = list.get<std::string>("File");
    const std::string where = (path.empty() ? "" : path + "/") + "File";
    const std::string full = name[0] == '/' ? name : directory_of(including) + "/" + name;
    std::string text, why;
    if (!read_deck_text(full, text, why)) throw InputError(deck, where, "'" + full + "' " + why);
    char resolved[PATH_MAX];
    const std::string id = realpath(full.c_str(), resolved) ? resolved : full;
    if (std::find(chain.begin(), chain.end(), id) != chain.end()) {
      std::string cycle;
      for (const auto& f : chain) cycle += f + " -> ";
      throw InputError(deck, where, "'" + full + "' includes itself: " + cycle + id);
    }
    check_deck_xml(text, full);
    const auto included = Teuchos::getParametersFromXmlString(text);
    chain.push_back(id);
    // The included file's own includes, relative to it, before its entries are merged.
    merge_included_files(*included, deck, full, path, chain);
    chain.pop_back();
    for (auto it = included->begin(); it != included->end(); ++it) {
      if (list.isParameter(included->name(it))) continue;
      list.setEntry(included->name(it), included->entry(it));
      merged.push_back(included->name(it));
    }
  }
  for (auto it = list.begin(); it != list.end(); ++it) {
    const std::string name = list.name(it);
    if (list.entry(it).isList() && std::find(merged.begin(), merged.end(), name) == merged.end()) {
      merge_included_files(list.sublist(name), deck, including,
                           path.empty() ? name : path + "/" + name, chain);
    }
  }
}

}  // namespace

Deck Deck::validated(Teuchos::RCP<Teuchos::ParameterList> list, const std::string& file,
                     const Schema& schema) {
  char resolved[PATH_MAX];
  std::vector<std::string> chain{realpath(file.c_str(), resolved) ? resolved : file};
  merge_included_files(*list, file, file, "", chain);
  const auto issues = validate(*list, schema);
  if (!issues.empty()) {
    std::string message;
    for (const auto& issue : issues) {
      message += (message.empty() ? "" : "\n") + file + ": " + issue.path + ": " + issue.message;
    }
    if (issues.size() > 1)
      message += "\n" + std::to_string(issues.size()) + " problems in the deck";
    throw InputError(message);
  }
  return Deck(list, file);
}

template <class T>
Deck Deck::with(const std::string& path, const T& value, const Schema& schema) const {
  auto copy = Teuchos::rcp(new Teuchos::ParameterList(*list_));
  Teuchos::ParameterList* list = copy.get();
  std::string rest = path;
  for (auto slash = rest.find('/'); slash != std::string::npos; slash = rest.find('/')) {
    list = &list->sublist(rest.substr(0, slash));
    rest = rest.substr(slash + 1);
  }
  list->set(rest, value);
  return validated(copy, file_, schema);
}

Deck Deck::with_value(const std::string& path, const std::string& value,
                      const Schema& schema) const {
  return with(path, value, schema);
}

Deck Deck::with_integer(const std::string& path, int value, const Schema& schema) const {
  return with(path, value, schema);
}

Deck Deck::with_override(const std::string& path, const std::string& value,
                         const Schema& schema) const {
  const std::string where = path + " (from --set)";
  auto copy = Teuchos::rcp(new Teuchos::ParameterList(*list_));
  Teuchos::ParameterList* list = copy.get();
  std::string rest = path;
  const Schema* level = &schema;  // the schema of `list`, while the path follows one
  for (auto slash = rest.find('/'); slash != std::string::npos; slash = rest.find('/')) {
    const std::string name = rest.substr(0, slash);
    if (list->isParameter(name) && !list->isSublist(name)) {
      throw InputError(file_, where, "'" + name + "' is a parameter, not a sublist");
    }
    const Schema* next = nullptr;
    if (level && level->entries_schema()) {
      // A named entry (a material, a region, ...): a new one from --set is a misspelling far
      // more often than a wish, and could not be complete anyway.
      if (!list->isSublist(name)) {
        std::vector<std::string> names;
        for (auto it = list->begin(); it != list->end(); ++it) {
          if (list->isSublist(list->name(it))) names.push_back(list->name(it));
        }
        std::string message = "the deck has no " + level->entries_what() + " '" + name + "'";
        const auto near = near_names(name, names);
        if (!near.empty()) message += "; did you mean '" + near.front() + "'?";
        if (near.empty() && !names.empty()) {
          message += " (it has:";
          for (const auto& n : names) message += " '" + n + "'";
          message += ")";
        }
        throw InputError(file_, where, message + "; --set changes what the deck defines");
      }
      next = level->entries_schema().get();
    } else if (level) {
      for (const auto& [sub, sub_schema] : level->sublists()) {
        if (sub == name) next = sub_schema.get();
      }
    }
    level = next;
    list = &list->sublist(name);  // a new optional sublist is checked against the schema below
    rest = rest.substr(slash + 1);
  }
  if (rest.empty() || list->isSublist(rest)) {
    throw InputError(file_, where, "give the path of a parameter, e.g. Impactor/Velocity");
  }
  std::string type = "string";
  if (list->isType<int>(rest)) {
    type = "int";
  } else if (list->isType<double>(rest)) {
    type = "double";
  } else if (list->isType<bool>(rest)) {
    type = "bool";
  } else if (!list->isParameter(rest)) {
    for (const char* t : {"bool", "int", "double"}) {
      if (parameter_value_problem(t, value).empty()) {
        type = t;
        break;
      }
    }
  }
  const std::string why = parameter_value_problem(type, value);
  if (!why.empty()) throw InputError(file_, where, why);
  if (type == "int") {
    list->set(rest, std::stoi(value));
  } else if (type == "double") {
    list->set(rest, std::stod(value));
  } else if (type == "bool") {
    list->set(rest, value == "true");
  } else {
    list->set(rest, value);
  }
  return validated(copy, file_, schema);
}

std::string Deck::to_xml() const {
  std::ostringstream os;
  Teuchos::writeParameterListToXmlOStream(*list_, os);
  return os.str();
}

}  // namespace pdimpact::input
