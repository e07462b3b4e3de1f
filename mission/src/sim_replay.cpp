// Counterexample replay in the simulation (sim_replay.hpp).
#include "pdbt/mission/sim_replay.hpp"

#include <sstream>

#include "pdbt/mc/trace.hpp"

namespace pdbt::mission {

std::vector<CounterexampleReplay> replay_counterexamples(
    const sim::SimMission& mission, const std::vector<mc::PropertyResult>& properties,
    const sim::ReplayOptions& options) {
  std::vector<CounterexampleReplay> out;
  for (const mc::PropertyResult& p : properties) {
    if (p.verdict != mc::Verdict::Violated || !p.trace) continue;
    CounterexampleReplay r;
    r.property = p.name;
    auto replayed = sim::replay(mission, mc::to_trace(mission.loaded, p), options);
    r.diagnostics = std::move(replayed.diagnostics);
    r.result = std::move(replayed.value);
    out.push_back(std::move(r));
  }
  return out;
}

Outcome replay_outcome(const sim::ReplayResult& result) {
  if (result.witness) return result.reproduced ? Outcome::Holds : Outcome::Unknown;
  if (result.reproduced) return Outcome::Violated;
  bool departed_early =
      result.divergence && result.divergence->tick <= result.trace_ticks && !result.followed;
  return departed_early ? Outcome::Unknown : Outcome::Holds;
}

namespace {

nlohmann::json event_json(const sim::ReplayEvent& e) {
  return {{"tick", e.tick},   {"what", e.what},   {"subject", e.subject},
          {"world", e.world}, {"trace", e.trace}, {"message", e.message}};
}

std::string event_text(const sim::ReplayEvent& e) {
  return "tick " + std::to_string(e.tick) + ": " + e.what + ": " + e.message;
}

}  // namespace

nlohmann::json replay_json(const sim::ReplayResult& r) {
  nlohmann::json forced = nlohmann::json::array();
  for (const auto& e : r.forced) forced.push_back(event_json(e));
  const sim::SimSummary& s = r.run.summary;
  return {{"property", r.property},
          {"trace_ticks", r.trace_ticks},
          {"reproduced", r.reproduced},
          {"reproduced_tick", r.reproduced_tick},
          {"witness", r.witness},
          {"cause", r.cause},
          {"also_violated", r.also_violated},
          {"followed", r.followed},
          {"forced", std::move(forced)},
          {"divergence", r.divergence ? event_json(*r.divergence) : nlohmann::json()},
          {"difference", r.difference ? event_json(*r.difference) : nlohmann::json()},
          {"ending", sim::to_string(s.ending)},
          {"ticks", s.ticks},
          {"time_s", s.time_s},
          {"distance_m", s.distance_m}};
}

std::string replay_text(const sim::ReplayResult& r, std::size_t max_events) {
  std::ostringstream o;
  std::string property = r.property.empty() ? "some property" : "'" + r.property + "'";
  o << "replay of a " << r.trace_ticks << "-tick trace: " << property
    << (r.witness ? " witnessed" : " violated")
    << (r.reproduced ? " at tick " + std::to_string(r.reproduced_tick) + " (reproduced)"
                     : " nowhere in the run (not reproduced)")
    << "\n";
  if (!r.cause.empty()) o << "  cause: " << r.cause << "\n";
  for (const auto& name : r.also_violated) o << "  also violated: " << name << "\n";
  o << "  run: " << sim::to_string(r.run.summary.ending) << " after " << r.run.summary.ticks
    << " ticks, " << r.run.summary.distance_m << " m\n";
  if (r.divergence) {
    o << "  the world departs from the trace first at " << event_text(*r.divergence) << "\n";
  } else {
    o << "  the world produced the trace unaided\n";
  }
  if (r.followed) {
    o << "  the run followed the trace on every tick\n";
  } else if (r.difference) {
    o << "  the run differs from the trace first at " << event_text(*r.difference) << "\n";
  }
  if (!r.forced.empty()) {
    o << "  forced (" << r.forced.size() << "):\n";
    for (std::size_t i = 0; i < r.forced.size() && i < max_events; ++i) {
      o << "    " << event_text(r.forced[i]) << "\n";
    }
    if (r.forced.size() > max_events) o << "    ... " << r.forced.size() - max_events << " more\n";
  }
  return o.str();
}

}  // namespace pdbt::mission
