// A model that owns its spec's tree, policies and properties (owned_model.hpp).
#include "owned_model.hpp"

namespace pdbt::mc::detail {

std::shared_ptr<const OwnedModel> own_copy(const McModel& model) {
  const McSpec& from = model.spec();
  auto owned = std::make_shared<OwnedModel>();
  owned->tree = *from.tree;
  owned->properties = *from.properties;
  McSpec spec = from;  // dynamics, numbers, refusals by value; with_regions shared (immutable)
  spec.tree = &owned->tree;
  spec.properties = &owned->properties;
  if (from.policies != from.with_regions.get()) {
    owned->policies = *from.policies;
    spec.policies = &owned->policies;
  }
  auto built = McModel::create(spec);
  if (!built.ok()) return nullptr;
  owned->model = *built.value;
  return owned;
}

}  // namespace pdbt::mc::detail
