#pragma once
// What Teuchos' XML reader lets through silently, refused before it converts the deck: an int
// written "ten" (it becomes 0), "10abc" (10) or "1e1" (1) or out of range, a double "0.01xyz"
// (0.01) or "abc" (0), a bool "maybe", a parameter or sublist given twice (the last one wins),
// a Parameter without a name, type or value, a type other than int, double, string and bool,
// elements other than Parameter and ParameterList, and lists nested deeper than any deck needs.
#include <string>

namespace pdimpact::input {

/// Throws InputError naming `file` and each offending entry's path, listing every problem.
void check_deck_xml(const std::string& xml, const std::string& file);

/// Why `value` is not a valid parameter value of the XML `type` (string, double, int, bool),
/// by the rules above; "" when it is.
std::string parameter_value_problem(const std::string& type, const std::string& value);

/// Reads the deck file `path` into `text`; false, with the reason in `why` ("is a directory,
/// not a deck file"), for what is not a regular file (a directory, a device such as /dev/zero),
/// an empty file or one over 16 MiB (no deck comes near).
bool read_deck_text(const std::string& path, std::string& text, std::string& why);

}  // namespace pdimpact::input
