#pragma once
// Counterexamples and witnesses in bt/'s shared trace format (docs/trace-format.md), so that
// `pdbt sim --replay` can replay them. The trace's "extra" holds the property, its verdict, the
// cause and per tick the oracle's answers (leaf outcomes and gates the world must reproduce).
#include <string>

#include "pdbt/bt/mission.hpp"
#include "pdbt/bt/trace.hpp"
#include "pdbt/mc/result.hpp"

namespace pdbt::mc {

bt::Trace to_trace(const bt::LoadedMission& mission, const PropertyResult& property);

}  // namespace pdbt::mc
