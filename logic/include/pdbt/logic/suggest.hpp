#pragma once
// Spelling suggestions for unknown names ("did you mean 'Boobytrap'?").
#include <string>
#include <string_view>
#include <vector>

namespace pdbt::logic {

/// Edit distance with adjacent transpositions; letters compare case-insensitively.
int edit_distance(std::string_view a, std::string_view b);

/// The candidate closest to `name` when it is close enough to be a plausible typo
/// (distance <= max(1, size/3), or a case-insensitive match); empty otherwise.
std::string closest_name(std::string_view name, const std::vector<std::string>& candidates);

}  // namespace pdbt::logic
