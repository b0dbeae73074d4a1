#pragma once
// A fingerprint of what a deck makes physically: every value of the fully defaulted deck (its
// included files merged) except the title, the output settings, the V50 series' settings, the
// memory limit and the run's length and stopping rules, which a restart may change. A checkpoint
// stores it, so that a restart from another deck's checkpoint is refused even when node and bond
// counts and the time step happen to match (a tenfold fracture energy changes none of them).
#include <Teuchos_ParameterList.hpp>
#include <cstdint>

namespace pdimpact::input {

/// 53 bits of a 64-bit FNV-1a hash, so that it is exact as a double (an HDF5 attribute).
std::uint64_t deck_fingerprint(const Teuchos::ParameterList& deck);

}  // namespace pdimpact::input
