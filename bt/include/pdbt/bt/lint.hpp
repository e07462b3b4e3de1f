#pragma once
// `pdbt lint`: static checks of a behavior tree, optionally against a mission.
// Every finding has a rule name, a located diagnostic and, where it helps, a suggestion.
//   load             the tree does not load or build (unknown nodes, child counts, scripts)
//   undefined-subtree, unbound-leaf, unmatched-binding   (from building and binding)
//   unread-key       a blackboard entry written but never read (suggests a similar read key)
//   unwritten-key    a blackboard entry read but never written (suggests a similar written key)
//   endless-loop     Repeat/Retry with -1 over a child that cannot return RUNNING: in format 3
//                    the tick never ends; in format 4 it loops one cycle per tick forever
//   reactive-running a ReactiveSequence/ReactiveFallback with two children that can be RUNNING
//   unreachable      children that can never be ticked (after a child of a Fallback that never
//                    fails, of a Sequence that never succeeds)
//   ungated-action   an action node performs a policy action but is not gated
#include <string>
#include <vector>

#include "pdbt/bt/document.hpp"
#include "pdbt/bt/tree.hpp"
#include "pdbt/logic/diagnostic.hpp"
#include "pdbt/logic/policy_set.hpp"

namespace pdbt::bt {

struct LintFinding {
  std::string rule;
  logic::Diagnostic diagnostic;
};

/// The rule a diagnostic reports under: NAME for a "lint/NAME" code, "load" for any other
/// (the loader's errors), so loaders and lint_tree share one spelling of each rule.
std::string lint_rule(const logic::Diagnostic& diagnostic);

struct LintOptions {
  const logic::PolicySet* policies = nullptr;  // with a mission: gated nodes can always fail
  /// Extra node models (e.g. Nav2's nav2_tree_nodes.xml) for port directions.
  const std::vector<NodeModel>* models = nullptr;
  /// Blackboard slots that the mission owns (its variables): not reported as unread/unwritten.
  int mission_keys = 0;
};

/// Checks a built tree. `document` gives the TreeNodesModel port directions.
std::vector<LintFinding> lint_tree(const Document& document, const Tree& tree,
                                   const LintOptions& options);

}  // namespace pdbt::bt
