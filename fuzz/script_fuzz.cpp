// libFuzzer harness for BT.CPP scripts (`<Script code="...">`, preconditions): any text compiles
// or gives located diagnostics, as the tree builder resolves names (the house search's enum
// values are constants, its policy atoms are facts, other names are blackboard keys); compiled
// code then runs on a zero blackboard, never a crash or a sanitizer report.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "fuzz_fixture.hpp"
#include "pdbt/bt/script.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto& policies = pdbt::fuzz::house_policies();
  static const std::vector<std::string> enums = {"StartPoint", "FrontDoor", "Hallway", "Room1"};
  std::vector<std::string> keys, strings;
  pdbt::bt::ScriptEnvironment env;
  env.resolve = [&](std::string_view name, pdbt::bt::ScriptSymbol& out, std::string&) {
    if (auto e = std::find(enums.begin(), enums.end(), name); e != enums.end()) {
      out = {pdbt::bt::ScriptSymbol::Constant, static_cast<std::int32_t>(e - enums.begin())};
    } else if (auto atom = policies.find_atom(name)) {
      out = {pdbt::bt::ScriptSymbol::Fact, *atom};
    } else {
      auto k = std::find(keys.begin(), keys.end(), name);
      if (k == keys.end()) k = keys.insert(keys.end(), std::string(name));
      out = {pdbt::bt::ScriptSymbol::Key, static_cast<std::int32_t>(k - keys.begin())};
    }
    return true;
  };
  env.intern = [&](std::string_view literal) {
    auto s = std::find(strings.begin(), strings.end(), literal);
    if (s == strings.end()) s = strings.insert(strings.end(), std::string(literal));
    return 1'000'000 + static_cast<std::int32_t>(s - strings.begin());
  };
  auto script = pdbt::bt::compile_script(pdbt::fuzz::as_text(data, size), {"fuzz.xml", 1, 1}, env);
  if (!script.ok()) return 0;
  std::vector<std::int32_t> blackboard(keys.size(), 0);
  const std::vector<int> untyped(keys.size(), -1);
  const pdbt::bt::ScriptBlackboard board{blackboard.data(), nullptr, &untyped,
                                         &strings,          &keys,   nullptr};
  const std::vector<bool> facts(policies.atoms.size(), false);
  (void)pdbt::bt::run_script(*script.value, board, facts);
  return 0;
}
