#pragma once
// The defaulted deck for people (`pdimpact check`): one parameter a line, aligned, sublists
// indented, doubles in their shortest form, and the values the deck did not set marked as
// defaults (validate.cpp writes them with Teuchos' isDefault flag).
#include <Teuchos_ParameterList.hpp>
#include <string>

namespace pdimpact::input {

std::string deck_report(const Teuchos::ParameterList& deck);

}  // namespace pdimpact::input
