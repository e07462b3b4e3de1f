#pragma once
// The codes of the diagnostics the sim layer produces (logic::Diagnostic::code), "area/kebab-case".
// A code never changes once published. docs/diagnostics.md lists every code; a test keeps the
// two in step.

namespace pdbt::sim::codes {

// World files (world_loader.hpp).
inline constexpr char kWorldFormat[] = "world/format";
inline constexpr char kWorldGeometry[] = "world/geometry";
inline constexpr char kWorldDuplicateName[] = "world/duplicate-name";
inline constexpr char kWorldUnknownName[] = "world/unknown-name";
inline constexpr char kWorldOntology[] = "world/ontology";
inline constexpr char kWorldInvalidValue[] = "world/invalid-value";

// The "simulation" section of a mission (sim_mission.hpp).
inline constexpr char kSimNoWorld[] = "sim/no-world";
inline constexpr char kSimUnknownName[] = "sim/unknown-name";
inline constexpr char kSimInvalidValue[] = "sim/invalid-value";
inline constexpr char kSimNoNumericFacts[] = "sim/no-numeric-facts";

// Campaign files and shards (campaign.hpp).
inline constexpr char kCampaignFormat[] = "campaign/format";
inline constexpr char kCampaignMerge[] = "campaign/merge";

// Replaying a trace in the simulation (replay.hpp): the trace does not fit the mission.
inline constexpr char kTraceMismatch[] = "trace/mismatch";

}  // namespace pdbt::sim::codes
