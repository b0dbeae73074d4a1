#include "pdimpact/input/deck_report.hpp"

#include <algorithm>
#include <cstdlib>
#include <sstream>

namespace pdimpact::input {
namespace {

constexpr std::size_t kLongestValue = 100;  // longer values are cut, with their length

/// The shortest decimal form that reads back as the same double.
std::string shortest(double v) {
  for (int digits = 6; digits < 17; ++digits) {
    std::ostringstream os;
    os.precision(digits);
    os << v;
    if (std::strtod(os.str().c_str(), nullptr) == v) return os.str();
  }
  std::ostringstream os;
  os.precision(17);
  os << v;
  return os.str();
}

std::string value_text(const Teuchos::ParameterEntry& e) {
  if (e.isType<double>()) return shortest(Teuchos::getValue<double>(e));
  if (e.isType<int>()) return std::to_string(Teuchos::getValue<int>(e));
  if (e.isType<bool>()) return Teuchos::getValue<bool>(e) ? "true" : "false";
  std::string text = e.isType<std::string>() ? Teuchos::getValue<std::string>(e)
                                             : std::string("(") + e.getAny().typeName() + ")";
  if (text.empty()) return "\"\"";
  if (text.size() > kLongestValue) {
    text = text.substr(0, kLongestValue) + "... (" + std::to_string(text.size()) + " characters)";
  }
  return text;
}

void write_list(const Teuchos::ParameterList& list, int depth, std::ostream& os) {
  std::size_t width = 0;
  for (auto it = list.begin(); it != list.end(); ++it) {
    if (!list.entry(it).isList()) width = std::max(width, list.name(it).size());
  }
  const std::string indent(2 * depth, ' ');
  for (auto it = list.begin(); it != list.end(); ++it) {  // parameters first, then sublists
    const Teuchos::ParameterEntry& e = list.entry(it);
    if (e.isList()) continue;
    const std::string& name = list.name(it);
    os << (e.isDefault() ? "* " : "  ") << indent << name
       << std::string(width - name.size() + 2, ' ') << value_text(e) << "\n";
  }
  for (auto it = list.begin(); it != list.end(); ++it) {
    if (!list.entry(it).isList()) continue;
    os << "  " << indent << list.name(it) << "\n";
    write_list(Teuchos::getValue<Teuchos::ParameterList>(list.entry(it)), depth + 1, os);
  }
}

}  // namespace

std::string deck_report(const Teuchos::ParameterList& deck) {
  std::ostringstream os;
  write_list(deck, 0, os);
  return os.str();
}

}  // namespace pdimpact::input
