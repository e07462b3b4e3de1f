// The symbolic engines' refusal of held numbers (symbolic_encoder.hpp).
#include "symbolic_encoder.hpp"

namespace pdbt::mc::symbolic {

std::string refusal(const McModel& model, const TickEncoder& encoder) {
  if (!encoder.unsupported().empty()) return encoder.unsupported();
  auto refused = held_number_refusal(model.spec(), "the symbolic engines (BMC, k-induction, PDR)");
  return refused ? logic::format(*refused) : std::string();
}

}  // namespace pdbt::mc::symbolic
