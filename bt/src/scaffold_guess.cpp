// The guesses of `pdbt init`: which leaves are conditions, the atom a condition reads, the action
// a leaf performs. Names are compared by their words, so spelling conventions do not matter.
#include <cctype>
#include <map>

#include "pdbt/bt/scaffold.hpp"

namespace pdbt::bt {
namespace {

bool bindable(const Node& n) {
  return n.child_count == 0 && (n.kind == NodeKind::Action || n.kind == NodeKind::Condition ||
                                n.kind == NodeKind::OpaqueControl);
}

std::string joined(const std::vector<std::string>& words, std::size_t from = 0) {
  std::string out;
  for (std::size_t i = from; i < words.size(); ++i) out += words[i];
  return out;
}

// True when some run of consecutive words of `text` spells `key`.
bool mentions(const std::string& text, const std::string& key) {
  auto words = identifier_words(text);
  for (std::size_t first = 0; first < words.size(); ++first) {
    std::string run;
    for (std::size_t last = first; last < words.size() && run.size() < key.size(); ++last) {
      run += words[last];
      if (run == key) return true;
    }
  }
  return false;
}

const NodeModel* find_model(const ScaffoldRequest& request, const std::string& id) {
  if (const NodeModel* model = request.document->find_model(id)) return model;
  if (!request.models) return nullptr;
  for (const auto& model : *request.models) {
    if (model.id == id) return &model;
  }
  return nullptr;
}

void classify(const ScaffoldRequest& request, const Node& node, LeafGuess& guess) {
  if (const NodeModel* model = find_model(request, node.id)) {
    guess.condition = model->category == "Condition";
    guess.category_source = "TreeNodesModel " + model->category;
  } else if (node.kind == NodeKind::Condition) {
    guess.condition = true;
    guess.category_source = "<Condition> tag";
  } else {
    guess.category_source = "no TreeNodesModel entry";
  }
}

// The atom spelt like the condition, with or without a leading "is".
std::string atom_read(const logic::PolicySet& policies, const std::string& id) {
  auto words = identifier_words(id);
  std::string whole = joined(words);
  std::string without_is = words.size() > 1 && words[0] == "is" ? joined(words, 1) : whole;
  for (const auto& atom : policies.atoms) {
    std::string key = joined(identifier_words(atom.name));
    if (key == whole || key == without_is) return atom.name;
  }
  return {};
}

// The longest action that the ID, a port name or a port value of some instance mentions.
std::string action_performed(const logic::PolicySet& policies,
                             const std::vector<const Node*>& instances) {
  std::string best, best_key;
  for (const auto& action : policies.actions) {
    std::string key = joined(identifier_words(action.name));
    if (key.size() <= best_key.size()) continue;
    bool found = false;
    for (const Node* node : instances) {
      found = found || mentions(node->id, key);
      for (const auto& port : node->ports)
        found = found || mentions(port.name, key) || mentions(port.raw, key);
    }
    if (found) {
      best = action.name;
      best_key = key;
    }
  }
  return best;
}

}  // namespace

std::vector<std::string> identifier_words(const std::string& text) {
  std::vector<std::string> words;
  std::string word;
  auto flush = [&] {
    if (!word.empty()) words.push_back(word);
    word.clear();
  };
  auto at = [&](std::size_t i) { return static_cast<unsigned char>(text[i]); };
  for (std::size_t i = 0; i < text.size(); ++i) {
    unsigned char c = at(i);
    if (!std::isalnum(c)) {
      flush();
      continue;
    }
    bool upper = std::isupper(c) != 0;
    bool after_lower = i > 0 && (std::islower(at(i - 1)) || std::isdigit(at(i - 1)));
    bool ends_acronym =
        i > 0 && std::isupper(at(i - 1)) && i + 1 < text.size() && std::islower(at(i + 1));
    bool digit_edge = i > 0 && std::isalpha(at(i - 1)) && std::isdigit(c);
    if ((upper && (after_lower || ends_acronym)) || digit_edge) flush();
    word += static_cast<char>(std::tolower(c));
  }
  flush();
  return words;
}

std::vector<LeafGuess> guess_leaves(const ScaffoldRequest& request) {
  std::vector<std::string> order;
  std::map<std::string, std::vector<const Node*>> instances;
  for (const Node& node : request.tree->nodes) {
    if (!bindable(node)) continue;
    auto& list = instances[node.id];
    if (list.empty()) order.push_back(node.id);
    list.push_back(&node);
  }
  std::vector<LeafGuess> guesses;
  for (const auto& id : order) {
    LeafGuess guess;
    guess.id = id;
    classify(request, *instances[id].front(), guess);
    if (request.policies && guess.condition) guess.reads = atom_read(*request.policies, id);
    if (request.policies && !guess.condition)
      guess.performs = action_performed(*request.policies, instances[id]);
    guesses.push_back(std::move(guess));
  }
  return guesses;
}

}  // namespace pdbt::bt
