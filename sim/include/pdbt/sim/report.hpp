#pragma once
// What a run produces for people and tools: the summary (text and JSON), the trace in the
// shared bt/ format with the robot's positions, and an SVG drawing of each floor.
#include <string>

#include <nlohmann/json.hpp>

#include "pdbt/sim/simulation.hpp"

namespace pdbt::sim {

/// { "ending", "ticks", "time_s", "distance_m", "distance_while_forbidden_m", "violated",
///   "properties": [ { "name", "description", "verdict", "tick", "time_s", "floor", "x_m",
///   "y_m", "cause" } ], "objects": [...], "deviations": [...] }
nlohmann::json summary_json(const SimResult& result, const WorldDef& world, std::uint64_t seed);

/// The run in words: ending, time, distance, one line per property (violations located).
std::string summary_text(const SimResult& result, const WorldDef& world, std::uint64_t seed);

/// The shared trace (bt::to_json) with the summary under "extra" and every physics step's
/// position under "extra.path" (floor index, x, y in mm precision).
nlohmann::json trace_json(const SimResult& result, const WorldDef& world, std::uint64_t seed);

/// An SVG of one floor: walls, doors (final state), objects (found or not), the robot's path
/// coloured by whether motion was forbidden, sightings and violations.
std::string floor_svg(const SimResult& result, const WorldDef& world, int floor);

}  // namespace pdbt::sim
