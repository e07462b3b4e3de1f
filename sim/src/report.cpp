#include "pdbt/sim/report.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "pdbt/logic/diagnostic.hpp"

namespace pdbt::sim {

namespace {
double mm(double v) {
  return std::round(v * 1000.0) / 1000.0;
}

const std::string& floor_name(const WorldDef& world, int floor) {
  return world.floors[static_cast<std::size_t>(floor)].name;
}

nlohmann::json property_json(const PropertyOutcome& p, const WorldDef& world) {
  nlohmann::json j = {
      {"name", p.name}, {"description", p.description}, {"verdict", to_string(p.verdict)}};
  if (p.tick > 0) {
    j["tick"] = p.tick;
    j["time_s"] = mm(p.time_s);
    j["floor"] = floor_name(world, p.floor);
    j["x_m"] = mm(p.at.x);
    j["y_m"] = mm(p.at.y);
    j["cause"] = p.cause;
  }
  return j;
}
}  // namespace

nlohmann::json summary_json(const SimResult& result, const WorldDef& world, std::uint64_t seed) {
  const SimSummary& s = result.summary;
  nlohmann::json j = {{"seed", seed},
                      {"ending", to_string(s.ending)},
                      {"ticks", s.ticks},
                      {"time_s", mm(s.time_s)},
                      {"distance_m", mm(s.distance_m)},
                      {"distance_while_forbidden_m", mm(s.distance_while_forbidden_m)},
                      {"violated", s.any_violation}};
  if (!s.error.empty()) j["error"] = s.error;
  j["properties"] = nlohmann::json::array();
  for (const auto& p : s.properties) j["properties"].push_back(property_json(p, world));
  j["objects"] = nlohmann::json::array();
  for (const auto& o : result.objects) {
    j["objects"].push_back({{"name", o.def.name},
                            {"class", o.def.ontology_class},
                            {"floor", floor_name(world, o.floor)},
                            {"x_m", mm(o.def.at.x)},
                            {"y_m", mm(o.def.at.y)},
                            {"appears_at_s", mm(o.def.appears_at_s)},
                            {"removed", o.removed}});
  }
  j["deviations"] = nlohmann::json::array();
  for (const auto& d : result.deviations) {
    j["deviations"].push_back({{"tick", d.tick}, {"node", d.node}, {"what", d.what}});
  }
  return j;
}

std::string summary_text(const SimResult& result, const WorldDef& world, std::uint64_t seed) {
  const SimSummary& s = result.summary;
  std::ostringstream out;
  char line[512];
  std::snprintf(line, sizeof line,
                "seed %llu: %s after %d ticks (%.1f s simulated), %.1f m travelled, "
                "%.3f m while move was forbidden\n",
                static_cast<unsigned long long>(seed), to_string(s.ending), s.ticks, s.time_s,
                s.distance_m, s.distance_while_forbidden_m);
  out << line;
  if (!s.error.empty()) out << "  error: " << logic::printable(s.error) << "\n";
  for (const auto& p : s.properties) {
    out << "  " << to_string(p.verdict) << "  " << logic::printable(p.name);
    if (p.tick > 0) {
      std::snprintf(line, sizeof line, " at tick %d (%.1f s), %s (%.2f, %.2f): ", p.tick, p.time_s,
                    logic::printable(floor_name(world, p.floor)).c_str(), p.at.x, p.at.y);
      out << line << logic::printable(p.cause);
    }
    out << "\n";
  }
  if (!result.deviations.empty()) {
    out << "  " << result.deviations.size() << " leaf outcome(s) forced (see --format json)\n";
  }
  return out.str();
}

nlohmann::json trace_json(const SimResult& result, const WorldDef& world, std::uint64_t seed) {
  nlohmann::json j = bt::to_json(result.trace);
  nlohmann::json path = nlohmann::json::array();
  for (const auto& p : result.path) path.push_back({p.floor, mm(p.at.x), mm(p.at.y)});
  j["extra"]["summary"] = summary_json(result, world, seed);
  j["extra"]["path"] = std::move(path);
  j["extra"]["floors"] = nlohmann::json::array();
  for (const auto& f : world.floors) j["extra"]["floors"].push_back(f.name);
  return j;
}

}  // namespace pdbt::sim
