#include "pdbt/sim/campaign.hpp"

#include <algorithm>
#include <atomic>
#include <climits>
#include <cmath>
#include <cstdio>
#include <map>
#include <mutex>
#include <sstream>
#include <thread>

#include "pdbt/logic/json_document.hpp"
#include "pdbt/sim/diagnostic_codes.hpp"

namespace pdbt::sim {

namespace {

double round3(double v) {
  return std::round(v * 1000.0) / 1000.0;
}

std::optional<Ending> parse_ending(const std::string& s) {
  for (Ending e :
       {Ending::Success, Ending::Failure, Ending::TimeLimit, Ending::Error, Ending::MemoryLimit}) {
    if (s == to_string(e)) return e;
  }
  return std::nullopt;
}

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  auto i = static_cast<std::size_t>(std::floor(q * static_cast<double>(v.size() - 1) + 0.5));
  return v[std::min(i, v.size() - 1)];
}

}  // namespace

RunSummary summarize(const SimResult& result, std::uint64_t seed) {
  RunSummary s{seed,
               result.summary.ending,
               result.summary.ticks,
               result.summary.time_s,
               result.summary.distance_m,
               {}};
  for (const auto& p : result.summary.properties) {
    if (p.verdict == PropertyOutcome::Verdict::Violated) s.violated.push_back(p.name);
  }
  return s;
}

CampaignResult run_campaign(const SimMission& mission, const std::string& mission_file,
                            const CampaignOptions& options) {
  std::vector<std::uint64_t> seeds;
  for (int i = 0; i < options.runs; ++i) {
    if (i % options.shard_count == options.shard) seeds.push_back(options.first_seed + i);
  }
  CampaignResult out;
  out.mission = mission_file;
  out.runs.resize(seeds.size());
  std::atomic<std::size_t> next{0};
  std::atomic<int> done{0};
  std::mutex progress_lock;
  MissionModel model = mission.model();
  auto worker = [&]() {
    for (std::size_t i; (i = next.fetch_add(1)) < seeds.size();) {
      SimConfig config = mission.config(seeds[i]);
      config.record_trace = static_cast<bool>(options.on_run);
      config.max_memory_mb = options.max_memory_mb;
      Simulation sim(model, config);
      while (sim.step()) {
      }
      const SimResult& result = sim.result();  // not run(): that copies the record
      out.runs[i] = summarize(result, seeds[i]);
      if (options.on_run) options.on_run(i, seeds[i], result);
      int d = ++done;
      if (options.progress) {
        std::lock_guard<std::mutex> lock(progress_lock);
        options.progress(d, static_cast<int>(seeds.size()));
      }
    }
  };
  std::vector<std::thread> threads;
  for (int j = 1; j < std::max(1, options.jobs); ++j) threads.emplace_back(worker);
  worker();
  for (auto& t : threads) t.join();
  for (const auto& p : mission.properties.properties) out.properties.push_back(p.name);
  out.properties.push_back("motion-stops-when-forbidden");
  return out;
}

nlohmann::json campaign_json(const CampaignResult& c) {
  nlohmann::json runs = nlohmann::json::array();
  std::map<std::string, int> endings;
  std::map<std::string, std::pair<int, nlohmann::json>> violations;
  for (const auto& p : c.properties) violations[p] = {0, nlohmann::json::array()};
  std::vector<double> times;
  double distance = 0;
  for (const auto& r : c.runs) {
    runs.push_back({{"seed", r.seed},
                    {"ending", to_string(r.ending)},
                    {"ticks", r.ticks},
                    {"time_s", round3(r.time_s)},
                    {"distance_m", round3(r.distance_m)},
                    {"violated", r.violated}});
    ++endings[to_string(r.ending)];
    for (const auto& v : r.violated) {
      auto& [count, seeds] = violations[v];
      ++count;
      seeds.push_back(r.seed);
    }
    times.push_back(r.time_s);
    distance += r.distance_m;
  }
  nlohmann::json agg = {{"runs", c.runs.size()}};
  agg["success_rate"] = c.runs.empty() ? 0.0 : round3(endings["success"] / double(c.runs.size()));
  agg["endings"] = endings;
  for (const auto& [name, v] : violations) {
    agg["violations"][name] = {{"count", v.first}, {"seeds", v.second}};
  }
  agg["time_s"] = {{"min", round3(quantile(times, 0))},
                   {"median", round3(quantile(times, 0.5))},
                   {"p90", round3(quantile(times, 0.9))},
                   {"max", round3(quantile(times, 1))}};
  agg["distance_m"] = {{"mean", c.runs.empty() ? 0.0 : round3(distance / c.runs.size())}};
  return {{"format", "pdbt-campaign"},  {"version", 1}, {"mission", c.mission},
          {"properties", c.properties}, {"runs", runs}, {"aggregate", agg}};
}

logic::Result<CampaignResult> read_campaign(std::string_view text, const std::string& file) {
  logic::Result<CampaignResult> result;
  logic::JsonDocument doc{std::string(text), file};
  if (!doc.ok()) {
    result.diagnostics.push_back(doc.error());
    return result;
  }
  logic::JsonContext ctx{&doc, {}};
  logic::JsonValue root(doc.root(), "", ctx);
  CampaignResult c;
  if (root.expect_object({"format", "version", "mission", "properties", "runs", "aggregate"})) {
    if (root.string_or("format", "") != "pdbt-campaign")
      root.error(codes::kCampaignFormat, "not a pdbt-campaign file");
    c.mission = root.string_or("mission", "");
    if (auto p = root.require("properties")) {
      for (const auto& e : p->elements()) c.properties.push_back(e.as_string().value_or(""));
    }
    if (auto runs = root.require("runs")) {
      for (const auto& e : runs->elements()) {
        if (!e.expect_object({"seed", "ending", "ticks", "time_s", "distance_m", "violated"})) {
          continue;
        }
        RunSummary r;
        r.seed = static_cast<std::uint64_t>(e.integer_or("seed", 0, 0, INT64_MAX));
        auto ending = parse_ending(e.string_or("ending", ""));
        if (!ending) e.error(codes::kCampaignFormat, "unknown ending");
        r.ending = ending.value_or(Ending::Error);
        r.ticks = static_cast<int>(e.integer_or("ticks", 0, 0, INT_MAX));
        r.time_s = e.number_or("time_s", 0);
        r.distance_m = e.number_or("distance_m", 0);
        if (auto v = e.member("violated")) {
          for (const auto& n : v->elements()) r.violated.push_back(n.as_string().value_or(""));
        }
        c.runs.push_back(std::move(r));
      }
    }
  }
  result.diagnostics = std::move(ctx.diagnostics);
  if (!logic::has_errors(result.diagnostics)) result.value = std::move(c);
  return result;
}

logic::Result<CampaignResult> merge_campaigns(const std::vector<CampaignResult>& shards) {
  logic::Result<CampaignResult> result;
  CampaignResult out;
  std::map<std::uint64_t, RunSummary> by_seed;
  for (const auto& s : shards) {
    if (out.mission.empty()) out.mission = s.mission, out.properties = s.properties;
    if (s.mission != out.mission || s.properties != out.properties) {
      result.diagnostics.push_back({logic::Severity::Error,
                                    {s.mission, 0, 0},
                                    "shards of different missions cannot be merged",
                                    "",
                                    codes::kCampaignMerge});
      return result;
    }
    for (const auto& r : s.runs) {
      if (!by_seed.emplace(r.seed, r).second) {
        result.diagnostics.push_back({logic::Severity::Error,
                                      {s.mission, 0, 0},
                                      "seed " + std::to_string(r.seed) + " is in two shards",
                                      "",
                                      codes::kCampaignMerge});
        return result;
      }
    }
  }
  for (auto& [seed, r] : by_seed) out.runs.push_back(std::move(r));
  result.value = std::move(out);
  return result;
}

std::string campaign_table(const CampaignResult& c) {
  nlohmann::json j = campaign_json(c);
  const auto& agg = j["aggregate"];
  std::ostringstream o;
  char line[256];
  std::snprintf(line, sizeof line, "%zu runs: %.1f%% success", c.runs.size(),
                agg["success_rate"].get<double>() * 100);
  o << line;
  for (const auto& [ending, count] : agg["endings"].items()) o << ", " << count << " " << ending;
  std::snprintf(line, sizeof line,
                "\nsimulated time (s): min %.1f  median %.1f  p90 %.1f  max %.1f; mean distance "
                "%.1f m\n\n%-32s %10s  %s\n",
                agg["time_s"]["min"].get<double>(), agg["time_s"]["median"].get<double>(),
                agg["time_s"]["p90"].get<double>(), agg["time_s"]["max"].get<double>(),
                agg["distance_m"]["mean"].get<double>(), "property", "violations", "seeds");
  o << line;
  for (const auto& name : c.properties) {
    const auto& v = agg["violations"][name];
    std::string seeds;
    int shown = 0;
    for (const auto& s : v["seeds"]) {
      if (shown++ == 8) {
        seeds += " ...";
        break;
      }
      seeds += (seeds.empty() ? "" : " ") + std::to_string(s.get<std::uint64_t>());
    }
    std::snprintf(line, sizeof line, "%-32s %10d  %s\n", name.c_str(), v["count"].get<int>(),
                  seeds.c_str());
    o << line;
  }
  return o.str();
}

}  // namespace pdbt::sim
