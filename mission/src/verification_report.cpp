// `pdbt verify`'s JSON and text (verification.hpp).
#include <cstdio>
#include <sstream>

#include "pdbt/logic/diagnostic.hpp"

#include "pdbt/bt/trace_text.hpp"
#include "pdbt/mc/trace.hpp"
#include "pdbt/mission/verification.hpp"

namespace pdbt::mission {
namespace {

using nlohmann::json;

std::string fixed(double v, int digits) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", digits, v);
  return buffer;
}

json or_null(const std::string& s) {
  return s.empty() ? json() : json(s);
}

json pass_json(const mc::McPassStats& p) {
  return {{"properties", p.properties},
          {"states", p.states},
          {"transitions", p.transitions},
          {"executor_ticks", p.executor_ticks},
          {"depth", p.depth},
          {"complete", p.complete},
          {"seconds", p.seconds},
          {"store_bytes", p.store_bytes},
          {"bytes_per_state", p.bytes_per_state},
          {"bits_per_state", p.bits_per_state},
          {"stop_reason", or_null(p.stop_reason)}};
}

json stats_json(const mc::McStats& s) {
  json passes = json::array();
  for (const auto& p : s.passes) passes.push_back(pass_json(p));
  return {{"engine", s.engine},
          {"states", s.states},
          {"transitions", s.transitions},
          {"executor_ticks", s.executor_ticks},
          {"depth", s.depth},
          {"complete", s.complete},
          {"seconds", s.seconds},
          {"states_per_second", s.states_per_second},
          {"store_bytes", s.store_bytes},
          {"bytes_per_state", s.bytes_per_state},
          {"bits_per_state", s.bits_per_state},
          {"stop_reason", or_null(s.stop_reason)},
          {"passes", std::move(passes)}};
}

// The portfolio's engines (engine auto only: a single engine's JSON is unchanged).
void add_engines_json(json& stats, const mc::McStats& s) {
  if (s.engines.empty()) return;
  json engines = json::array();
  for (const auto& e : s.engines) {
    engines.push_back({{"engine", e.engine},
                       {"seconds", e.seconds},
                       {"decided", e.decided},
                       {"stopped", e.stopped}});
    if (e.abandoned) engines.back()["abandoned"] = true;  // only then: the usual JSON unchanged
  }
  stats["engines"] = std::move(engines);
}

// "engines: explicit 0.012 s (7 decided), kind 0.500 s (0 decided, then stopped, abandoned)".
void engines_text(std::ostringstream& out, const mc::McStats& s) {
  if (s.engines.empty()) return;
  out << "engines:";
  for (std::size_t i = 0; i < s.engines.size(); ++i) {
    const auto& e = s.engines[i];
    out << (i ? ", " : " ") << e.engine << " " << fixed(e.seconds, 3) << " s (" << e.decided
        << " decided" << (e.stopped ? ", then stopped" : "") << (e.abandoned ? ", abandoned" : "")
        << ")";
  }
  out << "\n";
}

// One line per search pass when there are several (explicit engine).
void passes_text(std::ostringstream& out, const mc::McStats& s) {
  if (s.passes.size() < 2) return;
  for (const auto& p : s.passes) {
    std::string names;
    for (const auto& n : p.properties) names += (names.empty() ? "" : ", ") + n;
    if (names.size() > 60) names = names.substr(0, 57) + "...";
    out << "  pass [" << names << "]: " << p.states << " states, depth " << p.depth
        << (p.complete ? " (complete)" : "") << ", " << fixed(p.seconds, 3) << " s, "
        << fixed(p.seconds > 0 ? double(p.states) / p.seconds : 0, 0) << " states/s, "
        << fixed(p.bytes_per_state, 1) << " bytes/state\n";
  }
}

void stats_text(std::ostringstream& out, const mc::McStats& s) {
  out << "states " << s.states << ", transitions " << s.transitions << ", depth " << s.depth
      << (s.complete ? " (complete)" : "") << ", " << fixed(s.seconds, 3) << " s, "
      << fixed(s.states_per_second, 0) << " states/s, " << fixed(s.bytes_per_state, 1)
      << " bytes/state (" << s.bits_per_state << " bits packed)\n";
  passes_text(out, s);
  if (!s.stop_reason.empty()) out << "search " << s.stop_reason << "\n";
  engines_text(out, s);
}

}  // namespace

json verification_json(const bt::LoadedMission& mission, const bt::PropertySet& properties,
                       const std::string& mission_file, const mc::McResult& result) {
  json out = {{"mission", mission_file}, {"properties", json::array()}};
  for (std::size_t i = 0; i < result.properties.size(); ++i) {
    const auto& r = result.properties[i];
    const auto& p = properties.properties[i];
    json property = {{"name", r.name},
                     {"form", bt::to_string(p.form)},
                     {"property", p.description()},
                     {"verdict", mc::to_string(r.verdict)},
                     {"bound", r.bound ? json(*r.bound) : json()},
                     {"message", r.message},
                     {"trace", r.trace ? bt::to_json(mc::to_trace(mission, r)) : json()}};
    if (!r.engine.empty()) {
      property["engine"] = r.engine;
      property["seconds"] = r.seconds;
    }
    if (!r.invariant.empty()) property["invariant"] = r.invariant;
    out["properties"].push_back(std::move(property));
  }
  out["stats"] = stats_json(result.stats);
  add_engines_json(out["stats"], result.stats);
  return out;
}

std::string verification_text(const bt::LoadedMission& mission, const bt::PropertySet& properties,
                              const std::string& mission_file, const mc::McResult& result) {
  std::ostringstream out;
  out << "verify " << logic::printable(mission_file) << " (" << result.stats.engine << " engine)\n";
  for (const auto& r : result.properties) {
    std::string verdict = mc::to_string(r.verdict);
    if (r.bound) verdict += " up to depth " + std::to_string(*r.bound);
    out << "  " << verdict << std::string(verdict.size() < 10 ? 10 - verdict.size() : 1, ' ')
        << logic::printable(r.name);
    if (r.trace) out << "  [" << r.trace->steps.size() << " ticks]";
    if (!r.message.empty()) out << "  (" << logic::printable(r.message) << ")";
    if (!r.engine.empty()) out << "  by " << r.engine << " in " << fixed(r.seconds, 3) << " s";
    out << "\n";
    if (!r.invariant.empty())
      out << "            invariant: " << logic::printable(r.invariant) << "\n";
  }
  stats_text(out, result.stats);
  for (std::size_t i = 0; i < result.properties.size(); ++i) {
    const auto& r = result.properties[i];
    if (!r.trace) continue;
    out << "\n"
        << (r.verdict == mc::Verdict::Violated ? "counterexample" : "witness") << " for "
        << logic::printable(r.name) << ": "
        << logic::printable(properties.properties[i].description()) << "\n";
    if (!r.trace->cause.empty()) out << "  " << logic::printable(r.trace->cause) << "\n";
    out << bt::trace_text(mc::to_trace(mission, r));
  }
  return out.str();
}

}  // namespace pdbt::mission
