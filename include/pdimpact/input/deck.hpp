#pragma once
// A validated input deck; its sections are read through input/section.hpp.
#include <Teuchos_ParameterList.hpp>
#include <Teuchos_RCP.hpp>
#include <string>

#include "pdimpact/input/schema.hpp"
#include "pdimpact/input/section.hpp"

namespace pdimpact::input {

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
