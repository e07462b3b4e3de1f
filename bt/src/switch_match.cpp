#include "pdbt/bt/switch_match.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <optional>

namespace pdbt::bt {
namespace {

std::optional<std::int32_t> enum_value(const Tree& tree, std::string_view text) {
  for (const auto& [name, value] : tree.enums) {
    if (name == text) return value;
  }
  return std::nullopt;
}

// std::from_chars over the whole text, as BT.CPP parses (no sign '+', no blanks).
template <typename T>
std::optional<T> parse_whole(std::string_view text) {
  T out{};
  const char* end = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(text.data(), end, out);
  if (ec != std::errc() || ptr != end) return std::nullopt;
  return out;
}

// BT.CPP's ToInt lambda: an enum name, else a whole `int`.
std::optional<long long> to_int(const Tree& tree, std::string_view text) {
  if (auto e = enum_value(tree, text)) return *e;
  if (auto v = parse_whole<int>(text)) return *v;
  return std::nullopt;
}

std::optional<double> to_real(const Tree& tree, std::string_view text) {
  if (auto e = enum_value(tree, text)) return *e;
  return parse_whole<double>(text);
}

bool is_string(const Tree& tree, std::int32_t value) {
  return value >= Tree::kStringBase &&
         value - Tree::kStringBase < static_cast<std::int32_t>(tree.strings.size());
}

std::int32_t string_value(std::size_t index) {
  return Tree::kStringBase + static_cast<std::int32_t>(index);
}

// The integers whose decimal text can match `text`: its integer and its nearest real.
std::vector<std::int32_t> integer_candidates(const Tree& tree, std::string_view text) {
  std::vector<std::int32_t> out;
  if (auto i = to_int(tree, text)) out.push_back(static_cast<std::int32_t>(*i));
  if (auto r = to_real(tree, text);
      r && std::abs(*r) < double(std::numeric_limits<std::int32_t>::max()))
    out.push_back(static_cast<std::int32_t>(std::lround(*r)));
  return out;
}

}  // namespace

bool switch_texts_match(const Tree& tree, std::string_view a, std::string_view b) {
  if (a == b) return true;
  auto ia = to_int(tree, a), ib = to_int(tree, b);
  if (ia && ib && *ia == *ib) return true;
  auto ra = to_real(tree, a), rb = to_real(tree, b);
  constexpr auto eps = double(std::numeric_limits<float>::epsilon());
  return ra && rb && std::abs(*ra - *rb) <= eps;
}

std::string switch_value_text(const Tree& tree, std::int32_t value) {
  if (is_string(tree, value))
    return tree.strings[static_cast<std::size_t>(value - Tree::kStringBase)];
  return std::to_string(value);
}

bool switch_values_match(const Tree& tree, std::int32_t a, std::int32_t b) {
  return a == b || switch_texts_match(tree, switch_value_text(tree, a), switch_value_text(tree, b));
}

bool switch_value_matches_text(const Tree& tree, std::int32_t value, std::string_view text) {
  return switch_texts_match(tree, switch_value_text(tree, value), text);
}

std::vector<std::int32_t> values_matching(const Tree& tree, std::string_view text) {
  std::vector<std::int32_t> out;
  for (std::int32_t v : integer_candidates(tree, text)) {
    if (!is_string(tree, v) && switch_value_matches_text(tree, v, text)) out.push_back(v);
  }
  for (std::size_t i = 0; i < tree.strings.size(); ++i) {
    if (switch_texts_match(tree, tree.strings[i], text)) out.push_back(string_value(i));
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::vector<std::pair<std::int32_t, std::int32_t>> unequal_matches(const Tree& tree) {
  std::vector<std::pair<std::int32_t, std::int32_t>> out;
  for (std::size_t i = 0; i < tree.strings.size(); ++i) {
    // A string matches only strings and the integers its own text can match.
    for (std::int32_t v : values_matching(tree, tree.strings[i])) {
      if (v != string_value(i)) {
        out.emplace_back(string_value(i), v);
        if (!is_string(tree, v)) out.emplace_back(v, string_value(i));
      }
    }
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

}  // namespace pdbt::bt
