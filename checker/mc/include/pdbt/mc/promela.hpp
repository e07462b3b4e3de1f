#pragma once
// `pdbt export promela`: the abstract model of a mission (mc_model.hpp, docs/verification.md
// "The abstraction") written as one Promela model, so that SPIN checks it independently of
// pdbt's engines (docs/verification.md, "Promela export").
//
// CONTRACT
//  * One process, one `atomic` sequence per tick: the environment's choice of the tick's facts
//    and orders (non-deterministic `if`s, then the ontology axioms and constraints as a filter),
//    the policy statuses computed from the policy conditions, one tick of the tree translated
//    node by node from the bt/ executor (each node's code appears once, halting is one routine per
//    node; oracle questions are non-deterministic `if`s at the point the executor asks them), the
//    effects, then the properties checked as assertions at the end of the tick. SPIN stores no
//    state inside an atomic sequence, so the stored states are the end-of-tick states; temporaries
//    are `hidden`.
//  * Properties: property i (PromelaModel::properties, PropertySet order) is checked by
//    `assert(ok_i)` at the end of every tick; all of them by default (`./pan -c0` reports
//    every violated one as "assertion violated ok_i"), only property i with
//    `spin -DPROP=i`. `always F`: ok_i = F; `reachable F`: ok_i = !F, so a violation is the
//    witness; `respond P with Q within K`: the monitor's pending-trigger counter (0..K+1)
//    and ok_i false when the window closes or the run ends with the duty pending. Built-ins
//    are ordinary properties of the set.
//  * Verdict mapping: SPIN reports "assertion violated ok_i" <=> pdbt's verdict is `violated`
//    (always, respond) or `holds` (reachable).
//  * Supported: every node kind of the executor except scripts (Script/ScriptCondition code,
//    pre/post-condition attributes, Precondition's `if`); BTCPP_format 3 loops need a finite
//    count, and Repeat/RetryUntilSuccessful need num_cycles/num_attempts >= 0 (with -1 their
//    counter grows without bound). Anything else is a located error, never a silent
//    approximation.
#include <string>
#include <vector>

#include "pdbt/logic/diagnostic.hpp"
#include "pdbt/mc/model.hpp"

namespace pdbt::mc {

struct PromelaProperty {
  std::string name;
  bt::PropertyForm form = bt::PropertyForm::Always;
  /// True when SPIN's "errors: 1" means pdbt's `holds` (reachable properties).
  bool error_means_holds = false;
};

struct PromelaModel {
  std::string text;                         // the .pml
  std::vector<PromelaProperty> properties;  // index = PROP value
};

/// Writes the model of `spec`; `title` names the mission in the header comment.
logic::Result<PromelaModel> to_promela(const McSpec& spec, const std::string& title);

}  // namespace pdbt::mc
