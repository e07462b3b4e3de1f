#pragma once
// Loads the world format of docs/world-format.md. Never prints: every problem is a located
// diagnostic (file:line:col of the offending JSON value), and one load reports all of them.
#include <string>
#include <string_view>

#include "pdbt/logic/diagnostic.hpp"
#include "pdbt/sim/world_def.hpp"

namespace pdbt::sim {

/// Parses and validates a world from JSON text; `file` names it in locations. Checks types,
/// units' ranges, unknown fields (with suggestions), unique names across waypoints, doors,
/// objects and stairs, references (robot start, stairs ends, spawn floors) and geometry
/// (non-degenerate walls and doors, convex polygons of at most 8 vertices).
logic::Result<WorldDef> load_world_text(std::string_view text, const std::string& file);

/// Reads `path` and loads it; an unreadable file is an error located at `path`.
logic::Result<WorldDef> load_world_file(const std::string& path);

/// Every waypoint, door, object and stairs name of the world (for suggestions).
std::vector<std::string> place_names(const WorldDef& world);

}  // namespace pdbt::sim
