#include "pdbt/bt/dynamics.hpp"

namespace pdbt::bt {

std::optional<bool> forced_value(Dynamics d, bool first, bool previous) {
  switch (d) {
    case Dynamics::Free:
    case Dynamics::Operator:
      return std::nullopt;
    case Dynamics::Sticky:
      if (!first && previous) return true;
      return std::nullopt;
    case Dynamics::Fixed:
      if (first) return std::nullopt;
      return previous;
    case Dynamics::Never:
      return first ? false : previous;
  }
  return std::nullopt;
}

bool allows(Dynamics d, bool first, bool previous, bool next) {
  std::optional<bool> forced = forced_value(d, first, previous);
  return !forced || *forced == next;
}

bool keeps_value(Dynamics d) {
  switch (d) {
    case Dynamics::Free:
    case Dynamics::Operator:
      return false;
    case Dynamics::Sticky:
    case Dynamics::Fixed:
    case Dynamics::Never:
      return true;
  }
  return false;
}

}  // namespace pdbt::bt
