// Fuzzes the policy-language parser: any input must yield a value or located diagnostics,
// never a crash, hang or sanitizer report. No solver is involved.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "pdbt/logic/evaluator.hpp"
#include "pdbt/logic/parser.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string_view text(reinterpret_cast<const char*>(data), size);
  auto result = pdbt::logic::parse_policy_text(text, "fuzz.policy");
  if (result.ok()) {
    // A parsed set must also evaluate: exercise the evaluator on the all-false assignment.
    const auto& set = *result.value;
    pdbt::logic::Evaluator evaluator(set);
    (void)evaluator.evaluate(pdbt::logic::Valuation(set.atoms.size(), false));
    for (const auto& p : set.policies) (void)p.condition.to_string(set.atom_names());
  }
  for (const auto& d : result.diagnostics) (void)pdbt::logic::format(d);
  return 0;
}
