#pragma once
// What tells one environment valuation from another for the explicit engine (mc_model.cpp,
// mc_pass.cpp): the atoms observed directly, the policy statuses, the values of the properties'
// atom-only sub-formulas (property_observables.hpp) and whether there is a conflict. Valuations
// with equal signatures give identical transitions; a set of signatures keeps one of each.
#include <cstddef>
#include <cstdint>

namespace pdbt::mc::detail {

struct ValuationSignature {
  std::uint64_t atoms = 0, statuses = 0, observed = 0;
  bool conflict = false;
  bool operator==(const ValuationSignature&) const = default;
};

struct ValuationSignatureHash {
  std::size_t operator()(const ValuationSignature& s) const {
    std::uint64_t h = s.atoms * 0x9e3779b97f4a7c15ull;
    h = (h ^ (h >> 31) ^ s.statuses) * 0xbf58476d1ce4e5b9ull;
    h = (h ^ (h >> 29) ^ s.observed) * 0x94d049bb133111ebull;
    return static_cast<std::size_t>(h ^ (h >> 32) ^ static_cast<std::uint64_t>(s.conflict));
  }
};

}  // namespace pdbt::mc::detail
