#pragma once
// The status a behavior-tree node returns from a tick (BT.CPP v4's NodeStatus).
#include <cstdint>
#include <optional>
#include <string_view>

namespace pdbt::bt {

enum class Status : std::uint8_t {
  Idle = 0,     // not ticked yet, or reset by its parent / a halt; never returned by a tick
  Running = 1,  // the node has not finished; it will be ticked again
  Success = 2,
  Failure = 3,
  Skipped = 4,  // a pre-condition (_skipIf, _while) skipped the node; it keeps its IDLE state
};

/// "IDLE", "RUNNING", "SUCCESS", "FAILURE", "SKIPPED" (BT.CPP's spelling).
const char* to_string(Status status);
/// Parses the spelling above (case-sensitive, as BT.CPP's convertFromString).
std::optional<Status> parse_status(std::string_view text);

inline bool is_completed(Status s) {
  return s == Status::Success || s == Status::Failure;
}
inline bool is_active(Status s) {
  return s != Status::Idle && s != Status::Skipped;
}

/// A set of statuses as a bit mask, bit (1 << status).
using StatusMask = std::uint8_t;
constexpr StatusMask mask_of(Status s) {
  return StatusMask(1u << static_cast<unsigned>(s));
}
constexpr StatusMask kAnyOutcome =
    mask_of(Status::Running) | mask_of(Status::Success) | mask_of(Status::Failure);
constexpr StatusMask kConditionOutcomes = mask_of(Status::Success) | mask_of(Status::Failure);
inline bool contains(StatusMask mask, Status s) {
  return (mask & mask_of(s)) != 0;
}

}  // namespace pdbt::bt
