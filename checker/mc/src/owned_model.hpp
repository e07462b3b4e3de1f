#pragma once
// Private to mc/: a copy of a model that owns what its spec points to (the tree, the policies,
// the properties), for a thread that may outlive the caller's mission: a portfolio leg that is
// abandoned (portfolio.hpp) runs on until it returns, after the caller has freed its own model.
#include <memory>

#include "pdbt/bt/property.hpp"
#include "pdbt/bt/tree.hpp"
#include "pdbt/logic/policy_set.hpp"
#include "pdbt/mc/model.hpp"

namespace pdbt::mc::detail {

struct OwnedModel {
  bt::Tree tree;
  logic::PolicySet policies;
  bt::PropertySet properties;
  std::shared_ptr<McModel> model;  // its spec points to the members above (or to with_regions)
};

/// A model built afresh from copies of `model`'s spec; nullptr when it cannot be built (it
/// was, from the same spec).
std::shared_ptr<const OwnedModel> own_copy(const McModel& model);

}  // namespace pdbt::mc::detail
