#pragma once
// Errors a user can act on. The CLI prints what() and exits non-zero; nothing else catches them.
#include <stdexcept>
#include <string>

namespace pdimpact {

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
