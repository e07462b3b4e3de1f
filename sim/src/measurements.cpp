#include "pdbt/sim/measurements.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "pdbt/logic/suggest.hpp"
#include "pdbt/sim/diagnostic_codes.hpp"

namespace pdbt::sim {

Measurements::Measurements(const logic::PolicySet& set, const WorldDef& world)
    : set_(&set), world_(&world), measure_of_(set.numbers.size(), -1) {
  for (std::size_t i = 0; i < world.numbers.size(); ++i) {
    constant_.push_back(world.numbers[i].initial);
    charge_.push_back({world.numbers[i].initial, 0.0, 0.0});
    pending_.emplace_back();
    if (auto n = set.find_number(world.numbers[i].number)) {
      measure_of_[static_cast<std::size_t>(*n)] = static_cast<int>(i);
    }
  }
}

std::vector<logic::Diagnostic> Measurements::check() const {
  std::vector<logic::Diagnostic> out;
  auto error = [&](const logic::SourceLocation& at, std::string message, std::string hint = "") {
    out.push_back({logic::Severity::Error, at, std::move(message), std::move(hint),
                   codes::kSimNoNumericFacts});
  };
  std::vector<std::string> declared;
  for (const auto& n : set_->numbers) declared.push_back(n.name);
  for (std::size_t i = 0; i < set_->numbers.size(); ++i) {
    if (measure_of_[i] >= 0) continue;
    const auto& n = set_->numbers[i];
    error(n.location,
          "the policies compare number '" + n.name + "', which the world does not measure",
          "add \"numbers\": {\"" + n.name + "\": {\"source\": ...}} to " + world_->file);
  }
  for (const auto& m : world_->numbers) {
    auto n = set_->find_number(m.number);
    if (!n) {
      error(m.location, "the world measures '" + m.number + "', which the policies do not declare",
            logic::closest_name(m.number, declared));
      continue;
    }
    if (m.source != MeasureSource::Distance) continue;
    auto cls = set_->find_atom(m.to_class);
    if (!cls || set_->atoms[static_cast<std::size_t>(*cls)].kind != logic::AtomKind::Class) {
      error(m.location, "distance to '" + m.to_class + "', which the ontology does not declare");
    }
    const std::string& unit = set_->numbers[static_cast<std::size_t>(*n)].unit;
    if (!unit.empty() && unit != "m") {
      error(m.location, "number '" + m.number + "' is in '" + unit +
                            "', but a distance is measured in metres (unit \"m\")");
    }
  }
  return out;
}

double Measurements::raw_value(const MeasureDef& m, const MeasureContext& c,
                               const FactModel& facts) const {
  switch (m.source) {
    case MeasureSource::Battery: {
      const Charge& from = charge_[static_cast<std::size_t>(&m - world_->numbers.data())];
      return from.value - m.drain_per_m * (c.robot.odometer_m() - from.odometer_m) -
             m.drain_per_s * (c.time_s - from.time_s);
    }
    case MeasureSource::Distance: {
      double best = std::numeric_limits<double>::infinity();
      const auto& objects = c.world.objects();
      for (std::size_t i = 0; i < objects.size(); ++i) {
        const ObjectState& o = objects[i];
        if (!c.known[i] || o.removed || o.floor != c.robot.floor()) continue;
        if (!facts.is_a(o.def.ontology_class, m.to_class)) continue;
        Vec2 p = c.robot.position();
        double d = std::hypot(o.def.at.x - p.x, o.def.at.y - p.y) - o.def.radius_m;
        best = std::min(best, std::max(0.0, d));
      }
      return std::isinf(best) ? m.none : best;
    }
    case MeasureSource::Temperature: {
      double t = m.ambient;
      for (const FireDef& f : world_->fires) {
        auto floor = c.world.find_floor(f.floor);
        if (!floor || *floor != c.robot.floor()) continue;
        Vec2 p = c.robot.position();
        t += (f.peak - m.ambient) * std::exp(-std::hypot(f.at.x - p.x, f.at.y - p.y) / f.falloff_m);
      }
      return t;
    }
    case MeasureSource::Constant:
      break;
  }
  return constant_[static_cast<std::size_t>(&m - world_->numbers.data())];
}

logic::Rational Measurements::exact(int number, double value) const {
  const logic::NumberVar& var = set_->numbers[static_cast<std::size_t>(number)];
  if (var.min) value = std::max(value, var.min->to_double());
  if (var.max) value = std::min(value, var.max->to_double());
  // Far beyond any threshold a policy writes; keeps the int64 rationals exact.
  value = std::clamp(value, -1e12, 1e12);
  logic::Rational r = var.kind == logic::NumberKind::Int
                          ? logic::Rational(static_cast<std::int64_t>(std::floor(value)))
                          : logic::Rational(std::llround(value * 1000.0), 1000);
  // Rounding may leave the range by one step (a real max of 1/3): the range wins.
  if (var.min && r < *var.min) r = *var.min;
  if (var.max && *var.max < r) r = *var.max;
  if (var.kind == logic::NumberKind::Int && !r.is_integer()) r = logic::Rational(r.ceil());
  return r;
}

logic::NumberValues Measurements::measure(const MeasureContext& context, const FactModel& facts) {
  for (std::size_t i = 0; i < pending_.size(); ++i) {
    if (!pending_[i]) continue;
    if (world_->numbers[i].source == MeasureSource::Battery) {
      charge_[i] = {*pending_[i], context.robot.odometer_m(), context.time_s};
    } else {
      constant_[i] = *pending_[i];
    }
    pending_[i].reset();
  }
  logic::NumberValues out;
  out.reserve(set_->numbers.size());
  for (std::size_t i = 0; i < set_->numbers.size(); ++i) {
    int m = measure_of_[i];
    double raw =
        m < 0 ? 0.0 : raw_value(world_->numbers[static_cast<std::size_t>(m)], context, facts);
    out.push_back(exact(static_cast<int>(i), raw));
  }
  return out;
}

bool Measurements::set_constant(const std::string& number, double value) {
  for (std::size_t i = 0; i < world_->numbers.size(); ++i) {
    if (world_->numbers[i].number != number) continue;
    if (world_->numbers[i].source != MeasureSource::Constant) return false;
    constant_[i] = value;
    return true;
  }
  return false;
}

bool Measurements::set_value(int number, double value) {
  if (number < 0 || static_cast<std::size_t>(number) >= measure_of_.size()) return false;
  const int m = measure_of_[static_cast<std::size_t>(number)];
  if (m < 0) return false;
  MeasureSource source = world_->numbers[static_cast<std::size_t>(m)].source;
  if (source != MeasureSource::Battery && source != MeasureSource::Constant) return false;
  pending_[static_cast<std::size_t>(m)] = value;
  return true;
}

}  // namespace pdbt::sim
