#include "pdbt/bt/dot.hpp"

#include <sstream>

#include "pdbt/logic/markup.hpp"

namespace pdbt::bt {
namespace {

const char* symbol(NodeKind kind) {
  switch (kind) {
    case NodeKind::Sequence:
      return "→";
    case NodeKind::SequenceWithMemory:
      return "→*";
    case NodeKind::ReactiveSequence:
      return "⟳→";
    case NodeKind::Fallback:
      return "?";
    case NodeKind::ReactiveFallback:
      return "⟳?";
    case NodeKind::Parallel:
    case NodeKind::ParallelAll:
      return "⇉";
    case NodeKind::PipelineSequence:
      return "→|";
    case NodeKind::AsyncSequence:
      return "→~";
    case NodeKind::AsyncFallback:
      return "?~";
    case NodeKind::Switch2:
    case NodeKind::Switch3:
    case NodeKind::Switch4:
    case NodeKind::Switch5:
    case NodeKind::Switch6:
      return "≡";
    case NodeKind::TryCatch:
      return "↯";
    case NodeKind::IfThenElse:
    case NodeKind::WhileDoElse:
    case NodeKind::RecoveryNode:
    case NodeKind::RoundRobin:
    case NodeKind::Inverter:
    case NodeKind::ForceSuccess:
    case NodeKind::ForceFailure:
    case NodeKind::Repeat:
    case NodeKind::RetryUntilSuccessful:
    case NodeKind::KeepRunningUntilFailure:
    case NodeKind::RunOnce:
    case NodeKind::Delay:
    case NodeKind::Timeout:
    case NodeKind::Precondition:
    case NodeKind::SubTree:
    case NodeKind::BlackboardCheck:
    case NodeKind::LoopInt:
    case NodeKind::LoopDouble:
    case NodeKind::LoopString:
    case NodeKind::LoopBool:
    case NodeKind::SkipUnlessUpdated:
    case NodeKind::WaitValueUpdate:
    case NodeKind::WasEntryUpdated:
    case NodeKind::UnsetBlackboard:
    case NodeKind::RateController:
    case NodeKind::DistanceController:
    case NodeKind::SpeedController:
    case NodeKind::GoalUpdatedController:
    case NodeKind::GoalUpdater:
    case NodeKind::PathLongerOnApproach:
    case NodeKind::SingleTrigger:
    case NodeKind::AlwaysSuccess:
    case NodeKind::AlwaysFailure:
    case NodeKind::Script:
    case NodeKind::ScriptCondition:
    case NodeKind::SetBlackboard:
    case NodeKind::Sleep:
    case NodeKind::Action:
    case NodeKind::Condition:
    case NodeKind::OpaqueControl:
      break;
  }
  return "";
}

std::string shape(const Node& n) {
  switch (kind_info(n.kind).category) {
    case NodeCategory::Control:
      return n.kind == NodeKind::OpaqueControl ? "shape=box, style=\"dashed\"" : "shape=box";
    case NodeCategory::Decorator:
      return "shape=hexagon";
    case NodeCategory::SubTree:
      return n.child_count ? "shape=tab" : "shape=tab, style=\"dashed\"";
    case NodeCategory::Condition:
      return "shape=ellipse";
    case NodeCategory::Action:
      break;
  }
  if (n.kind == NodeKind::Condition) return "shape=ellipse";
  return "shape=box, style=\"rounded\"";
}

}  // namespace

std::string to_dot(const Tree& tree, const logic::PolicySet* policies) {
  std::ostringstream out;
  out << "digraph \"" << logic::dot_escape(tree.nodes.empty() ? "tree" : tree.nodes[0].tree)
      << "\" {\n"
      << "  graph [rankdir=TB, ordering=out, fontname=\"Helvetica\"];\n"
      << "  node [fontname=\"Helvetica\", fontsize=10];\n";
  for (std::size_t i = 0; i < tree.nodes.size(); ++i) {
    const Node& n = tree.nodes[i];
    std::string label = symbol(n.kind);
    std::string title = n.name.empty() ? n.id : n.name;
    if (n.kind == NodeKind::SubTree ||
        (!n.name.empty() && n.name != n.id && kind_info(n.kind).category != NodeCategory::Control))
      title = n.name.empty() ? n.id : n.name + "\\n(" + n.id + ")";
    label = label.empty() ? logic::dot_escape(title) : label + " " + logic::dot_escape(title);
    std::string attrs = shape(n);
    if (n.leaf.performs >= 0) {
      std::string action = policies
                               ? policies->actions[static_cast<std::size_t>(n.leaf.performs)].name
                               : "action #" + std::to_string(n.leaf.performs);
      if (n.leaf.gated) {
        label += "\\n[gated: " + logic::dot_escape(action) + "]";
        attrs += ", style=\"rounded,filled\", fillcolor=\"#d8ecff\"";
      } else {
        label += "\\n[UNGATED: " + logic::dot_escape(action) + "]";
        attrs += ", style=\"rounded,dashed\", color=\"#c00000\"";
      }
    } else if (n.leaf.reads >= 0 && policies) {
      label += "\\n[reads " +
               logic::dot_escape(policies->atoms[static_cast<std::size_t>(n.leaf.reads)].name) +
               "]";
    }
    out << "  n" << i << " [label=\"" << label << "\", " << attrs << ", tooltip=\""
        << logic::dot_escape(n.path) << "\"];\n";
  }
  for (std::size_t i = 0; i < tree.nodes.size(); ++i) {
    for (int c : tree.children(static_cast<int>(i))) out << "  n" << i << " -> n" << c << ";\n";
  }
  out << "}\n";
  return out.str();
}

}  // namespace pdbt::bt
