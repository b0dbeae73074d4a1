#include "pdimpact/input/xml_check.hpp"

#include <sys/stat.h>

#include <Teuchos_StringInputSource.hpp>
#include <Teuchos_XMLObject.hpp>
#include <cerrno>
#include <climits>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <set>
#include <vector>

#include "pdimpact/core/error.hpp"

namespace pdimpact::input {

namespace {

constexpr int kDeepestList = 32;                 // decks use 4 levels
constexpr std::size_t kLargestDeck = 16u << 20;  // bytes
constexpr std::size_t kLongestShownValue = 60;   // characters of a value in messages

std::string quoted(const std::string& value) {
  if (value.size() <= kLongestShownValue) return "'" + value + "'";
  return "'" + value.substr(0, kLongestShownValue) + "...' (" + std::to_string(value.size()) +
         " characters)";
}

bool whole_number(const std::string& v) {
  std::size_t k = (!v.empty() && (v[0] == '+' || v[0] == '-')) ? 1 : 0;
  if (k == v.size()) return false;
  for (; k < v.size(); ++k) {
    if (v[k] < '0' || v[k] > '9') return false;
  }
  return true;
}

}  // namespace

std::string parameter_value_problem(const std::string& type, const std::string& value) {
  if (type == "string") return "";
  if (type == "int") {
    if (!whole_number(value)) return "int value " + quoted(value) + " is not a whole number";
    errno = 0;
    const long long n = std::strtoll(value.c_str(), nullptr, 10);
    if (errno == ERANGE || n < INT_MIN || n > INT_MAX) {
      return "int value " + quoted(value) + " is out of the int range";
    }
    return "";
  }
  if (type == "double") {
    char* end = nullptr;
    errno = 0;
    const double d = std::strtod(value.c_str(), &end);
    if (value.empty() || *end != '\0' || value.find_first_of(" \t\n") != std::string::npos) {
      return "double value " + quoted(value) + " is not a number";
    }
    if (errno == ERANGE || !std::isfinite(d)) {
      return "double value " + quoted(value) + " is not a finite double";
    }
    return "";
  }
  if (type == "bool") {
    if (value == "true" || value == "false") return "";
    return "bool value " + quoted(value) + " is neither true nor false";
  }
  return "unknown type " + quoted(type) + " (use string, double, int or bool)";
}

namespace {

struct Checker {
  std::vector<std::string> problems;

  void list(const Teuchos::XMLObject& xml, const std::string& path, int depth) {
    if (depth > kDeepestList) {
      problems.push_back(path + ": lists nested more than " + std::to_string(kDeepestList) +
                         " deep; no deck needs that");
      return;
    }
    std::set<std::string> names;
    for (int c = 0; c < xml.numChildren(); ++c) {
      const Teuchos::XMLObject& child = xml.getChild(c);
      const std::string& tag = child.getTag();
      if (tag != "Parameter" && tag != "ParameterList") {
        if (depth == 0 && (tag == "Validators" || tag == "Dependencies")) continue;
        problems.push_back((path.empty() ? "the root list" : path) + ": element <" + tag +
                           "> is neither a Parameter nor a ParameterList");
        continue;
      }
      if (!child.hasAttribute("name") || child.getAttribute("name").empty()) {
        problems.push_back((path.empty() ? "the root list" : path) + ": a <" + tag +
                           "> without a name attribute");
        continue;
      }
      const std::string& name = child.getAttribute("name");
      const std::string where = path.empty() ? name : path + "/" + name;
      if (!names.insert(name).second) {
        problems.push_back(where + ": given twice in the same list (keep one)");
      }
      if (tag == "ParameterList") {
        list(child, where, depth + 1);
        continue;
      }
      if (!child.hasAttribute("type")) {
        problems.push_back(where +
                           ": a Parameter without a type attribute (string, double, "
                           "int or bool)");
        continue;
      }
      if (!child.hasAttribute("value")) {
        problems.push_back(where + ": a Parameter without a value attribute");
        continue;
      }
      const std::string why =
          parameter_value_problem(child.getAttribute("type"), child.getAttribute("value"));
      if (!why.empty()) problems.push_back(where + ": " + why);
    }
  }
};

}  // namespace

void check_deck_xml(const std::string& xml, const std::string& file) {
  Teuchos::XMLObject root;
  try {
    root = Teuchos::StringInputSource(xml).getObject();
  } catch (const std::exception& e) {
    // The parser's own line, without Teuchos' throw diagnostics around it.
    std::string what = e.what();
    if (auto pos = what.find("XML parse error"); pos != std::string::npos) what = what.substr(pos);
    if (auto end = what.find('\n'); end != std::string::npos) what = what.substr(0, end);
    throw InputError(file, "", "malformed XML deck: " + what);
  }
  if (root.isEmpty()) throw InputError(file, "", "the file holds no XML element: not a deck");
  if (root.getTag() != "ParameterList") {
    throw InputError(file, "",
                     "the root element is <" + root.getTag() + ">; a deck is one <ParameterList>");
  }
  Checker checker;
  checker.list(root, "", 0);
  if (checker.problems.empty()) return;
  std::string message;
  for (const auto& p : checker.problems) message += (message.empty() ? "" : "\n") + file + ": " + p;
  if (checker.problems.size() > 1) {
    message += "\n" + std::to_string(checker.problems.size()) + " problems in the deck";
  }
  throw InputError(message);
}

bool read_deck_text(const std::string& path, std::string& text, std::string& why) {
  struct stat info {};
  if (stat(path.c_str(), &info) != 0) {
    why = "cannot be opened (no such file?)";
  } else if (S_ISDIR(info.st_mode)) {
    why = "is a directory, not a deck file";
  } else if (!S_ISREG(info.st_mode)) {
    why = "is not a regular file (a device or a pipe?), so not a deck";
  } else if (static_cast<std::size_t>(info.st_size) > kLargestDeck) {
    why = "is " + std::to_string(info.st_size >> 20) +
          " MiB; a deck is XML of a few kB (at most 16 MiB are read)";
  } else {
    std::ifstream in(path, std::ios::binary);
    text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    const bool utf16 = text.size() >= 2 && ((text[0] == '\xff' && text[1] == '\xfe') ||
                                            (text[0] == '\xfe' && text[1] == '\xff'));
    if (text.rfind("\xef\xbb\xbf", 0) == 0) text.erase(0, 3);  // a UTF-8 byte-order mark
    if (!in && !in.eof()) {
      why = "cannot be read";
    } else if (utf16) {
      why = "is UTF-16 text; save it as UTF-8 (or ASCII)";
    } else if (text.find_first_not_of(" \t\r\n") == std::string::npos) {
      why = "is empty, so not a deck";
    } else {
      return true;
    }
  }
  return false;
}

}  // namespace pdimpact::input
