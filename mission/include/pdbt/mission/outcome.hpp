#pragma once
// The verdict of one step of a mission's verification, or of the whole mission. Steps combine
// by the worst outcome: violated > unknown > holds. Callers map it to their exit codes.
namespace pdbt::mission {

enum class Outcome { Holds, Unknown, Violated };

/// The worse of the two.
Outcome worst(Outcome a, Outcome b);
/// "holds", "unknown" or "violated".
const char* to_string(Outcome outcome);

}  // namespace pdbt::mission
