#pragma once
// A validated input deck and typed, path-aware access to its sections.
#include <Teuchos_ParameterList.hpp>
#include <Teuchos_RCP.hpp>
#include <array>
#include <string>
#include <vector>

#include "pdimpact/core/units.hpp"
#include "pdimpact/input/schema.hpp"

namespace pdimpact::input {

/// Read access to one validated sublist. Every accessor knows the parameter's path, so the
/// semantic checks components make after validation name it too.
class Section {
 public:
  Section(const Teuchos::ParameterList& list, std::string path, std::string file)
      : list_(&list), path_(std::move(path)), file_(std::move(file)) {}

  bool has(const std::string& name) const { return list_->isParameter(name); }
  bool has_sublist(const std::string& name) const { return list_->isSublist(name); }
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

class Deck {
 public:
  /// Reads and validates an XML deck. Throws InputError listing every problem found.
  static Deck load(const std::string& file, const Schema& schema);
  /// The same from XML text; `name` stands for the file in messages.
  static Deck parse(const std::string& xml, const std::string& name, const Schema& schema);

  Section root() const { return Section(*list_, "", file_); }
  const Teuchos::ParameterList& list() const { return *list_; }
  const std::string& file() const { return file_; }
  /// The fully defaulted deck as XML.
  std::string to_xml() const;
  /// A copy with the string parameter at `path` ("Impactor/Velocity") set to `value`,
  /// validated again.
  Deck with_value(const std::string& path, const std::string& value, const Schema& schema) const;
  /// The same for an int parameter.
  Deck with_integer(const std::string& path, int value, const Schema& schema) const;
  /// A copy with the parameter at `path` set from the text `value` (`pdimpact --set`): of the
  /// type the deck gives it (every defaulted parameter is in a validated deck), else bool,
  /// int, double or string as the text reads; checked like the deck's own values.
  Deck with_override(const std::string& path, const std::string& value, const Schema& schema) const;

 private:
  Deck(Teuchos::RCP<Teuchos::ParameterList> list, std::string file)
      : list_(std::move(list)), file_(std::move(file)) {}
  template <class T>
  Deck with(const std::string& path, const T& value, const Schema& schema) const;
  static Deck validated(Teuchos::RCP<Teuchos::ParameterList> list, const std::string& file,
                        const Schema& schema);
  Teuchos::RCP<Teuchos::ParameterList> list_;
  std::string file_;
};

}  // namespace pdimpact::input
