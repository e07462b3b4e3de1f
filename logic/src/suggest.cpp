#include "pdbt/logic/suggest.hpp"

#include <algorithm>
#include <cstdlib>
#include <vector>

namespace pdbt::logic {

namespace {
// ASCII only, like names of the policy language; std::tolower is a call per letter and this
// runs for every letter of every candidate.
char lower(char c) {
  return c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c;
}

bool equal_ignoring_case(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (lower(a[i]) != lower(b[i])) return false;
  }
  return true;
}

// Optimal string alignment: insertions, deletions, substitutions and adjacent transpositions
// ("mvoe" -> "move") each cost 1. Returns limit + 1 as soon as the distance must exceed `limit`
// (two rows past it), so that scanning thousands of candidates stays cheap.
int bounded_distance(std::string_view a, std::string_view b, int limit) {
  const std::size_t m = b.size();
  std::vector<int> rows(3 * (m + 1));
  int* before = rows.data();       // row i - 2
  int* previous = before + m + 1;  // row i - 1
  int* current = previous + m + 1;
  for (std::size_t j = 0; j <= m; ++j) previous[j] = static_cast<int>(j);
  bool previous_beyond = false;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    current[0] = static_cast<int>(i);
    int row_min = current[0];
    for (std::size_t j = 1; j <= m; ++j) {
      int cost = lower(a[i - 1]) == lower(b[j - 1]) ? 0 : 1;
      current[j] = std::min({previous[j] + 1, current[j - 1] + 1, previous[j - 1] + cost});
      if (i > 1 && j > 1 && lower(a[i - 1]) == lower(b[j - 2]) &&
          lower(a[i - 2]) == lower(b[j - 1])) {
        current[j] = std::min(current[j], before[j - 2] + 1);
      }
      row_min = std::min(row_min, current[j]);
    }
    // Every later cell grows from these two rows by at least 0 (or 1 via a transposition).
    bool beyond = row_min > limit;
    if (beyond && previous_beyond) return limit + 1;
    previous_beyond = beyond;
    int* recycled = before;
    before = previous;
    previous = current;
    current = recycled;
  }
  return std::min(previous[m], limit + 1);
}
}  // namespace

int edit_distance(std::string_view a, std::string_view b) {
  return bounded_distance(a, b, static_cast<int>(std::max(a.size(), b.size())));
}

std::string closest_name(std::string_view name, const std::vector<std::string>& candidates) {
  const int allowed = std::max<int>(1, static_cast<int>(name.size()) / 3);
  std::string best;
  int best_distance = allowed + 1;
  for (const auto& candidate : candidates) {
    if (candidate == name) continue;
    if (equal_ignoring_case(candidate, name)) return candidate;
    // The distance is at least the difference in length: skip what cannot beat the best.
    int length_gap = std::abs(static_cast<int>(candidate.size()) - static_cast<int>(name.size()));
    if (length_gap >= best_distance) continue;
    int distance = bounded_distance(name, candidate, best_distance - 1);
    if (distance < best_distance) {
      best_distance = distance;
      best = candidate;
    }
  }
  return best;
}

}  // namespace pdbt::logic
