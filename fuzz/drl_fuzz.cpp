// libFuzzer harness for the Drools (DRL) import: any rule text, imported over the house search
// ontology with its mapping, gives an import or located diagnostics, never a crash or a hang.
// What imports is written as `pdbt import drl` writes it (origins and package as comments), and
// that text must parse back to as many policies: a rule cannot smuggle text out of a comment.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "fuzz_fixture.hpp"
#include "pdbt/logic/drl.hpp"
#include "pdbt/logic/policy_writer.hpp"

namespace {

const pdbt::logic::drl::ImportOptions& house_options() {
  static const pdbt::logic::drl::ImportOptions options = [] {
    auto mapping = pdbt::logic::drl::load_mapping_text(
        pdbt::fuzz::fixture_text("specs/house_search/drools-mapping.txt"), "drools-mapping.txt");
    if (!mapping.ok()) __builtin_trap();
    pdbt::logic::drl::ImportOptions o;
    o.mapping = std::move(*mapping.value);
    return o;
  }();
  return options;
}

// Imports `text` and checks that what `pdbt import drl` would write parses back.
void import_and_write_back(std::string_view text, bool salience_as_levels) {
  auto options = house_options();
  options.salience_as_levels = salience_as_levels;
  auto result =
      pdbt::logic::drl::import_text(text, "fuzz.drl", pdbt::fuzz::house_policies(), options);
  if (!result.ok()) return;
  const auto& imported = *result.value;
  pdbt::logic::WriteOptions write;
  write.header_comment = "DRL package " + imported.package;
  for (const auto& line : imported.imports) write.header_comment += "\nDRL import " + line;
  for (const auto& origin : imported.origins)
    write.policy_comments.push_back(pdbt::logic::drl::origin_comment(origin));
  auto reread = pdbt::logic::parse_policy_text(pdbt::logic::write_policy_text(imported.set, write),
                                               "imported.policy");
  if (!reread.ok() || reread.value->policies.size() != imported.set.policies.size())
    __builtin_trap();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto text = pdbt::fuzz::as_text(data, size);
  import_and_write_back(text, false);
  // Saliences become levels only on request: read them both ways when there are any.
  if (text.find("salience") != std::string_view::npos) import_and_write_back(text, true);
  return 0;
}
