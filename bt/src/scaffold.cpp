// The text of `pdbt init`'s mission: the guesses of scaffold_guess.cpp as bindings, with the
// comment keys that tell the user what each guess rests on and what is left to decide.
#include <cctype>
#include <nlohmann/json.hpp>
#include <string>

#include "pdbt/bt/scaffold.hpp"

namespace pdbt::bt {
namespace {

using Json = nlohmann::ordered_json;

// One line for an object or array: `{ "k": v, ... }`, `["a", "b"]`.
std::string inline_json(const Json& value) {
  if (value.is_object()) {
    std::string out = "{ ";
    bool first = true;
    for (const auto& [key, item] : value.items()) {
      out += (first ? "" : ", ") + Json(key).dump() + ": " + inline_json(item);
      first = false;
    }
    return out + " }";
  }
  if (value.is_array()) {
    std::string out = "[";
    for (std::size_t i = 0; i < value.size(); ++i) out += (i ? ", " : "") + inline_json(value[i]);
    return out + "]";
  }
  return value.dump(-1, ' ', false, Json::error_handler_t::replace);
}

// The top-level object, one key per line, each member of an object or array on its own line.
std::string write_mission(const Json& mission) {
  std::string out = "{\n";
  std::size_t index = 0;
  for (const auto& [key, value] : mission.items()) {
    out += "  " + Json(key).dump() + ": ";
    bool nested = (value.is_object() || value.is_array()) && !value.empty();
    if (!nested) {
      out += inline_json(value);
    } else if (value.is_object()) {
      out += "{\n";
      std::size_t member = 0;
      for (const auto& [name, item] : value.items()) {
        out += "    " + Json(name).dump() + ": " + inline_json(item);
        out += ++member < value.size() ? ",\n" : "\n";
      }
      out += "  }";
    } else {
      out += "[\n";
      for (std::size_t i = 0; i < value.size(); ++i)
        out += "    " + inline_json(value[i]) + (i + 1 < value.size() ? ",\n" : "\n");
      out += "  ]";
    }
    out += ++index < mission.size() ? ",\n" : "\n";
  }
  return out + "}\n";
}

// `doorOpen` for IsDoorOpen: the name an atom for the condition would have.
std::string atom_name_for(const std::string& id) {
  auto words = identifier_words(id);
  std::size_t first = words.size() > 1 && words[0] == "is" ? 1 : 0;
  std::string name;
  for (std::size_t i = first; i < words.size(); ++i) {
    std::string word = words[i];
    if (i > first && !word.empty()) word[0] = static_cast<char>(std::toupper(word[0]));
    name += word;
  }
  return name.empty() ? id : name;
}

std::string action_list(const logic::PolicySet* policies) {
  std::string list;
  if (!policies) return list;
  for (const auto& action : policies->actions) list += (list.empty() ? "" : ", ") + action.name;
  return list;
}

Json binding(const LeafGuess& guess, const logic::PolicySet* policies) {
  std::string what = (guess.condition ? "condition (" : "action (") + guess.category_source + ")";
  Json b;
  if (!guess.reads.empty()) {
    b["//"] = what +
              ": SUCCESS exactly when the atom holds; check that it is the fact the node "
              "tests";
    b["reads"] = guess.reads;
  } else if (guess.condition) {
    b["//"] = what + ": either outcome; to tie it to a fact, declare an atom for it in the " +
              "policy file and write \"reads\": \"" + atom_name_for(guess.id) +
              "\" instead of \"outcomes\"";
    b["outcomes"] = {"SUCCESS", "FAILURE"};
  } else if (!guess.performs.empty()) {
    b["//"] = what + " that mentions the policy action '" + guess.performs +
              "': gated by the policies; narrow \"outcomes\" to what it can return, add "
              "\"effects\" for what it changes";
    b["performs"] = guess.performs;
    b["outcomes"] = {"SUCCESS", "FAILURE", "RUNNING"};
  } else {
    std::string actions = action_list(policies);
    b["//"] = what + ": any outcome; " +
              (actions.empty() ? "" : "add \"performs\" (" + actions + ") if it performs one, ") +
              "narrow \"outcomes\", add \"effects\" for what it changes";
    b["outcomes"] = {"SUCCESS", "FAILURE", "RUNNING"};
  }
  return b;
}

Json top_comment(const ScaffoldRequest& request) {
  Json lines = Json::array();
  lines.push_back("Scaffolded by `pdbt init` from " + request.tree_path +
                  ": a first mission, to edit (docs/mission-format.md).");
  lines.push_back(
      "bindings: one per leaf ID, guessed; each \"//\" says from what and what to check.");
  if (request.policies)
    lines.push_back(
        "environment: how each policy atom may change from tick to tick: free, "
        "sticky, fixed, operator or never.");
  lines.push_back(
      "properties: add the mission's own (docs/verification.md); the built-in "
      "properties are on.");
  lines.push_back("tick_period_ms, repeat, obligation_deadline: the defaults; set your own.");
  return lines;
}

}  // namespace

std::string scaffold_mission(const ScaffoldRequest& request) {
  Json mission;
  mission["//"] = top_comment(request);
  if (request.policies) mission["policies"] = request.policies_path;
  mission["tree"] = request.tree_path;
  if (!request.main_tree.empty()) mission["main_tree"] = request.main_tree;
  mission["tick_period_ms"] = 100;
  mission["repeat"] = false;
  mission["obligation_deadline"] = 5;
  Json bindings = Json::object();
  for (const auto& guess : guess_leaves(request))
    bindings[guess.id] = binding(guess, request.policies);
  mission["bindings"] = bindings;
  if (request.policies) {
    Json environment = Json::object();
    for (const auto& atom : request.policies->atoms) environment[atom.name] = "free";
    mission["environment"] = environment;
  }
  Json example = Json::object();
  example["//"] = "an example, to keep or replace: some run ends with the tree's SUCCESS";
  example["name"] = "tree-can-succeed";
  example["reachable"] = "status(root) == SUCCESS";
  mission["properties"] = Json::array({example});
  mission["builtin_properties"] = {{"prohibition-respected", true},
                                   {"obligation-discharged", true},
                                   {"no-reachable-conflict", true},
                                   {"tick-terminates", true}};
  return write_mission(mission);
}

}  // namespace pdbt::bt
