// Random small models for the symbolic engines' cross-checks (random_models.hpp).
#include "random_models.hpp"

#include <vector>

#include "pdbt/bt/xml.hpp"
#include "pdbt/logic/parser.hpp"

namespace pdbt::symbolic_test {
namespace {

int pick(std::mt19937& rng, int n) {
  return static_cast<int>(std::uniform_int_distribution<int>(0, n - 1)(rng));
}
bool chance(std::mt19937& rng, int percent) {
  return pick(rng, 100) < percent;
}

std::string atom_name(int a) {
  return "a" + std::to_string(a);
}

std::string random_condition(std::mt19937& rng, int atoms, int depth) {
  if (depth == 0 || chance(rng, 40)) {
    std::string lit = atom_name(pick(rng, atoms));
    return chance(rng, 30) ? "!" + lit : lit;
  }
  const char* op = chance(rng, 50) ? " & " : " | ";
  return "(" + random_condition(rng, atoms, depth - 1) + op +
         random_condition(rng, atoms, depth - 1) + ")";
}

std::string policy_text(std::mt19937& rng, const ModelShape& s) {
  std::string text = "atoms { ";
  for (int a = 0; a < s.atoms; ++a) text += (a ? ", " : "") + atom_name(a);
  text += " }\nactions { ";
  for (int x = 0; x < s.actions; ++x) text += (x ? ", x" : "x") + std::to_string(x);
  text += " }\nlevels { low < high }\n";
  if (s.actions >= 2 && chance(rng, 25)) text += "exclusive x0, x1;\n";
  for (int p = 0; p < s.policies; ++p) {
    text += "policy p" + std::to_string(p) + (chance(rng, 30) ? " at high" : " at low") + ": " +
            random_condition(rng, s.atoms, 2) + " -> ";
    int literals = 1 + pick(rng, 2);
    for (int l = 0; l < literals; ++l) {
      const char* mod[] = {"O", "F", "P"};
      text += std::string(l ? " & " : "") + mod[pick(rng, 3)] + " x" +
              std::to_string(pick(rng, s.actions));
    }
    text += ";\n";
  }
  return text;
}

class TreeWriter {
 public:
  TreeWriter(std::mt19937& rng, const ModelShape& s) : rng_(rng), s_(s) {}

  std::string node(int depth) {
    if (depth >= s_.max_depth || (depth > 0 && chance(rng_, s_.leaf_bias))) return leaf();
    if (chance(rng_, 35)) return decorator(depth);
    return control(depth);
  }

 private:
  std::string script_value() {
    switch (pick(rng_, 6)) {
      case 0:
        return "x := x + 1";
      case 1:
        return "x := 0";
      case 2:
        return "y := x * 2 - 1";
      case 3:
        return "x += y / 2";
      case 4:
        return "y := " + atom_name(pick(rng_, s_.atoms)) + " && x";
      default:
        return "y := !y";
    }
  }
  std::string script_test() {
    switch (pick(rng_, 5)) {
      case 0:
        return "x == 1";
      case 1:
        return "x &lt; 2 || y";
      case 2:
        return atom_name(pick(rng_, s_.atoms));
      case 3:
        return "!" + atom_name(pick(rng_, s_.atoms)) + " &amp;&amp; x != 3";
      default:
        return "y &gt;= x";
    }
  }
  // Pre/post-condition attributes on some nodes.
  std::string conditions() {
    if (!s_.scripts || !chance(rng_, 25)) return "";
    static const char* pre[] = {"_skipIf", "_successIf", "_failureIf", "_while"};
    static const char* post[] = {"_onSuccess", "_onFailure", "_post", "_onHalted"};
    std::string a;
    if (chance(rng_, 60)) a += std::string(" ") + pre[pick(rng_, 4)] + "=\"" + script_test() + "\"";
    if (chance(rng_, 60))
      a += std::string(" ") + post[pick(rng_, 4)] + "=\"" + script_value() + "\"";
    return a;
  }
  std::string named(const std::string& tag, const std::string& attrs) {
    return "<" + tag + " name=\"n" + std::to_string(counter_++) + "\"" + attrs + conditions();
  }

  std::string leaf() {
    int kind = pick(rng_, s_.scripts ? 12 : 7);
    switch (kind) {
      case 0:
      case 1:
      case 2:
        return named("Action ID=\"Act\"", "") + "/>";
      case 3:
      case 4:
        return named("Condition ID=\"Cond\"", "") + "/>";
      case 5:
        return named("AlwaysSuccess", "") + "/>";
      case 6:
        return named("AlwaysFailure", "") + "/>";
      case 7:
        return named("Script", " code=\"" + script_value() + "\"") + "/>";
      case 8:
        return named("ScriptCondition", " code=\"" + script_test() + "\"") + "/>";
      case 9:
        return named("SetBlackboard",
                     " output_key=\"x\" value=\"" + std::to_string(pick(rng_, 3)) + "\"") +
               "/>";
      case 10:
        if (s_.timers)
          return named("Sleep", " msec=\"" + std::to_string(100 * pick(rng_, 3)) + "\"") + "/>";
        return named("Action ID=\"Act\"", "") + "/>";
      default:
        return named("Action ID=\"Act\"", "") + "/>";
    }
  }

  std::string children(int depth, int count) {
    std::string out;
    for (int i = 0; i < count; ++i) out += node(depth + 1);
    return out;
  }
  std::string wrap(const std::string& tag, const std::string& attrs, int depth, int count) {
    std::string name = tag.substr(0, tag.find(' '));
    return named(tag, attrs) + ">" + children(depth, count) + "</" + name + ">";
  }

  std::string control(int depth) {
    const int many = 1 + pick(rng_, s_.max_children);
    switch (pick(rng_, s_.nav2 ? 12 : 9)) {
      case 0:
        return wrap("Sequence", "", depth, many);
      case 1:
        return wrap("SequenceWithMemory", "", depth, many);
      case 2:
        return wrap("ReactiveSequence", "", depth, many);
      case 3:
        return wrap("Fallback", "", depth, many);
      case 4:
        return wrap("ReactiveFallback", "", depth, many);
      case 5: {
        int n = 1 + pick(rng_, 3);
        std::string attrs = " success_count=\"" +
                            std::to_string(pick(rng_, n + 1) - (chance(rng_, 30) ? n + 1 : 0)) +
                            "\" failure_count=\"" + std::to_string(1 + pick(rng_, n)) + "\"";
        return wrap("Parallel", attrs, depth, n);
      }
      case 6: {
        int n = 1 + pick(rng_, 3);
        return wrap("ParallelAll", " max_failures=\"" + std::to_string(1 + pick(rng_, n)) + "\"",
                    depth, n);
      }
      case 7:
        return wrap("IfThenElse", "", depth, 2 + pick(rng_, 2));
      case 8:
        return wrap("WhileDoElse", "", depth, 2 + pick(rng_, 2));
      case 9:
        return wrap("PipelineSequence", "", depth, many);
      case 10:
        return wrap("RecoveryNode", " number_of_retries=\"" + std::to_string(pick(rng_, 3)) + "\"",
                    depth, 2);
      default:
        return wrap("RoundRobin", "", depth, many);
    }
  }

  std::string decorator(int depth) {
    int kinds = s_.nav2 ? 17 : 11;
    switch (pick(rng_, kinds)) {
      case 0:
        return wrap("Inverter", "", depth, 1);
      case 1:
        return wrap("ForceSuccess", "", depth, 1);
      case 2:
        return wrap("ForceFailure", "", depth, 1);
      case 3:
        return wrap("Repeat", " num_cycles=\"" + std::to_string(cycles()) + "\"", depth, 1);
      case 4:
        return wrap("RetryUntilSuccessful", " num_attempts=\"" + std::to_string(cycles()) + "\"",
                    depth, 1);
      case 5:
        return wrap("KeepRunningUntilFailure", "", depth, 1);
      case 6:
        return wrap("RunOnce", chance(rng_, 50) ? " then_skip=\"false\"" : "", depth, 1);
      case 7:
        if (s_.timers)
          return wrap("Delay", " delay_msec=\"" + std::to_string(100 * pick(rng_, 3)) + "\"", depth,
                      1);
        return wrap("Inverter", "", depth, 1);
      case 8:
        if (s_.timers)
          return wrap("Timeout", " msec=\"" + std::to_string(100 * pick(rng_, 4)) + "\"", depth, 1);
        return wrap("ForceSuccess", "", depth, 1);
      case 9:
        if (s_.scripts)
          return wrap("Precondition",
                      " if=\"" + script_test() + "\" else=\"" +
                          (chance(rng_, 50) ? "FAILURE" : "SKIPPED") + "\"",
                      depth, 1);
        return wrap("ForceFailure", "", depth, 1);
      case 10:
        if (s_.scripts)
          return wrap("BlackboardCheckInt",
                      " value_A=\"{x}\" value_B=\"" + std::to_string(pick(rng_, 2)) +
                          "\" return_on_mismatch=\"" + (chance(rng_, 50) ? "FAILURE" : "RUNNING") +
                          "\"",
                      depth, 1);
        return wrap("Inverter", "", depth, 1);
      case 11:
        return wrap("RateController", " hz=\"10\"", depth, 1);
      case 12:
        return wrap("DistanceController", " distance=\"1.0\"", depth, 1);
      case 13:
        return wrap("GoalUpdatedController", "", depth, 1);
      case 14:
        return wrap("PathLongerOnApproach", "", depth, 1);
      case 15:
        return wrap("SingleTrigger", "", depth, 1);
      default:
        return wrap("GoalUpdater", "", depth, 1);
    }
  }

  int cycles() { return s_.bounded ? pick(rng_, 3) : pick(rng_, 4) - 1; }

  std::mt19937& rng_;
  const ModelShape& s_;
  int counter_ = 0;
};

void bind_leaves(std::mt19937& rng, const ModelShape& s, bt::Tree& tree) {
  for (bt::Node& n : tree.nodes) {
    if (n.kind != bt::NodeKind::Action && n.kind != bt::NodeKind::Condition) continue;
    bt::LeafBehavior& leaf = n.leaf;
    leaf = {};
    leaf.bound = true;
    if (n.kind == bt::NodeKind::Condition) {
      leaf.reads = pick(rng, s.atoms);
      leaf.outcomes = bt::kConditionOutcomes;
      continue;
    }
    leaf.performs = chance(rng, 80) ? pick(rng, s.actions) : -1;
    leaf.gated = chance(rng, 85);
    do {
      leaf.outcomes = static_cast<bt::StatusMask>(pick(rng, 8) << 1);
    } while (leaf.outcomes == 0);
    if (chance(rng, 40)) {
      bt::Effect e;
      e.index = pick(rng, s.atoms);
      e.value = chance(rng, 50);
      leaf.effects.push_back(e);
    }
  }
}

}  // namespace

bool random_model(std::mt19937& rng, const ModelShape& shape, RandomModel& out, std::string& why) {
  out.policy = policy_text(rng, shape);
  auto set = logic::parse_policy_text(out.policy, "random.policy");
  if (!set.ok()) {
    why = "policy text does not parse:\n" + out.policy;
    for (const auto& d : set.diagnostics) why += "\n" + logic::format(d);
    return false;
  }
  out.policies = std::make_unique<logic::PolicySet>(*set.value);
  TreeWriter writer(rng, shape);
  out.xml = "<root BTCPP_format=\"4\"><BehaviorTree ID=\"T\">" + writer.node(0) +
            "</BehaviorTree></root>";
  auto doc = bt::load_xml_text(out.xml, "random.xml");
  if (!doc.ok()) {
    why = "tree does not load:\n" + out.xml;
    for (const auto& d : doc.diagnostics) why += "\n" + logic::format(d);
    return false;
  }
  bt::BuildOptions options;
  options.symbols = out.policies.get();
  auto tree = bt::build_tree(*doc.value, options);
  if (!tree.ok()) {
    why = "tree does not build:\n" + out.xml;
    for (const auto& d : tree.diagnostics) why += "\n" + logic::format(d);
    return false;
  }
  out.tree = *tree.value;
  bind_leaves(rng, shape, out.tree);
  return true;
}

bt::Status RandomOracle::leaf_outcome(int, bt::StatusMask allowed) {
  std::vector<bt::Status> options;
  for (bt::Status s : {bt::Status::Running, bt::Status::Success, bt::Status::Failure}) {
    if (bt::contains(allowed, s)) options.push_back(s);
  }
  return options[static_cast<std::size_t>(pick(rng_, static_cast<int>(options.size())))];
}

bool RandomOracle::gate_open(int) {
  return chance(rng_, 50);
}

logic::Valuation random_facts(std::mt19937& rng, std::size_t atoms) {
  logic::Valuation v(atoms);
  for (std::size_t a = 0; a < atoms; ++a) v[a] = chance(rng, 50);
  return v;
}

}  // namespace pdbt::symbolic_test
