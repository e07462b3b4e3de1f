// `pdbt verify --probabilistic` (check.hpp): build once, answer every property.
#include "pdbt/prob/check.hpp"

#include <chrono>
#include <cmath>

#include "pdbt/mc/explicit.hpp"
#include "pdbt/mc/model.hpp"
#include "pdbt/mc/trace.hpp"
#include "pdbt/prob/diagnostic_codes.hpp"
#include "pdbt/prob/likely_path.hpp"
#include "queries.hpp"

namespace pdbt::prob {

const char* to_string(Verdict verdict) {
  switch (verdict) {
    case Verdict::None:
      return "";
    case Verdict::Holds:
      return "holds";
    case Verdict::Violated:
      return "violated";
    case Verdict::Unknown:
      return "unknown";
  }
  return "";
}

namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Holds iff the value (Pmax) is at most the threshold; unknown when the error bound straddles it.
Verdict verdict_of(const bt::ProbPropertySource& p, const Answer& a) {
  if (!p.at_most) return Verdict::None;
  if (std::isinf(a.max)) return Verdict::Violated;
  if (a.max + a.error_bound <= *p.at_most) return Verdict::Holds;
  if (a.max - a.error_bound > *p.at_most) return Verdict::Violated;
  return Verdict::Unknown;
}

Estimate estimate_of(const bt::ProbPropertySource& p, const TargetSamples& samples) {
  Estimate e;
  e.runs = samples.first_hit.size();
  e.hits = samples.hits_within(p.form == bt::ProbForm::Reach ? p.within : -1);
  if (p.form != bt::ProbForm::ExpectedTicks) {
    const Interval i = wilson_99(e.hits, e.runs);
    e.value = e.runs ? double(e.hits) / double(e.runs) : 0;
    e.low = i.low;
    e.high = i.high;
    return e;
  }
  double sum = 0, squares = 0;
  for (int t : samples.first_hit) {
    if (t <= 0) continue;
    sum += t;
    squares += double(t) * t;
  }
  const double n = double(e.hits);
  e.value = n > 0 ? sum / n : kInfinity;
  const double sd = n > 1 ? std::sqrt(std::max(0.0, (squares - sum * sum / n) / (n - 1))) : 0;
  const double half = n > 0 ? 2.5758293035489004 * sd / std::sqrt(n) : kInfinity;
  e.low = e.value - half;
  e.high = e.value + half;
  return e;
}

Answer solve(const Chain& chain, const bt::ProbPropertySource& p, std::uint32_t bit,
             const SolveOptions& options, ReachPoints& curve) {
  if (p.form == bt::ProbForm::ExpectedTicks) return expected_ticks(chain, bit, options);
  if (p.form == bt::ProbForm::Reach && p.within >= 0)
    return bounded_reach_probability(chain, bit, p.within, &curve);
  return reach_probability(chain, bit, options);
}

// The model's diagnostics (caps, no valid valuation) have no place in a file: they are about
// the mission as a whole, so they name its file.
void append_at_mission(const bt::LoadedMission& mission, const std::vector<logic::Diagnostic>& from,
                       std::vector<logic::Diagnostic>& to) {
  for (logic::Diagnostic d : from) {
    if (d.location.file.empty()) d.location.file = mission.mission.file;
    to.push_back(std::move(d));
  }
}

// The most likely path to the property's event, replayed through the explicit model into a
// trace; none when no path hits it or a state on it is too wide to enumerate.
std::optional<LikelyCounterexample> counterexample_of(const bt::LoadedMission& mission,
                                                      const mc::McModel& model,
                                                      const BuiltChain& built, const Target& target,
                                                      const bt::ProbPropertySource& p,
                                                      std::uint32_t bit) {
  if (p.form == bt::ProbForm::ExpectedTicks) return std::nullopt;
  const LikelyPath path =
      most_likely_path(built.chain, bit, p.form == bt::ProbForm::Reach ? p.within : -1);
  if (path.steps.empty()) return std::nullopt;
  const auto words = static_cast<std::size_t>(built.words);
  std::vector<std::vector<std::int32_t>> states;
  for (const PathStep& step : path.steps) {
    const auto begin = built.states.begin() +
                       static_cast<std::ptrdiff_t>(words * static_cast<std::size_t>(step.state));
    states.emplace_back(begin, begin + static_cast<std::ptrdiff_t>(words));
  }
  mc::PropertyResult result;
  result.name = p.name;
  result.verdict = mc::Verdict::Violated;
  result.trace = mc::rebuild_trace(model, states, target.property, target.outcome);
  if (!result.trace) return std::nullopt;
  LikelyCounterexample c;
  c.probability = path.probability;
  c.ticks = static_cast<int>(path.steps.size());
  c.cause = result.trace->cause;
  c.trace = mc::to_trace(mission, result);
  return c;
}

}  // namespace

logic::Result<ProbReport> check_probabilistic(const bt::LoadedMission& mission,
                                              const ProbOptions& options) {
  logic::Result<ProbReport> result;
  auto queries = detail::compile_queries(mission);
  result.diagnostics = queries.diagnostics;
  if (!queries.ok()) return result;
  const detail::Queries& q = *queries.value;
  auto model = mc::McModel::create(mc::spec_of(mission, q.properties));
  append_at_mission(mission, model.diagnostics, result.diagnostics);
  if (!model.ok()) return result;
  const ProbSpec spec = spec_of(mission);
  const auto start = std::chrono::steady_clock::now();
  auto built = build_chain(**model.value, spec, q.targets, options.build);
  append_at_mission(mission, built.diagnostics, result.diagnostics);
  if (!built.ok()) return result;
  ProbReport report;
  const Chain& chain = built.value->chain;
  report.build_seconds = seconds_since(start);
  report.mdp = !chain.deterministic();
  report.states = chain.states();
  report.choices = chain.choices();
  report.edges = chain.edges.size();
  report.transitions = built.value->transitions;
  std::optional<Samples> samples;
  if (options.samples > 0) {
    auto sampled = sample_runs(
        **model.value, spec, q.targets,
        {options.samples, options.seed, options.sample_max_ticks, options.build.deadline});
    append_at_mission(mission, sampled.diagnostics, result.diagnostics);
    if (!sampled.ok()) return result;
    samples = std::move(sampled.value);
    if (samples->runs < options.samples) {
      // The runs only cross-check the exact values: a deadline cuts them, not the answer.
      result.diagnostics.push_back(
          {logic::Severity::Warning,
           {mission.mission.file, 0, 0},
           "the Monte Carlo runs stopped at the deadline after " + std::to_string(samples->runs) +
               " of " + std::to_string(options.samples) + " runs" +
               (samples->runs == 0 ? ": no estimates" : "; the estimates are over those"),
           {},
           codes::kLimit});
      if (samples->runs == 0) samples.reset();
    }
  }
  const auto& sources = mission.mission.probabilistic_properties;
  for (std::size_t i = 0; i < sources.size(); ++i) {
    const auto target = static_cast<std::size_t>(q.target_of[i]);
    PropertyAnswer a;
    a.source = &sources[i];
    a.mdp = report.mdp;
    const auto solve_start = std::chrono::steady_clock::now();
    a.answer = solve(chain, sources[i], std::uint32_t{1} << target, options.solve, a.curve);
    a.seconds = seconds_since(solve_start);
    a.verdict = verdict_of(sources[i], a.answer);
    if (a.verdict == Verdict::Violated)
      a.counterexample = counterexample_of(mission, **model.value, *built.value, q.targets[target],
                                           sources[i], std::uint32_t{1} << target);
    if (samples) a.estimate = estimate_of(sources[i], samples->targets[target]);
    report.properties.push_back(std::move(a));
  }
  result.value = std::move(report);
  return result;
}

}  // namespace pdbt::prob
