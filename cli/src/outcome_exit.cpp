#include "outcome_exit.hpp"

namespace pdbt::cli {

ExitCode exit_code_of(mission::Outcome outcome) {
  switch (outcome) {
    case mission::Outcome::Holds:
      return kExitOk;
    case mission::Outcome::Violated:
      return kExitFindings;
    case mission::Outcome::Unknown:
      return kExitUnknown;
  }
  return kExitInternal;
}

}  // namespace pdbt::cli
