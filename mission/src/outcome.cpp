#include "pdbt/mission/outcome.hpp"

namespace pdbt::mission {

Outcome worst(Outcome a, Outcome b) {
  auto rank = [](Outcome o) { return o == Outcome::Holds ? 0 : o == Outcome::Unknown ? 1 : 2; };
  return rank(a) >= rank(b) ? a : b;
}

const char* to_string(Outcome outcome) {
  switch (outcome) {
    case Outcome::Holds:
      return "holds";
    case Outcome::Unknown:
      return "unknown";
    case Outcome::Violated:
      return "violated";
  }
  return "unknown";
}

}  // namespace pdbt::mission
