#pragma once
// Writes a PolicySet as policy-language text (docs/policy-language.md) that parses back to an
// equivalent set: same atoms (classes, attributes, free atoms), actions, levels, constraints,
// exclusive groups and policies, so that `pdbt import drl` output can be checked and edited.
#include <string>
#include <vector>

#include "pdbt/logic/policy_set.hpp"

namespace pdbt::logic {

struct WriteOptions {
  /// Comment lines written above each policy (index = policy), e.g. its DRL origin; may be
  /// shorter than the policy list. Each entry may hold several lines separated by '\n'.
  std::vector<std::string> policy_comments;
  /// Comment lines at the top of the file.
  std::string header_comment;
};

/// A policy-language identifier for `name`: non-identifier characters become '_', a leading
/// digit gets a '_' prefix, the reserved names O/F/P and keywords get a '_' suffix.
std::string sanitize_name(const std::string& name);

/// The text of `set`. Names are written as stored; callers make them identifiers.
std::string write_policy_text(const PolicySet& set, const WriteOptions& options = {});

}  // namespace pdbt::logic
