#pragma once
// `--tick-mode once|exactly_once` of run, verify and sim: replaces the mission's "tick_mode"
// (docs/mission-format.md) after loading, before anything is ticked.
#include <CLI/CLI.hpp>
#include <string>

#include "pdbt/bt/mission.hpp"
#include "pdbt/bt/tick_mode.hpp"

namespace pdbt::cli {

inline void add_tick_mode(CLI::App& app, std::string& mode) {
  app.add_option("--tick-mode", mode,
                 "once (BT.CPP's tickOnce) | exactly_once (tickExactlyOnce); default: the "
                 "mission's tick_mode, else once")
      ->check(CLI::IsMember({"once", "exactly_once"}));
}

/// Applies a --tick-mode value (empty: the mission's own) to a loaded mission.
inline void apply_tick_mode(const std::string& mode, bt::LoadedMission& mission) {
  if (auto parsed = bt::parse_tick_mode(mode)) {
    mission.mission.tick_mode = *parsed;
    bt::set_tick_mode(mission.tree, *parsed);
  }
}

}  // namespace pdbt::cli
