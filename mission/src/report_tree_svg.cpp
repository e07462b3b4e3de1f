#include "pdbt/mission/report_tree_svg.hpp"

#include "pdbt/mission/html.hpp"

namespace pdbt::mission {

namespace {
constexpr int kRow = 26;     // px per node row
constexpr int kIndent = 22;  // px per depth level
constexpr int kBoxWidth = 330;

int depth_of(const bt::Tree& tree, int node) {
  int depth = 0;
  for (int p = tree.nodes[static_cast<std::size_t>(node)].parent; p >= 0;
       p = tree.nodes[static_cast<std::size_t>(p)].parent)
    ++depth;
  return depth;
}

// A short symbol per kind, as BT editors draw them; none for decorators and leaves, whose label
// says what they are. Every kind is listed, so a new kind must choose.
std::string symbol(const bt::Node& node) {
  using K = bt::NodeKind;
  switch (node.kind) {
    case K::Sequence:
    case K::SequenceWithMemory:
    case K::ReactiveSequence:
    case K::PipelineSequence:
    case K::AsyncSequence:
      return "\u2192";
    case K::Fallback:
    case K::ReactiveFallback:
    case K::RecoveryNode:
    case K::RoundRobin:
    case K::AsyncFallback:
      return "?";
    case K::Switch2:
    case K::Switch3:
    case K::Switch4:
    case K::Switch5:
    case K::Switch6:
      return "\u2261";
    case K::TryCatch:
      return "\u21af";
    case K::Parallel:
    case K::ParallelAll:
      return "\u21c9";
    case K::IfThenElse:
    case K::WhileDoElse:
    case K::Inverter:
    case K::ForceSuccess:
    case K::ForceFailure:
    case K::Repeat:
    case K::RetryUntilSuccessful:
    case K::KeepRunningUntilFailure:
    case K::RunOnce:
    case K::Delay:
    case K::Timeout:
    case K::Precondition:
    case K::SubTree:
    case K::BlackboardCheck:
    case K::LoopInt:
    case K::LoopDouble:
    case K::LoopString:
    case K::LoopBool:
    case K::SkipUnlessUpdated:
    case K::WaitValueUpdate:
    case K::WasEntryUpdated:
    case K::UnsetBlackboard:
    case K::RateController:
    case K::DistanceController:
    case K::SpeedController:
    case K::GoalUpdatedController:
    case K::GoalUpdater:
    case K::PathLongerOnApproach:
    case K::SingleTrigger:
    case K::AlwaysSuccess:
    case K::AlwaysFailure:
    case K::Script:
    case K::ScriptCondition:
    case K::SetBlackboard:
    case K::Sleep:
    case K::Action:
    case K::Condition:
    case K::OpaqueControl:
      return "";
  }
  return "";
}

std::string shape(const bt::Node& node, int x, int y, const std::string& css) {
  using C = bt::NodeCategory;
  const int h = kRow - 6;
  switch (bt::kind_info(node.kind).category) {
    case C::Condition:
      return "<rect x=\"" + std::to_string(x) + "\" y=\"" + std::to_string(y) + "\" width=\"" +
             std::to_string(kBoxWidth) + "\" height=\"" + std::to_string(h) +
             "\" rx=\"10\" class=\"" + css + "\"/>";
    case C::Decorator:
      return "<polygon points=\"" + std::to_string(x + 8) + "," + std::to_string(y) + " " +
             std::to_string(x + kBoxWidth - 8) + "," + std::to_string(y) + " " +
             std::to_string(x + kBoxWidth) + "," + std::to_string(y + h / 2) + " " +
             std::to_string(x + kBoxWidth - 8) + "," + std::to_string(y + h) + " " +
             std::to_string(x + 8) + "," + std::to_string(y + h) + " " + std::to_string(x) + "," +
             std::to_string(y + h / 2) + "\" class=\"" + css + "\"/>";
    case C::Control:
    case C::Action:
    case C::SubTree:
      break;
  }
  return "<rect x=\"" + std::to_string(x) + "\" y=\"" + std::to_string(y) + "\" width=\"" +
         std::to_string(kBoxWidth) + "\" height=\"" + std::to_string(h) + "\" rx=\"" +
         (bt::kind_info(node.kind).category == C::Control ? "2" : "5") + "\" class=\"" + css +
         "\"/>";
}

std::string css_class(const bt::Node& node, bool shaded) {
  std::string css = "n-" + std::string(bt::to_string(bt::kind_info(node.kind).category));
  if (node.leaf.performs >= 0) css += node.leaf.gated ? " gated" : " ungated";
  if (shaded) css += " unticked";
  return css;
}

std::string label(const bt::Node& node) {
  std::string text = symbol(node);
  if (!text.empty()) text += " ";
  text += node.name.empty() || node.name == node.id ? node.id
                                                    : node.id + " \u201c" + node.name + "\u201d";
  if (text.size() > 46) text = text.substr(0, 43) + "...";
  return text;
}

std::string gate_badge(const bt::Node& node, const TreeSvgOptions& options, int x, int y) {
  if (node.leaf.performs < 0) return {};
  auto index = static_cast<std::size_t>(node.leaf.performs);
  std::string action = index < options.action_names.size() ? options.action_names[index] : "?";
  std::string text = (node.leaf.gated ? "gate: " : "UNGATED: ") + action;
  return "<text x=\"" + std::to_string(x + kBoxWidth + 8) + "\" y=\"" + std::to_string(y + 14) +
         "\" class=\"badge" + (node.leaf.gated ? "" : " warn") + "\">" + html::escape(text) +
         "</text>";
}
}  // namespace

std::string render_tree_svg(const bt::Tree& tree, const TreeSvgOptions& options) {
  const int count = static_cast<int>(tree.nodes.size());
  int max_depth = 0;
  std::vector<int> depth(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) {
    depth[static_cast<std::size_t>(i)] = depth_of(tree, i);
    max_depth = std::max(max_depth, depth[static_cast<std::size_t>(i)]);
  }
  const int width = 10 + max_depth * kIndent + kBoxWidth + 170;
  const int height = count * kRow + 10;
  std::string out = "<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"tree\" width=\"" +
                    std::to_string(width) + "\" height=\"" + std::to_string(height) +
                    "\" viewBox=\"0 0 " + std::to_string(width) + " " + std::to_string(height) +
                    "\" role=\"img\" aria-label=\"behavior tree\">";
  // Nodes are in pre-order, so row = node id; connectors run from a parent's left edge down.
  for (int i = 1; i < count; ++i) {
    const auto& n = tree.nodes[static_cast<std::size_t>(i)];
    int px = 10 + depth[static_cast<std::size_t>(n.parent)] * kIndent + 8;
    int py = n.parent * kRow + 5 + (kRow - 6);
    int y = i * kRow + 5 + (kRow - 6) / 2;
    int x = 10 + depth[static_cast<std::size_t>(i)] * kIndent;
    out += "<path d=\"M" + std::to_string(px) + " " + std::to_string(py) + " V" +
           std::to_string(y) + " H" + std::to_string(x) + "\" class=\"edge\"/>";
  }
  for (int i = 0; i < count; ++i) {
    const auto& n = tree.nodes[static_cast<std::size_t>(i)];
    bool shaded = !options.ticked.empty() && !options.ticked[static_cast<std::size_t>(i)];
    int x = 10 + depth[static_cast<std::size_t>(i)] * kIndent;
    int y = i * kRow + 5;
    out += "<g><title>" + html::escape(n.path + " (" + bt::kind_info(n.kind).name + ")") +
           "</title>" + shape(n, x, y, css_class(n, shaded)) + "<text x=\"" +
           std::to_string(x + 10) + "\" y=\"" + std::to_string(y + 14) + "\" class=\"label\">" +
           html::escape(label(n)) + "</text>" + gate_badge(n, options, x, y) + "</g>";
  }
  out += "</svg>";
  return out;
}

}  // namespace pdbt::mission
