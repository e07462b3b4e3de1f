// mission.json -> Mission: shape and value checks, located by the logic JSON document.
#include <algorithm>
#include <climits>
#include <filesystem>

#include "mission_probabilities.hpp"
#include "mission_reader.hpp"
#include "pdbt/bt/diagnostic_codes.hpp"
#include "pdbt/bt/mission.hpp"
#include "pdbt/bt/mission_comments.hpp"
#include "pdbt/logic/confine.hpp"
#include "pdbt/logic/diagnostic_codes.hpp"
#include "pdbt/logic/input_file.hpp"
#include "pdbt/logic/json_document.hpp"
#include "pdbt/logic/suggest.hpp"

namespace pdbt::bt {
namespace {
using detail::Reader;

using nlohmann::json;

// The top-level keys this layer reads; the other layers declare theirs (mission_keys()).
const std::vector<std::string> kTopKeys = {"policies",
                                           "tree",
                                           "main_tree",
                                           "world",
                                           "tick_period_ms",
                                           "tick_mode",
                                           "nav2",
                                           "bindings",
                                           "environment",
                                           "variables",
                                           "obligation_deadline",
                                           "repeat",
                                           "properties",
                                           "builtin_properties",
                                           "probabilities",
                                           "description"};
const std::vector<std::string> kBindingKeys = {"performs", "outcomes", "effects",    "sets",
                                               "reads",    "gated",    "description"};
const std::vector<std::string> kNumberDynamicsKeys = {"decreasing", "initial", "description"};
const std::vector<std::string> kDynamics = {"free", "sticky", "fixed", "operator", "never"};

// The file a mission key names, resolved against the mission's folder and confined to it;
// nullopt (reported at the key) when it leaves the folder.
std::optional<std::string> named_path(Reader& r, const Mission& m, const std::string& key,
                                      const std::string& named, const std::string& pointer) {
  if (named.empty()) return std::string();
  return logic::confine_path(key, named, m.file, logic::confinement_root(m.file), r.key(pointer),
                             r.diags);
}

// A JSON number as an exact rational (a decimal as written; an exponent is refused).
std::optional<logic::Rational> rational(Reader& r, const json& j, const std::string& pointer) {
  if (j.is_number_integer()) return logic::Rational(j.get<std::int64_t>());
  std::optional<logic::Rational> value;
  if (j.is_number_float()) value = logic::Rational::parse_decimal(j.dump());
  if (!value) r.error(codes::kMissionShape, pointer, "expected a number (a decimal, no exponent)");
  return value;
}

// `[lo, hi]` with lo <= hi.
std::optional<std::pair<logic::Rational, logic::Rational>> interval(Reader& r, const json& j,
                                                                    const std::string& pointer) {
  if (!j.is_array() || j.size() != 2) {
    r.error(codes::kMissionShape, pointer, "expected an interval [lo, hi]");
    return std::nullopt;
  }
  auto lo = rational(r, j[0], pointer + "/0"), hi = rational(r, j[1], pointer + "/1");
  if (!lo || !hi) return std::nullopt;
  if (*hi < *lo) {
    r.error(codes::kMissionShape, pointer, "the interval's lower end is above its upper end");
    return std::nullopt;
  }
  return std::make_pair(*lo, *hi);
}

// `"battery": { "decreasing": [a, b], "initial": [lo, hi] }` in "environment".
void read_number_dynamics(Reader& r, const std::string& name, const json& j, const std::string& ptr,
                          Mission& m) {
  NumberDynamicsSpec spec;
  spec.number = name;
  spec.location = r.key(ptr);
  for (const auto& [key, value] : j.items()) {
    if (is_comment_key(key) || key == "description") continue;
    const std::string kp = ptr + "/" + logic::json_pointer_escape(key);
    if (key == "decreasing") {
      spec.decreasing = interval(r, value, kp);
      spec.decreasing_location = r.value(kp);
      if (spec.decreasing && spec.decreasing->first < logic::Rational(0))
        r.error(codes::kMissionShape, kp, "a decreasing number drops by at least 0 per tick");
    } else if (key == "initial") {
      spec.initial = interval(r, value, kp);
      spec.initial_location = r.value(kp);
    } else {
      r.key_error(kp, "unknown number dynamics field '" + key + "'",
                  logic::closest_name(key, kNumberDynamicsKeys));
    }
  }
  m.number_dynamics.push_back(std::move(spec));
}

void read_binding(Reader& r, const std::string& id, const json& j, const std::string& ptr,
                  Mission& m) {
  BindingSpec b;
  b.node_id = id;
  b.location = r.key(ptr);
  if (!j.is_object()) return r.error(codes::kMissionShape, ptr, "a binding must be an object");
  for (const auto& [key, value] : j.items()) {
    if (is_comment_key(key)) continue;
    std::string kp = ptr + "/" + logic::json_pointer_escape(key);
    if (key == "performs") {
      r.string(value, kp, b.performs);
      b.performs_location = r.inside(kp);
    } else if (key == "reads") {
      r.string(value, kp, b.reads);
      b.reads_location = r.inside(kp);
    } else if (key == "gated") {
      if (!value.is_boolean())
        r.error(codes::kMissionShape, kp, "\"gated\" must be true or false");
      else
        b.gated = value.get<bool>();
    } else if (key == "outcomes") {
      b.outcomes_location = r.value(kp);
      if (value.is_object()) {
        detail::read_outcome_weights(r, value, kp, b);
        continue;
      }
      if (!value.is_array() || value.empty()) {
        r.error(codes::kMissionShape, kp,
                "\"outcomes\" must be a non-empty array of SUCCESS, FAILURE, RUNNING, or an "
                "object of their probabilities");
        continue;
      }
      StatusMask mask = 0;
      for (std::size_t i = 0; i < value.size(); ++i) {
        std::string ip = kp + "/" + std::to_string(i), text;
        if (!r.string(value[i], ip, text)) continue;
        auto s = parse_status(text);
        if (!s || (*s != Status::Success && *s != Status::Failure && *s != Status::Running)) {
          r.error(codes::kMissionUnknownName, ip, "unknown outcome '" + text + "'",
                  logic::closest_name(text, {"SUCCESS", "FAILURE", "RUNNING"}));
          continue;
        }
        mask |= mask_of(*s);
      }
      b.outcomes = mask;
    } else if (key == "effects") {
      if (!value.is_object()) {
        r.error(codes::kMissionShape, kp,
                "\"effects\" must be an object: { \"atom\": true, \"variable\": \"value\" }");
        continue;
      }
      for (const auto& [target, v] : value.items()) {
        std::string ep = kp + "/" + logic::json_pointer_escape(target);
        if (!v.is_boolean() && !v.is_string() && !v.is_number_integer()) {
          r.error(codes::kMissionShape, ep,
                  "an effect sets an atom to true/false or a variable to a value");
          continue;
        }
        b.effects.push_back({target, v, r.value(ep)});
      }
    } else if (key == "sets") {
      if (!value.is_object()) {
        r.error(codes::kMissionShape, kp, "\"sets\" must be an object: { \"number\": value }");
        continue;
      }
      for (const auto& [number, v] : value.items()) {
        const std::string sp = kp + "/" + logic::json_pointer_escape(number);
        if (auto x = rational(r, v, sp)) b.sets.push_back({number, *x, r.value(sp)});
      }
    } else if (key != "description") {
      r.key_error(kp, "unknown binding field '" + key + "'",
                  logic::closest_name(key, kBindingKeys));
    }
  }
  m.bindings.push_back(std::move(b));
}

void read_variable(Reader& r, const std::string& name, const json& j, const std::string& ptr,
                   Mission& m) {
  VariableSpec v;
  v.name = name;
  v.location = r.key(ptr);
  if (!j.is_object())
    return r.error(codes::kMissionShape, ptr,
                   "a variable is { \"values\": [...] } or { \"range\": [lo, hi] }");
  if (j.contains("values")) {
    const json& vals = j["values"];
    if (!vals.is_array() || vals.empty())
      return r.error(codes::kMissionShape, ptr + "/values",
                     "\"values\" must be a non-empty array of names");
    for (std::size_t i = 0; i < vals.size(); ++i) {
      std::string s;
      if (r.string(vals[i], ptr + "/values/" + std::to_string(i), s)) v.values.push_back(s);
    }
    v.min = 0;
    v.max = static_cast<std::int32_t>(v.values.size()) - 1;
  } else if (j.contains("range")) {
    const json& range = j["range"];
    if (!range.is_array() || range.size() != 2 || !range[0].is_number_integer() ||
        !range[1].is_number_integer())
      return r.error(codes::kMissionShape, ptr + "/range",
                     "\"range\" must be [lo, hi] with integers lo <= hi");
    // Bounds are kept in 32 bits, so larger ones are refused rather than truncated.
    auto lo =
        logic::JsonValue(range[0], ptr + "/range/0", r.context).as_integer(INT32_MIN, INT32_MAX);
    auto hi =
        logic::JsonValue(range[1], ptr + "/range/1", r.context).as_integer(INT32_MIN, INT32_MAX);
    if (!lo || !hi) return;
    if (*lo > *hi)
      return r.error(codes::kMissionShape, ptr + "/range",
                     "\"range\" must be [lo, hi] with integers lo <= hi");
    v.min = static_cast<std::int32_t>(*lo);
    v.max = static_cast<std::int32_t>(*hi);
  } else {
    return r.error(codes::kMissionShape, ptr, "a variable needs \"values\" or \"range\"");
  }
  v.initial = v.min;
  if (j.contains("initial")) {
    const json& init = j["initial"];
    std::string ip = ptr + "/initial";
    if (init.is_string() && !v.values.empty()) {
      auto it = std::find(v.values.begin(), v.values.end(), init.get<std::string>());
      if (it == v.values.end())
        return r.error(codes::kMissionUnknownName, ip,
                       "unknown value '" + init.get<std::string>() + "'",
                       logic::closest_name(init.get<std::string>(), v.values));
      v.initial = static_cast<std::int32_t>(it - v.values.begin());
    } else if (init.is_number_integer() && !init.is_number_unsigned() &&
               init.get<long long>() >= v.min && init.get<long long>() <= v.max) {
      v.initial = init.get<std::int32_t>();
    } else if (init.is_number_unsigned() && init.get<std::uint64_t>() <= INT32_MAX &&
               init.get<std::int64_t>() >= v.min && init.get<std::int64_t>() <= v.max) {
      v.initial = init.get<std::int32_t>();
    } else {
      return r.error(codes::kMissionShape, ip,
                     "the initial value must be one of the variable's values");
    }
  }
  m.variables.push_back(std::move(v));
}

void read_property(Reader& r, const json& j, const std::string& ptr, Mission& m) {
  if (detail::is_probabilistic_property(j))
    return detail::read_probabilistic_property(r, j, ptr, m);
  PropertySource p;
  p.location = r.value(ptr);
  if (!j.is_object())
    return r.error(codes::kMissionShape, ptr,
                   "a property is an object with \"name\" and one of always / reachable / respond");
  if (!j.contains("name") || !r.string(j["name"], ptr + "/name", p.name)) {
    if (!j.contains("name")) r.error(codes::kMissionShape, ptr, "a property needs a \"name\"");
    return;
  }
  int forms = 0;
  for (const char* form : {"always", "reachable", "respond"}) {
    if (!j.contains(form)) continue;
    ++forms;
    std::string fp = ptr + "/" + form;
    if (!r.string(j[form], fp, p.formula)) return;
    p.formula_location = r.inside(fp);
    p.form = std::string(form) == "always"      ? PropertyForm::Always
             : std::string(form) == "reachable" ? PropertyForm::Reachable
                                                : PropertyForm::Respond;
  }
  if (forms != 1)
    return r.error(codes::kMissionShape, ptr,
                   "a property needs exactly one of \"always\", \"reachable\", \"respond\"");
  if (p.form == PropertyForm::Respond) {
    if (!j.contains("with") || !r.string(j["with"], ptr + "/with", p.response)) {
      if (!j.contains("with")) r.error(codes::kMissionShape, ptr, "\"respond\" needs \"with\"");
      return;
    }
    p.response_location = r.inside(ptr + "/with");
    if (!j.contains("within") || !r.integer(j["within"], ptr + "/within", p.within, 0)) {
      if (!j.contains("within")) r.error(codes::kMissionShape, ptr, "\"respond\" needs \"within\"");
      return;
    }
  }
  for (const auto& [key, value] : j.items()) {
    static const std::vector<std::string> known = {"name", "always", "reachable",  "respond",
                                                   "with", "within", "description"};
    if (std::find(known.begin(), known.end(), key) == known.end() && !is_comment_key(key))
      r.key_error(ptr + "/" + logic::json_pointer_escape(key),
                  "unknown property field '" + key + "'", logic::closest_name(key, known));
  }
  m.properties.push_back(std::move(p));
}

void read_builtins(Reader& r, const json& j, const std::string& ptr, Mission& m) {
  if (!j.is_object())
    return r.error(codes::kMissionShape, ptr,
                   "\"builtin_properties\" maps built-in names to true/false");
  static const std::vector<std::string> names = {"prohibition-respected", "obligation-discharged",
                                                 "no-reachable-conflict", "tick-terminates"};
  for (const auto& [key, value] : j.items()) {
    if (is_comment_key(key)) continue;
    std::string kp = ptr + "/" + logic::json_pointer_escape(key);
    if (!value.is_boolean()) {
      r.error(codes::kMissionShape, kp, "expected true or false");
      continue;
    }
    bool on = value.get<bool>();
    if (key == names[0])
      m.builtins.prohibition_respected = on;
    else if (key == names[1])
      m.builtins.obligation_discharged = on;
    else if (key == names[2])
      m.builtins.no_reachable_conflict = on;
    else if (key == names[3])
      m.builtins.tick_terminates = on;
    else
      r.key_error(kp, "unknown built-in property '" + key + "'", logic::closest_name(key, names));
  }
}

// "tick_mode": "once" | "exactly_once"; "nav2": "humble" | "jazzy" | "main".
void read_choice(Reader& r, const std::string& key, const json& value, const std::string& kp,
                 Mission& m) {
  std::string text;
  if (!r.string(value, kp, text)) return;
  const bool mode = key == "tick_mode";
  std::vector<std::string> names;
  if (mode) {
    if (auto t = parse_tick_mode(text)) return void(m.tick_mode = *t);
    names.assign(kTickModeNames.begin(), kTickModeNames.end());
  } else {
    if (auto d = parse_nav2_distribution(text)) return void(m.nav2 = *d);
    names.assign(kNav2DistributionNames.begin(), kNav2DistributionNames.end());
  }
  r.error(codes::kMissionUnknownName, kp,
          "unknown " + std::string(mode ? "tick mode" : "Nav2 distribution") + " '" + text + "' (" +
              (mode ? "once or exactly_once" : "humble, jazzy or main") + ")",
          logic::closest_name(text, names));
}

void read_top(Reader& r, const json& j, Mission& m) {
  for (const auto& [key, value] : j.items()) {
    std::string kp = "/" + logic::json_pointer_escape(key);
    if (key == "policies" || key == "tree" || key == "world") {
      std::string rel;
      if (!r.string(value, kp, rel)) continue;
      auto named = named_path(r, m, key, rel, kp);
      if (!named) continue;
      std::string resolved = std::move(*named);
      if (key == "policies") {
        m.policies = resolved;
        m.policies_location = r.inside(kp);
      } else if (key == "tree") {
        m.tree = resolved;
        m.tree_location = r.inside(kp);
      } else {
        m.world = resolved;
      }
    } else if (key == "main_tree") {
      if (r.string(value, kp, m.main_tree)) m.main_tree_location = r.inside(kp);
    } else if (key == "tick_period_ms") {
      r.integer(value, kp, m.tick_period_ms, 1);
    } else if (key == "tick_mode" || key == "nav2") {
      read_choice(r, key, value, kp, m);
    } else if (key == "obligation_deadline") {
      if (r.integer(value, kp, m.obligation_deadline, 0))
        m.builtins.obligation_deadline = m.obligation_deadline;
    } else if (key == "repeat") {
      if (!value.is_boolean())
        r.error(codes::kMissionShape, kp, "\"repeat\" must be true or false");
      else
        m.repeat = value.get<bool>();
    } else if (key == "bindings") {
      if (!value.is_object()) {
        r.error(codes::kMissionShape, kp, "\"bindings\" maps node IDs to bindings");
        continue;
      }
      for (const auto& [id, b] : value.items()) {
        if (!is_comment_key(id))
          read_binding(r, id, b, kp + "/" + logic::json_pointer_escape(id), m);
      }
    } else if (key == "environment") {
      if (!value.is_object()) {
        r.error(codes::kMissionShape, kp,
                "\"environment\" maps atoms to free/sticky/fixed/operator/never");
        continue;
      }
      for (const auto& [atom, d] : value.items()) {
        if (is_comment_key(atom)) continue;
        std::string ap = kp + "/" + logic::json_pointer_escape(atom), text;
        if (d.is_object()) {
          read_number_dynamics(r, atom, d, ap, m);
          continue;
        }
        if (!r.string(d, ap, text)) continue;
        auto it = std::find(kDynamics.begin(), kDynamics.end(), text);
        if (it == kDynamics.end()) {
          r.error(codes::kMissionUnknownName, ap, "unknown dynamics '" + text + "'",
                  logic::closest_name(text, kDynamics));
          continue;
        }
        m.environment.emplace_back(atom, static_cast<Dynamics>(it - kDynamics.begin()));
        m.environment_locations.push_back(r.key(ap));
      }
    } else if (key == "variables") {
      if (!value.is_object()) {
        r.error(codes::kMissionShape, kp,
                "\"variables\" maps names to { values | range, initial }");
        continue;
      }
      for (const auto& [name, v] : value.items()) {
        if (!is_comment_key(name))
          read_variable(r, name, v, kp + "/" + logic::json_pointer_escape(name), m);
      }
    } else if (key == "properties") {
      if (!value.is_array()) {
        r.error(codes::kMissionShape, kp, "\"properties\" must be an array");
        continue;
      }
      for (std::size_t i = 0; i < value.size(); ++i)
        read_property(r, value[i], kp + "/" + std::to_string(i), m);
    } else if (key == "builtin_properties") {
      read_builtins(r, value, kp, m);
    } else if (key == "probabilities") {
      detail::read_probabilities(r, value, kp, m);
    }
    // Other keys are other layers' sections; the mission layer warns about those no layer owns.
  }
}

}  // namespace

const char* to_string(Dynamics dynamics) {
  return kDynamics[static_cast<std::size_t>(dynamics)].c_str();
}

const BindingSpec* Mission::find_binding(const std::string& node_id) const {
  for (const auto& b : bindings) {
    if (b.node_id == node_id) return &b;
  }
  return nullptr;
}

const VariableSpec* Mission::find_variable(const std::string& name) const {
  for (const auto& v : variables) {
    if (v.name == name) return &v;
  }
  return nullptr;
}

Dynamics Mission::dynamics_of(const std::string& atom) const {
  for (const auto& [name, d] : environment) {
    if (name == atom) return d;
  }
  return Dynamics::Free;
}

const std::vector<std::string>& mission_keys() {
  return kTopKeys;
}

logic::Result<Mission> load_mission_document(std::shared_ptr<const logic::JsonDocument> document) {
  logic::Result<Mission> result;
  if (!document->ok()) {
    result.diagnostics.push_back(document->error());
    return result;
  }
  Mission m;
  m.file = document->file();
  m.dir = logic::confinement_root(m.file);
  m.source = document;
  logic::JsonContext context{document.get(), {}};
  Reader r{context};
  const json& root = document->root();
  if (!root.is_object()) {
    r.error(codes::kMissionShape, "", "a mission is a JSON object");
    result.diagnostics = std::move(context.diagnostics);
    return result;
  }
  read_top(r, root, m);
  // A refused "tree" was reported at its key; "needs a tree" would only repeat it.
  bool refused = std::any_of(context.diagnostics.begin(), context.diagnostics.end(),
                             [](auto& d) { return d.code == logic::codes::kIoOutsideFolder; });
  if (m.tree.empty() && !refused) r.error(codes::kMissionShape, "", "the mission needs a \"tree\"");
  result.diagnostics = std::move(context.diagnostics);
  if (!logic::has_errors(result.diagnostics)) result.value = std::move(m);
  return result;
}

logic::Result<Mission> load_mission_text(std::string_view text, const std::string& file) {
  return load_mission_document(
      std::make_shared<const logic::JsonDocument>(std::string(text), file));
}

logic::Result<Mission> load_mission_file(const std::string& path) {
  logic::Result<Mission> result;
  auto document = logic::read_json_file(path, result.diagnostics);
  if (!document) return result;
  return load_mission_document(std::move(document));
}

}  // namespace pdbt::bt
