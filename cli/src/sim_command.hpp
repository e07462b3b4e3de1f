#pragma once
// What `pdbt sim` was asked for, and the three ways it runs: one run (or a replay), a campaign of
// seeds, and a merge of campaign shards. Each prints its result to stdout and returns the exit
// code (docs/cli.md); files named by the options are written before anything is printed.
#include <cstdint>
#include <string>
#include <vector>

#include "pdbt/logic/diagnostic.hpp"
#include "pdbt/sim/sim_mission.hpp"

namespace pdbt::cli::sim_command {

struct SimArgs {
  std::string mission;
  std::uint64_t seed = 1;
  std::string trace_out;
  std::string svg_out;
  std::string format = "text";
  int runs = 0;
  int jobs = 1;
  std::string shard = "1/1";
  std::string campaign_out;
  std::vector<std::string> merge;
  std::string replay;
  bool no_force = false;
  bool check_conformance = false;
  std::uint64_t max_memory_mb = 4096;  // per process, for runs and campaigns
  std::string tick_mode;               // empty: the mission's
};

/// Prints diagnostics to stderr, one per line.
void print(const std::vector<logic::Diagnostic>& diagnostics);

/// Writes `text` to `path`; false (with a message on stderr) when it cannot.
bool write_file(const std::string& path, const std::string& text);

/// A non-conforming run turns "ok" into "findings".
int with_conformance(int code, bool conforms);

/// One run with `args.seed`.
int single_run(const SimArgs& args, const sim::SimMission& mission);

/// The counterexample trace `args.replay` replayed as a scenario.
int replay_run(const SimArgs& args, const sim::SimMission& mission);

/// `args.runs` seeds from `args.seed`, the slice `args.shard` of them.
int campaign(const SimArgs& args, const sim::SimMission& mission);

/// The campaign files `args.merge` combined into one campaign.
int merge(const SimArgs& args);

}  // namespace pdbt::cli::sim_command
