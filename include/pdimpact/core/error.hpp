#pragma once
// Errors a user can act on. The CLI prints what() and exits non-zero; nothing else catches them.
#include <stdexcept>
#include <string>

namespace pdimpact {

/// `text` in quotes for a message, cut to its first 60 characters when longer (a message should
/// not echo a megabyte value).
inline std::string quoted(const std::string& text) {
  constexpr std::size_t kShown = 60;
  if (text.size() <= kShown) return "'" + text + "'";
  return "'" + text.substr(0, kShown) + "...' (" + std::to_string(text.size()) + " characters)";
}

/// A problem with the input deck: names the file, the parameter's path in the deck and what was
/// expected.
class InputError : public std::runtime_error {
 public:
  InputError(const std::string& file, const std::string& path, const std::string& message)
      : std::runtime_error(format(file, path, message)) {}
  explicit InputError(const std::string& message) : std::runtime_error(message) {}

 private:
  static std::string format(const std::string& file, const std::string& path,
                            const std::string& message) {
    std::string where = file;
    if (!path.empty()) where += (where.empty() ? "" : ": ") + path;
    return where + ": " + message;
  }
};

/// A run that cannot go on (unstable time step, I/O failure, ...).
class RunError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace pdimpact
