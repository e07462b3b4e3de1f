// libFuzzer harness for the DRL mapping file: any text gives a mapping or located diagnostics;
// a mapping that loads then drives the import of the house search rules, which must give an
// import or located diagnostics (a mapped level the ontology lacks, ...), never a crash.
#include <cstddef>
#include <cstdint>

#include "fuzz_fixture.hpp"
#include "pdbt/logic/drl.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string rules = pdbt::fuzz::fixture_text("specs/house_search/rules.drl");
  auto mapping = pdbt::logic::drl::load_mapping_text(pdbt::fuzz::as_text(data, size), "fuzz.txt");
  if (!mapping.ok()) return 0;
  pdbt::logic::drl::ImportOptions options;
  options.mapping = std::move(*mapping.value);
  auto result =
      pdbt::logic::drl::import_text(rules, "rules.drl", pdbt::fuzz::house_policies(), options);
  (void)result;
  return 0;
}
