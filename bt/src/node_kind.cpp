#include "pdbt/bt/node_kind.hpp"

#include <array>

namespace pdbt::bt {
namespace {

using C = NodeCategory;
constexpr int kMany = -1;

// Order follows NodeKind.
constexpr std::array kKinds = {
    KindInfo{NodeKind::Sequence, "Sequence", C::Control, 1, kMany},
    KindInfo{NodeKind::SequenceWithMemory, "SequenceWithMemory", C::Control, 1, kMany},
    KindInfo{NodeKind::ReactiveSequence, "ReactiveSequence", C::Control, 1, kMany},
    KindInfo{NodeKind::Fallback, "Fallback", C::Control, 1, kMany},
    KindInfo{NodeKind::ReactiveFallback, "ReactiveFallback", C::Control, 1, kMany},
    KindInfo{NodeKind::Parallel, "Parallel", C::Control, 1, kMany},
    KindInfo{NodeKind::ParallelAll, "ParallelAll", C::Control, 1, kMany},
    KindInfo{NodeKind::IfThenElse, "IfThenElse", C::Control, 2, 3},
    KindInfo{NodeKind::WhileDoElse, "WhileDoElse", C::Control, 2, 3},
    KindInfo{NodeKind::AsyncSequence, "AsyncSequence", C::Control, 1, kMany},
    KindInfo{NodeKind::AsyncFallback, "AsyncFallback", C::Control, 1, kMany},
    // BT.CPP loads any number of children and throws on the first tick unless there are N + 1.
    KindInfo{NodeKind::Switch2, "Switch2", C::Control, 1, kMany},
    KindInfo{NodeKind::Switch3, "Switch3", C::Control, 1, kMany},
    KindInfo{NodeKind::Switch4, "Switch4", C::Control, 1, kMany},
    KindInfo{NodeKind::Switch5, "Switch5", C::Control, 1, kMany},
    KindInfo{NodeKind::Switch6, "Switch6", C::Control, 1, kMany},
    KindInfo{NodeKind::TryCatch, "TryCatch", C::Control, 1, kMany},  // fewer than 2: tick throws
    KindInfo{NodeKind::PipelineSequence, "PipelineSequence", C::Control, 1, kMany},
    KindInfo{NodeKind::RecoveryNode, "RecoveryNode", C::Control, 2, 2},
    KindInfo{NodeKind::RoundRobin, "RoundRobin", C::Control, 1, kMany},
    KindInfo{NodeKind::Inverter, "Inverter", C::Decorator, 1, 1},
    KindInfo{NodeKind::ForceSuccess, "ForceSuccess", C::Decorator, 1, 1},
    KindInfo{NodeKind::ForceFailure, "ForceFailure", C::Decorator, 1, 1},
    KindInfo{NodeKind::Repeat, "Repeat", C::Decorator, 1, 1},
    KindInfo{NodeKind::RetryUntilSuccessful, "RetryUntilSuccessful", C::Decorator, 1, 1},
    KindInfo{NodeKind::KeepRunningUntilFailure, "KeepRunningUntilFailure", C::Decorator, 1, 1},
    KindInfo{NodeKind::RunOnce, "RunOnce", C::Decorator, 1, 1},
    KindInfo{NodeKind::Delay, "Delay", C::Decorator, 1, 1},
    KindInfo{NodeKind::Timeout, "Timeout", C::Decorator, 1, 1},
    KindInfo{NodeKind::Precondition, "Precondition", C::Decorator, 1, 1},
    KindInfo{NodeKind::SubTree, "SubTree", C::SubTree, 0, 1},
    KindInfo{NodeKind::BlackboardCheck, "BlackboardCheckString", C::Decorator, 1, 1},
    KindInfo{NodeKind::LoopInt, "LoopInt", C::Decorator, 1, 1},
    KindInfo{NodeKind::LoopDouble, "LoopDouble", C::Decorator, 1, 1},
    KindInfo{NodeKind::LoopString, "LoopString", C::Decorator, 1, 1},
    KindInfo{NodeKind::LoopBool, "LoopBool", C::Decorator, 1, 1},
    KindInfo{NodeKind::SkipUnlessUpdated, "SkipUnlessUpdated", C::Decorator, 1, 1},
    KindInfo{NodeKind::WaitValueUpdate, "WaitValueUpdate", C::Decorator, 1, 1},
    KindInfo{NodeKind::RateController, "RateController", C::Decorator, 1, 1},
    KindInfo{NodeKind::DistanceController, "DistanceController", C::Decorator, 1, 1},
    KindInfo{NodeKind::SpeedController, "SpeedController", C::Decorator, 1, 1},
    KindInfo{NodeKind::GoalUpdatedController, "GoalUpdatedController", C::Decorator, 1, 1},
    KindInfo{NodeKind::GoalUpdater, "GoalUpdater", C::Decorator, 1, 1},
    KindInfo{NodeKind::PathLongerOnApproach, "PathLongerOnApproach", C::Decorator, 1, 1},
    KindInfo{NodeKind::SingleTrigger, "SingleTrigger", C::Decorator, 1, 1},
    KindInfo{NodeKind::AlwaysSuccess, "AlwaysSuccess", C::Action, 0, 0},
    KindInfo{NodeKind::AlwaysFailure, "AlwaysFailure", C::Action, 0, 0},
    KindInfo{NodeKind::Script, "Script", C::Action, 0, 0},
    KindInfo{NodeKind::ScriptCondition, "ScriptCondition", C::Condition, 0, 0},
    KindInfo{NodeKind::SetBlackboard, "SetBlackboard", C::Action, 0, 0},
    KindInfo{NodeKind::Sleep, "Sleep", C::Action, 0, 0},
    // BT.CPP registers WasEntryUpdated as a SyncActionNode.
    KindInfo{NodeKind::WasEntryUpdated, "WasEntryUpdated", C::Action, 0, 0},
    KindInfo{NodeKind::UnsetBlackboard, "UnsetBlackboard", C::Action, 0, 0},
    KindInfo{NodeKind::Action, "Action", C::Action, 0, 0},
    KindInfo{NodeKind::Condition, "Condition", C::Condition, 0, 0},
    KindInfo{NodeKind::OpaqueControl, "OpaqueControl", C::Control, 0, kMany},
};

constexpr bool kinds_in_order() {
  for (std::size_t i = 0; i < kKinds.size(); ++i) {
    if (kKinds[i].kind != kAllNodeKinds[i]) return false;
  }
  return true;
}
static_assert(kKinds.size() == kNodeKindCount && kinds_in_order(),
              "kKinds needs one entry per NodeKind, in declaration order");

}  // namespace

bool is_builtin(NodeKind kind) {
  switch (kind) {
    case NodeKind::Sequence:
    case NodeKind::SequenceWithMemory:
    case NodeKind::ReactiveSequence:
    case NodeKind::Fallback:
    case NodeKind::ReactiveFallback:
    case NodeKind::Parallel:
    case NodeKind::ParallelAll:
    case NodeKind::IfThenElse:
    case NodeKind::WhileDoElse:
    case NodeKind::AsyncSequence:
    case NodeKind::AsyncFallback:
    case NodeKind::Switch2:
    case NodeKind::Switch3:
    case NodeKind::Switch4:
    case NodeKind::Switch5:
    case NodeKind::Switch6:
    case NodeKind::TryCatch:
    case NodeKind::PipelineSequence:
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
    case NodeKind::WasEntryUpdated:
    case NodeKind::UnsetBlackboard:
      return true;
    case NodeKind::Action:
    case NodeKind::Condition:
    case NodeKind::OpaqueControl:
      return false;
  }
  return false;
}

namespace {

struct Alias {
  const char* name;
  NodeKind kind;
  int only_format;  // 0: every format
};

const std::array kAliases = {
    Alias{"SequenceStar", NodeKind::SequenceWithMemory, 0},
    Alias{"RetryUntilSuccesful", NodeKind::RetryUntilSuccessful, 3},  // v3's misspelling
    Alias{"SubTreePlus", NodeKind::SubTree, 0},
    Alias{"BlackboardCheckInt", NodeKind::BlackboardCheck, 0},
    Alias{"BlackboardCheckDouble", NodeKind::BlackboardCheck, 0},
};

}  // namespace

const char* to_string(NodeCategory category) {
  switch (category) {
    case C::Control:
      return "Control";
    case C::Decorator:
      return "Decorator";
    case C::Action:
      return "Action";
    case C::Condition:
      return "Condition";
    case C::SubTree:
      return "SubTree";
  }
  return "?";
}

const KindInfo& kind_info(NodeKind kind) {
  return kKinds[static_cast<std::size_t>(kind)];
}

bool halt_clears_memory(NodeKind kind) {
  switch (kind) {
    case NodeKind::Sequence:
    case NodeKind::Fallback:
    case NodeKind::IfThenElse:
    case NodeKind::AsyncSequence:
    case NodeKind::AsyncFallback:
    case NodeKind::Switch2:
    case NodeKind::Switch3:
    case NodeKind::Switch4:
    case NodeKind::Switch5:
    case NodeKind::Switch6:
    case NodeKind::TryCatch:
    case NodeKind::PipelineSequence:
    case NodeKind::RecoveryNode:
    case NodeKind::RoundRobin:
    case NodeKind::Parallel:
    case NodeKind::ParallelAll:
    case NodeKind::Repeat:
    case NodeKind::RetryUntilSuccessful:
    case NodeKind::Delay:
    case NodeKind::Timeout:
    case NodeKind::Sleep:
    case NodeKind::LoopInt:
    case NodeKind::LoopDouble:
    case NodeKind::LoopString:
    case NodeKind::LoopBool:
      return true;
    case NodeKind::SequenceWithMemory:
    case NodeKind::SkipUnlessUpdated:
    case NodeKind::WaitValueUpdate:
    case NodeKind::WasEntryUpdated:
    case NodeKind::UnsetBlackboard:
    case NodeKind::ReactiveSequence:
    case NodeKind::ReactiveFallback:
    case NodeKind::WhileDoElse:
    case NodeKind::Inverter:
    case NodeKind::ForceSuccess:
    case NodeKind::ForceFailure:
    case NodeKind::KeepRunningUntilFailure:
    case NodeKind::RunOnce:
    case NodeKind::Precondition:
    case NodeKind::SubTree:
    case NodeKind::BlackboardCheck:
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
    case NodeKind::Action:
    case NodeKind::Condition:
    case NodeKind::OpaqueControl:
      break;
  }
  return false;
}

std::optional<NodeKind> builtin_kind(std::string_view tag, int format) {
  for (const auto& info : kKinds) {
    if (is_builtin(info.kind) && tag == info.name) return info.kind;
  }
  for (const auto& alias : kAliases) {
    if (alias.only_format >= 0 && (alias.only_format == 0 || alias.only_format == format) &&
        tag == alias.name)
      return alias.kind;
  }
  return std::nullopt;
}

const std::vector<std::string>& builtin_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const auto& info : kKinds) {
      if (is_builtin(info.kind)) out.emplace_back(info.name);
    }
    out.emplace_back("SequenceStar");
    return out;
  }();
  return names;
}

bool is_nav2_gated(NodeKind kind) {
  switch (kind) {
    case NodeKind::RateController:
    case NodeKind::DistanceController:
    case NodeKind::SpeedController:
    case NodeKind::GoalUpdatedController:
    case NodeKind::PathLongerOnApproach:
      return true;
    case NodeKind::Sequence:
    case NodeKind::SequenceWithMemory:
    case NodeKind::ReactiveSequence:
    case NodeKind::Fallback:
    case NodeKind::ReactiveFallback:
    case NodeKind::Parallel:
    case NodeKind::ParallelAll:
    case NodeKind::IfThenElse:
    case NodeKind::WhileDoElse:
    case NodeKind::PipelineSequence:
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
    case NodeKind::GoalUpdater:
    case NodeKind::SingleTrigger:
    case NodeKind::AlwaysSuccess:
    case NodeKind::AlwaysFailure:
    case NodeKind::Script:
    case NodeKind::ScriptCondition:
    case NodeKind::SetBlackboard:
    case NodeKind::Sleep:
    case NodeKind::WasEntryUpdated:
    case NodeKind::UnsetBlackboard:
    case NodeKind::Action:
    case NodeKind::Condition:
    case NodeKind::AsyncSequence:
    case NodeKind::AsyncFallback:
    case NodeKind::Switch2:
    case NodeKind::Switch3:
    case NodeKind::Switch4:
    case NodeKind::Switch5:
    case NodeKind::Switch6:
    case NodeKind::TryCatch:
    case NodeKind::OpaqueControl:
      break;
  }
  return false;
}

bool is_queue_loop(NodeKind kind) {
  return kind == NodeKind::LoopInt || kind == NodeKind::LoopDouble ||
         kind == NodeKind::LoopString || kind == NodeKind::LoopBool;
}

bool watches_entry(NodeKind kind) {
  return kind == NodeKind::SkipUnlessUpdated || kind == NodeKind::WaitValueUpdate ||
         kind == NodeKind::WasEntryUpdated;
}

int switch_cases(NodeKind kind) {
  constexpr std::array kSwitches = {NodeKind::Switch2, NodeKind::Switch3, NodeKind::Switch4,
                                    NodeKind::Switch5, NodeKind::Switch6};
  for (std::size_t i = 0; i < kSwitches.size(); ++i) {
    if (kind == kSwitches[i]) return static_cast<int>(i) + 2;
  }
  return 0;
}

bool has_script_param(NodeKind kind) {
  switch (kind) {
    case NodeKind::Script:
    case NodeKind::ScriptCondition:
    case NodeKind::Precondition:
      return true;
    case NodeKind::Sequence:
    case NodeKind::SequenceWithMemory:
    case NodeKind::ReactiveSequence:
    case NodeKind::Fallback:
    case NodeKind::ReactiveFallback:
    case NodeKind::Parallel:
    case NodeKind::ParallelAll:
    case NodeKind::IfThenElse:
    case NodeKind::WhileDoElse:
    case NodeKind::PipelineSequence:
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
    case NodeKind::SubTree:
    case NodeKind::BlackboardCheck:
    case NodeKind::LoopInt:
    case NodeKind::LoopDouble:
    case NodeKind::LoopString:
    case NodeKind::LoopBool:
    case NodeKind::SkipUnlessUpdated:
    case NodeKind::WaitValueUpdate:
    case NodeKind::RateController:
    case NodeKind::DistanceController:
    case NodeKind::SpeedController:
    case NodeKind::GoalUpdatedController:
    case NodeKind::GoalUpdater:
    case NodeKind::PathLongerOnApproach:
    case NodeKind::SingleTrigger:
    case NodeKind::AlwaysSuccess:
    case NodeKind::AlwaysFailure:
    case NodeKind::SetBlackboard:
    case NodeKind::Sleep:
    case NodeKind::WasEntryUpdated:
    case NodeKind::UnsetBlackboard:
    case NodeKind::Action:
    case NodeKind::Condition:
    case NodeKind::AsyncSequence:
    case NodeKind::AsyncFallback:
    case NodeKind::Switch2:
    case NodeKind::Switch3:
    case NodeKind::Switch4:
    case NodeKind::Switch5:
    case NodeKind::Switch6:
    case NodeKind::TryCatch:
    case NodeKind::OpaqueControl:
      return false;
  }
  return false;
}

}  // namespace pdbt::bt
