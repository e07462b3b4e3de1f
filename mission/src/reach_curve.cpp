// Bounded reachability curves (reach_curve.hpp).
#include "pdbt/mission/reach_curve.hpp"

namespace pdbt::mission {

std::vector<ReachCurve> reach_curves(const prob::ProbReport& report) {
  std::vector<ReachCurve> curves;
  for (const prob::PropertyAnswer& a : report.properties) {
    if (a.source->form != bt::ProbForm::Reach || a.source->within < 0) continue;
    curves.push_back({a.source->name, a.source->within, a.curve.min, a.curve.max});
  }
  return curves;
}

}  // namespace pdbt::mission
