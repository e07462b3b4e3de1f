#pragma once
// The Nav2 distribution whose built-in nodes a tree runs with (the mission's "nav2"). Nav2's
// nodes differ between distributions only where docs/bt-semantics.md ("Nav2 distributions")
// says; every other node behaves the same in all three.
#include <array>
#include <cstddef>
#include <optional>
#include <string_view>

namespace pdbt::bt {

enum class Nav2Distribution : unsigned char {
  Humble,  // ROS 2 Humble (BT.CPP 3)
  Jazzy,   // ROS 2 Jazzy, the current long-term release: the default
  Main,    // Nav2's development branch (RoundRobin's wrap_around port)
};

inline constexpr std::array<std::string_view, 3> kNav2DistributionNames = {"humble", "jazzy",
                                                                           "main"};

inline std::string_view to_string(Nav2Distribution d) {
  return kNav2DistributionNames[static_cast<std::size_t>(d)];
}
/// "humble", "jazzy" or "main"; nullopt for any other text.
inline std::optional<Nav2Distribution> parse_nav2_distribution(std::string_view text) {
  for (std::size_t i = 0; i < kNav2DistributionNames.size(); ++i) {
    if (text == kNav2DistributionNames[i]) return static_cast<Nav2Distribution>(i);
  }
  return std::nullopt;
}

}  // namespace pdbt::bt
