// Document -> Tree: SubTree inlining, kind resolution, ports, scripts, state layout.
#include "builder.hpp"

#include <algorithm>

#include "pdbt/logic/suggest.hpp"

namespace pdbt::bt {

const Port* Node::port(const std::string& port_name) const {
  for (const auto& p : ports) {
    if (p.name == port_name) return &p;
  }
  return nullptr;
}

std::optional<int> Tree::find_path(const std::string& p) const {
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    if (nodes[i].path == p) return static_cast<int>(i);
  }
  return std::nullopt;
}

std::optional<int> Tree::find_key(const std::string& key) const {
  for (std::size_t i = 0; i < keys.size(); ++i) {
    if (keys[i] == key) return static_cast<int>(i);
  }
  return std::nullopt;
}

namespace detail {
namespace {

constexpr int kMaxDepth = 64;
// SubTree instances are copies, so a small file can describe an exponential tree (a tree used
// twice, which uses another twice, ...); the expansion stops at this many nodes.
constexpr std::size_t kMaxNodes = 200'000;

const char* const kPreNames[] = {"_failureIf", "_successIf", "_skipIf", "_while"};
const char* const kPostNames[] = {"_onHalted", "_onFailure", "_onSuccess", "_post"};

}  // namespace

bool is_blackboard_pointer(const std::string& raw, std::string& key) {
  auto first = raw.find_first_not_of(' ');
  auto last = raw.find_last_not_of(' ');
  if (first == std::string::npos || last - first + 1 < 3 || raw[first] != '{' || raw[last] != '}')
    return false;
  key = raw.substr(first + 1, last - first - 1);
  return true;
}

Builder::Builder(const Document& doc, const BuildOptions& options,
                 std::vector<logic::Diagnostic>& diags)
    : doc_(doc), options_(options), diags_(diags) {}

void Builder::error(const char* code, const logic::SourceLocation& at, std::string message,
                    std::string suggestion) {
  diags_.push_back({logic::Severity::Error, at, std::move(message), std::move(suggestion), code});
}

void Builder::warning(const char* code, const logic::SourceLocation& at, std::string message) {
  diags_.push_back({logic::Severity::Warning, at, std::move(message), {}, code});
}

std::int32_t Builder::literal_value(const std::string& text) {
  if (text == "true") return 1;
  if (text == "false") return 0;
  for (const auto& [name, value] : options_.enums) {
    if (name == text) return value;
  }
  try {
    std::size_t used = 0;
    long v = std::stol(text, &used);
    if (used == text.size()) return static_cast<std::int32_t>(v);
  } catch (...) {
  }
  return intern(text);
}

std::int32_t Builder::intern(const std::string& text) {
  auto& strings = tree_->strings;
  auto it = std::find(strings.begin(), strings.end(), text);
  if (it == strings.end()) {
    strings.push_back(text);
    it = strings.end() - 1;
  }
  return Tree::kStringBase + static_cast<std::int32_t>(it - strings.begin());
}

namespace {
// BT.CPP 4.10 never autoremaps a private key (one that starts with '_'): it stays the
// SubTree's own (Blackboard::getEntry, createEntryImpl).
bool autoremaps(const Scope& scope, const std::string& key) {
  return scope.autoremap && scope.parent && !(!key.empty() && key[0] == '_');
}
}  // namespace

Binding& Builder::lookup(Scope& scope, const std::string& key) {
  if (!key.empty() && key[0] == '@') return lookup(root_, key.substr(1));
  auto it = scope.keys.find(key);
  if (it != scope.keys.end()) return it->second;
  if (autoremaps(scope, key)) return lookup(*scope.parent, key);
  Binding b;
  b.slot = static_cast<int>(tree_->keys.size());
  tree_->keys.push_back(scope.prefix + key);
  tree_->key_init.push_back(0);
  return scope.keys.emplace(key, b).first->second;
}

int Builder::slot_of(Scope& scope, const std::string& key) {
  Binding& b = lookup(scope, key);
  if (b.slot < 0) {
    // A literal remapping read as a value: it becomes a local entry holding the literal.
    b.slot = static_cast<int>(tree_->keys.size());
    tree_->keys.push_back(scope.prefix + key);
    tree_->key_init.push_back(literal_value(b.value));
    literal_slots_[b.slot] = b.value;
  }
  return b.slot;
}

bool Builder::owns_entry(const Scope& scope, const std::string& key) const {
  if (!key.empty() && key[0] == '@') return false;
  auto it = scope.keys.find(key);
  if (it == scope.keys.end()) return !autoremaps(scope, key);
  const Binding& b = it->second;
  return b.literal ||
         (b.slot >= 0 && tree_->keys[static_cast<std::size_t>(b.slot)] == scope.prefix + key);
}

Port Builder::resolve_port(Scope& scope, const std::string& name, const std::string& raw) {
  Port port;
  port.name = name;
  port.raw = raw;
  std::string key;
  if (raw == "{=}" || raw == "=") key = name;
  if (!key.empty() || is_blackboard_pointer(raw, key)) {
    const Binding& b = lookup(scope, key);
    if (b.literal) {
      port.value = b.value;
    } else {
      port.is_key = true;
      port.slot = b.slot;
    }
  } else {
    port.value = raw;
  }
  return port;
}

int Builder::compile(Scope& scope, const std::string& text, const logic::SourceLocation& at) {
  ScriptEnvironment env;
  env.resolve = [&](std::string_view name, ScriptSymbol& out, std::string&) {
    for (const auto& [enum_name, value] : options_.enums) {
      if (enum_name == name) {
        out = {ScriptSymbol::Constant, value};
        return true;
      }
    }
    if (options_.symbols) {
      if (auto atom = options_.symbols->find_atom(name)) {
        out = {ScriptSymbol::Fact, *atom};
        return true;
      }
    }
    out = {ScriptSymbol::Key, slot_of(scope, std::string(name))};
    return true;
  };
  env.intern = [&](std::string_view literal) { return intern(std::string(literal)); };
  auto result = compile_script(text, at, env);
  diags_.insert(diags_.end(), result.diagnostics.begin(), result.diagnostics.end());
  if (!result.ok()) return -1;
  tree_->scripts.push_back(std::move(*result.value));
  return static_cast<int>(tree_->scripts.size() - 1);
}

void Builder::classify(const Element& e, Node& node) {
  std::string type = e.tag;
  bool generic =
      e.tag == "Action" || e.tag == "Condition" || e.tag == "Control" || e.tag == "Decorator";
  if (generic) {
    const std::string* id = e.attribute("ID");
    if (!id)
      return error(codes::kTreeStructure, e.location, "<" + e.tag + "> without an ID attribute");
    type = *id;
  }
  node.id = type;
  if (auto kind = builtin_kind(type, doc_.format)) {
    node.kind = *kind;
    return;
  }
  if (const NodeModel* model = doc_.find_model(type); !model && doc_.find_tree(type)) {
    // BT.CPP registers a BehaviorTree under no node name: "Node not recognized".
    return error(codes::kTreeUnknownNode, e.location,
                 "'" + type +
                     "' names a BehaviorTree, not a node; BT.CPP does not recognize it "
                     "here: include the tree with <SubTree ID=\"" +
                     type + "\"/>");
  }
  if (const NodeModel* model = doc_.find_model(type)) {
    if (model->category == "Condition") {
      node.kind = NodeKind::Condition;
      node.leaf.outcomes = kConditionOutcomes;
    } else if (model->category == "Control" || model->category == "Decorator") {
      node.kind = NodeKind::OpaqueControl;
      warning(codes::kLintOpaqueNode, e.location,
              "'" + type + "' is a custom " + model->category +
                  " pdbt has no semantics for: it is treated as an opaque leaf and its "
                  "children are never ticked");
    } else {
      node.kind = NodeKind::Action;
    }
    return;
  }
  std::string near = logic::closest_name(type, builtin_names());
  bool case_only = !near.empty() && logic::edit_distance(type, near) == 0;
  if (!e.children.empty() || case_only) {
    std::string hint = near.empty() && !e.children.empty()
                           ? " (a control or decorator pdbt does not know: declare it in a "
                             "<TreeNodesModel> to load it as an opaque node)"
                           : "";
    return error(codes::kTreeUnknownNode, e.location, "unknown node '" + type + "'" + hint, near);
  }
  node.kind = generic && e.tag == "Condition" ? NodeKind::Condition : NodeKind::Action;
  if (node.kind == NodeKind::Condition) node.leaf.outcomes = kConditionOutcomes;
  node.declared = false;
}

// BT.CPP 4.10 looks up each child tag of a ReactiveSequence among the registered node names
// (to count its async children); the explicit form's tags <Action ID=...>, <Condition ID=...>
// are none, so it refuses the tree ("Unknown node type").
void Builder::check_reactive_children(const Element& e) {
  if (doc_.format < 4) return;
  for (const Element& child : e.children) {
    if (child.tag == "Action" || child.tag == "Condition" || child.tag == "Control" ||
        child.tag == "Decorator")
      error(codes::kTreeUnknownNode, child.location,
            "<" + child.tag +
                " ID=...> under a ReactiveSequence: BT.CPP 4.10 checks these children by tag "
                "and refuses it (\"Unknown node type: " +
                child.tag + "\"); write the ID as the tag");
  }
}

void Builder::read_attributes(const Element& e, Scope& scope, Node& node) {
  for (const auto& [key, value] : e.attributes) {
    if (key == "name") {
      node.name = value;
      continue;
    }
    if (key == "ID" || key == "_autoremap" || key == "__autoremap" ||
        key == "__shared_blackboard" || key == "_uid" || key == "_fullpath" ||
        key == "_description")
      continue;
    bool condition_attr = false;
    for (int i = 0; i < 4; ++i) {
      if (key == kPreNames[i]) {
        node.pre[static_cast<std::size_t>(i)] = compile(scope, value, e.location);
        condition_attr = true;
      } else if (key == kPostNames[i]) {
        node.post[static_cast<std::size_t>(i)] = compile(scope, value, e.location);
        condition_attr = true;
      }
    }
    if (condition_attr) continue;
    if (node.kind == NodeKind::SubTree) continue;  // remapping, handled by remap_subtree
    node.ports.push_back(resolve_port(scope, key, value));
  }
}

void Builder::remap_subtree(const Element& e, Scope& parent, Scope& child) {
  bool v3 = doc_.format == 3;
  for (const auto& [key, value] : e.attributes) {
    if (key == "ID" || key == "name" || key[0] == '_') {
      if ((key == "_autoremap" || key == "__autoremap" || key == "__shared_blackboard") &&
          (value == "true" || value == "1"))
        child.autoremap = true;
      continue;
    }
    std::string parent_key;
    bool is_key = is_blackboard_pointer(value, parent_key);
    if (value == "{=}" || value == "=") {
      parent_key = key;
      is_key = true;
    }
    if (v3 && e.tag == "SubTree" && !is_key) {
      parent_key = value;  // v3 SubTree: the value is the parent's key
      is_key = true;
    }
    if (is_key) {
      child.keys[key] = lookup(parent, parent_key);
    } else {
      Binding b;
      b.literal = true;
      b.value = value;
      child.keys[key] = b;
    }
  }
}

int Builder::expand_subtree(const Element& e, Scope& scope, int self, int depth) {
  Node& node = tree_->nodes[static_cast<std::size_t>(self)];
  const TreeDefinition* def = doc_.find_tree(node.id);
  if (!def) {
    warning(codes::kLintUndefinedSubtree, e.location,
            "SubTree '" + node.id + "' is not defined: it is treated as an opaque leaf");
    node.kind = NodeKind::Action;
    node.declared = false;
    return self;
  }
  if (std::find(subtree_stack_.begin(), subtree_stack_.end(), node.id) != subtree_stack_.end()) {
    error(codes::kTreeRecursiveSubtree, e.location, "SubTree '" + node.id + "' includes itself");
    return self;
  }
  auto child = std::make_unique<Scope>();
  child->parent = &scope;
  child->prefix = node.id + "#" + std::to_string(++instance_count_[node.id]) + "/";
  remap_subtree(e, scope, *child);
  subtree_stack_.push_back(node.id);
  expand(def->root, *child, self, def->id, depth + 1);
  subtree_stack_.pop_back();
  scopes_.push_back(std::move(child));
  return self;
}

int Builder::expand(const Element& e, Scope& scope, int parent, const std::string& tree_id,
                    int depth) {
  if (depth > kMaxDepth) {
    error(codes::kTreeStructure, e.location,
          "tree nested more than " + std::to_string(kMaxDepth) + " levels deep");
    return -1;
  }
  if (tree_->nodes.size() >= kMaxNodes) {
    if (!too_large_reported_) {
      error(codes::kTreeTooLarge, e.location,
            "the tree expands to more than " + std::to_string(kMaxNodes) +
                " nodes (the node cap; every SubTree use is a copy of its tree)");
    }
    too_large_reported_ = true;
    return -1;
  }
  int self = static_cast<int>(tree_->nodes.size());
  tree_->nodes.emplace_back();
  children_.emplace_back();
  segments_.emplace_back();
  {
    Node& node = tree_->nodes.back();
    node.parent = parent;
    node.location = e.location;
    node.tree = tree_id;
    if (e.tag == "SubTree" || e.tag == "SubTreePlus") {
      node.kind = NodeKind::SubTree;
      const std::string* id = e.attribute("ID");
      if (!id) error(codes::kTreeStructure, e.location, "<SubTree> without an ID attribute");
      node.id = id ? *id : "?";
    } else {
      const std::size_t before = diags_.size();
      classify(e, node);
      if (node.kind == NodeKind::ReactiveSequence) check_reactive_children(e);
      for (std::size_t i = before; i < diags_.size(); ++i) {
        if (diags_[i].severity == logic::Severity::Error) return self;  // reported; skip the rest
      }
    }
    read_attributes(e, scope, node);
  }
  // The path segment: the name, else the ID; siblings with the same label get "[index]".
  Node& node = tree_->nodes[static_cast<std::size_t>(self)];
  std::string label = node.name.empty() ? node.id : node.name;
  std::replace(label.begin(), label.end(), '/', '_');
  segments_[static_cast<std::size_t>(self)] = std::move(label);
  if (parent >= 0) children_[static_cast<std::size_t>(parent)].push_back(self);

  if (node.kind == NodeKind::SubTree) {
    if (!e.children.empty())
      error(codes::kTreeStructure, e.location, "<SubTree> must not have children");
    return expand_subtree(e, scope, self, depth);
  }
  const KindInfo& info = kind_info(node.kind);
  int count = static_cast<int>(e.children.size());
  if (node.kind != NodeKind::OpaqueControl) {
    if (count < info.min_children || (info.max_children >= 0 && count > info.max_children)) {
      std::string expected =
          info.min_children == info.max_children ? std::to_string(info.min_children)
          : info.max_children < 0
              ? "at least " + std::to_string(info.min_children)
              : std::to_string(info.min_children) + " or " + std::to_string(info.max_children);
      error(codes::kTreeStructure, e.location,
            "'" + node.id + "' needs " + expected + " child" + (expected == "1" ? "" : "ren") +
                ", has " + std::to_string(count));
    }
  }
  parse_params(*this, scope, tree_->nodes[static_cast<std::size_t>(self)]);
  if (node.kind == NodeKind::OpaqueControl) return self;  // children are never ticked
  // Labels that repeat among siblings get their child index.
  std::map<std::string, int> seen;
  for (const auto& c : e.children) {
    const std::string* n = c.attribute("name");
    const std::string* id = c.attribute("ID");
    std::string l = n && !n->empty() ? *n
                    : (id && (c.tag == "Action" || c.tag == "Condition" || c.tag == "SubTree" ||
                              c.tag == "Control" || c.tag == "Decorator" || c.tag == "SubTreePlus"))
                        ? *id
                        : c.tag;
    ++seen[l];
  }
  for (std::size_t i = 0; i < e.children.size(); ++i) {
    int child = expand(e.children[i], scope, self, tree_id, depth + 1);
    if (child < 0) continue;
    Node& cn = tree_->nodes[static_cast<std::size_t>(child)];
    std::string l = cn.name.empty() ? cn.id : cn.name;
    if (seen[l] > 1) segments_[static_cast<std::size_t>(child)] += "[" + std::to_string(i) + "]";
  }
  return self;
}

// Parents come before their children in the node list, so one pass joins every path.
void Builder::join_paths(const std::string& main_id) {
  for (std::size_t i = 0; i < tree_->nodes.size(); ++i) {
    Node& node = tree_->nodes[i];
    const std::string& above =
        node.parent < 0 ? main_id : tree_->nodes[static_cast<std::size_t>(node.parent)].path;
    node.path = above + "/" + segments_[i];
  }
}

bool Builder::build(Tree& tree) {
  tree_ = &tree;
  tree.format = doc_.format;
  tree.tick_period_ms = options_.tick_period_ms;
  tree.nav2 = options_.nav2;
  tree.enums = options_.enums;
  for (const auto& [key, init] : options_.root_keys) {
    Binding b;
    b.slot = static_cast<int>(tree.keys.size());
    tree.keys.push_back(key);
    tree.key_init.push_back(init);
    root_.keys[key] = b;
  }
  const TreeDefinition* main = doc_.main();
  if (!main && doc_.trees.size() > 1) {
    std::string ids;
    for (const auto& t : doc_.trees) ids += (ids.empty() ? "" : ", ") + t.id;
    error(codes::kTreeNoTree, {doc_.file, 1, 1},
          "the document defines " + std::to_string(doc_.trees.size()) +
              " BehaviorTrees and no main_tree_to_execute; BT.CPP 4.10 refuses to choose one "
              "(\"[main_tree_to_execute] was not specified correctly\"); its trees: " +
              ids + " (a mission names one with \"main_tree\")");
    return false;
  }
  if (!main) {
    error(codes::kTreeNoTree, {doc_.file, 1, 1}, "the document has no tree to execute");
    return false;
  }
  subtree_stack_.push_back(main->id);
  expand(main->root, root_, -1, main->id, 0);
  if (logic::has_errors(diags_)) return false;
  join_paths(main->id);
  // Flatten children and lay out the state.
  tree.status_words = static_cast<int>(tree.nodes.size());
  int memory = tree.status_words;
  for (std::size_t i = 0; i < tree.nodes.size(); ++i) {
    Node& n = tree.nodes[i];
    n.first_child = static_cast<int>(tree.child_ids.size());
    n.child_count = static_cast<int>(children_[i].size());
    tree.child_ids.insert(tree.child_ids.end(), children_[i].begin(), children_[i].end());
    n.memory = memory;
    memory += memory_words(n.kind, n.child_count);
    if (is_nav2_gated(n.kind)) n.params[0] = tree.gate_count++;
  }
  tree.memory_words = memory - tree.status_words;
  type_slots();
  set_tick_mode(tree, options_.tick_mode);
  return true;
}

}  // namespace detail

logic::Result<Tree> build_tree(const Document& document, const BuildOptions& options) {
  logic::Result<Tree> result;
  Tree tree;
  detail::Builder builder(document, options, result.diagnostics);
  if (builder.build(tree)) result.value = std::move(tree);
  return result;
}

}  // namespace pdbt::bt
