#pragma once
// How one tick of the mission ticks the root (the mission's "tick_mode", `--tick-mode`):
// BT.CPP's Tree::tickOnce() or Tree::tickExactlyOnce() (docs/bt-semantics.md, "Tick modes").
#include <array>
#include <cstddef>
#include <optional>
#include <string_view>

namespace pdbt::bt {

enum class TickMode : unsigned char {
  /// Tree::tickOnce(): the root is ticked again at once while it returns RUNNING and a node
  /// emitted the wake-up signal (Nav2's BT engine, tickWhileRunning). A mission's default.
  Once,
  /// Tree::tickExactlyOnce(): one executeTick of the root. A bare tree's default.
  ExactlyOnce,
};

inline constexpr std::array<std::string_view, 2> kTickModeNames = {"once", "exactly_once"};

inline std::string_view to_string(TickMode m) {
  return kTickModeNames[static_cast<std::size_t>(m)];
}
/// "once" or "exactly_once"; nullopt for any other text.
inline std::optional<TickMode> parse_tick_mode(std::string_view text) {
  for (std::size_t i = 0; i < kTickModeNames.size(); ++i) {
    if (text == kTickModeNames[i]) return static_cast<TickMode>(i);
  }
  return std::nullopt;
}

}  // namespace pdbt::bt
