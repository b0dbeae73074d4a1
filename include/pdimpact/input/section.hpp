#pragma once
// Typed, path-aware read access to one sublist of a validated deck (input/deck.hpp). Teuchos
// stays behind this class: headers that read deck sections include this one, not Teuchos.
#include <array>
#include <string>
#include <vector>

#include "pdimpact/core/units.hpp"

namespace Teuchos {
class ParameterList;
}

namespace pdimpact::input {

/// Read access to one validated sublist. Every accessor knows the parameter's path, so the
/// semantic checks components make after validation name it too.
class Section {
 public:
  Section(const Teuchos::ParameterList& list, std::string path, std::string file)
      : list_(&list), path_(std::move(path)), file_(std::move(file)) {}

  bool has(const std::string& name) const;
  bool has_sublist(const std::string& name) const;
  double quantity(const std::string& name, units::Dimension d) const;
  std::vector<double> vector(const std::string& name, units::Dimension d, int n) const;
  std::array<double, 3> vector3(const std::string& name, units::Dimension d) const;
  /// A length written either with a unit or as "<number> dx" (times `grid_spacing`).
  double length_or_grid_multiple(const std::string& name, double grid_spacing) const;
  double real(const std::string& name) const;
  int integer(const std::string& name) const;
  bool boolean(const std::string& name) const;
  std::string text(const std::string& name) const;

  Section sublist(const std::string& name) const;
  /// Names of the sublists, in deck order (materials, regions, ...).
  std::vector<std::string> sublist_names() const;

  /// The section's own name: the last component of its path ("steel" of "Materials/steel").
  std::string name() const { return path_.substr(path_.rfind('/') + 1); }
  /// Index of the text parameter `name`'s value in `defined`; otherwise fails, naming the near
  /// and the defined names. `what` names an entry in the message ("material", "node set").
  int resolve(const std::string& name, const std::vector<std::string>& defined,
              const std::string& what) const;

  std::string path_of(const std::string& name) const;
  const std::string& path() const { return path_; }
  const std::string& file() const { return file_; }
  /// Throws an InputError for parameter `name` of this section.
  [[noreturn]] void fail(const std::string& name, const std::string& message) const;

 private:
  const Teuchos::ParameterList* list_;
  std::string path_;
  std::string file_;
};

}  // namespace pdimpact::input
