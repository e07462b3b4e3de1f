#pragma once
// Private to the diff: a syntactic shortcut that proves two actions' status functions equal
// without the solver, so that an edit of a few policies only costs solver time on the actions
// it touches.
#include "pdbt/logic/policy_set.hpp"

namespace pdbt::policy {

/// True when the effective status of `old_action` in `old_set` and of `new_action` in `new_set`
/// (-1: the set lacks it, status unregulated) are the same formula over atom names: the same
/// policies (level, condition text, literals by action name), in the same order, on the
/// action's exclusive component, and the same exclusive groups there. False means "ask the
/// solver", not "different".
bool same_status_function(const logic::PolicySet& old_set, int old_action,
                          const logic::PolicySet& new_set, int new_action);

}  // namespace pdbt::policy
