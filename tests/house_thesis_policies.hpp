#pragma once
// The house search's policies as the thesis writes them (section 4.1.3), the ones its Drools
// rules (specs/house_search/rules.drl) implement: specs/house_search/policies.policy without the
// battery rule (the `numbers` block and ReturnWhenLow), blanked so that every other line keeps
// its number.
#include <fstream>
#include <sstream>
#include <string>

#include "pdbt/logic/parser.hpp"

namespace pdbt::test {

inline logic::Result<logic::PolicySet> parse_house_thesis_policies() {
  const std::string path = std::string(PDBT_SOURCE_DIR) + "/specs/house_search/policies.policy";
  std::ifstream in(path);
  std::string text, line;
  while (std::getline(in, line)) {
    bool battery = line.starts_with("numbers {") || line.starts_with("policy ReturnWhenLow ");
    text += (battery ? "" : line) + "\n";
  }
  return logic::parse_policy_text(text, path);
}

}  // namespace pdbt::test
