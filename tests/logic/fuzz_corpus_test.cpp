// Every seed of the logic layer's fuzz corpora (policy text, DRL rules, DRL mapping files)
// parses to a value or to located errors, as its harness demands.
#include "../fuzz_corpus.hpp"

#include <gtest/gtest.h>

#include <string>

#include "pdbt/logic/drl.hpp"
#include "pdbt/logic/parser.hpp"
#include "pdbt/logic/policy_writer.hpp"

using pdbt::testing::expect_value_or_located_error;
using pdbt::testing::for_each_seed;
namespace drl = pdbt::logic::drl;

namespace {

const std::string kHouse = std::string(PDBT_SOURCE_DIR) + "/specs/house_search/";

pdbt::logic::PolicySet house_ontology() {
  return *pdbt::logic::parse_policy_file(kHouse + "policies.policy").value;
}

}  // namespace

TEST(FuzzCorpus, PolicyParserSeedsYieldValueOrLocatedErrors) {
  int seeds = for_each_seed("policy", [](const std::string& name, const std::string& text) {
    expect_value_or_located_error(pdbt::logic::parse_policy_text(text, name), name);
  });
  EXPECT_GE(seeds, 4);
}

TEST(FuzzCorpus, DrlSeedsImportOverTheHouseOntologyAndParseBackAfterWriting) {
  const auto ontology = house_ontology();
  drl::ImportOptions options;
  options.mapping = *drl::load_mapping_file(kHouse + "drools-mapping.txt").value;
  // Both readings of salience, as the harness reads a file that has one.
  int seeds = 0;
  for (bool salience_as_levels : {false, true}) {
    options.salience_as_levels = salience_as_levels;
    seeds = for_each_seed("drl", [&](const std::string& name, const std::string& text) {
      auto imported = drl::import_text(text, name, ontology, options);
      expect_value_or_located_error(imported, name);
      if (!imported.ok()) return;
      pdbt::logic::WriteOptions write;
      for (const auto& origin : imported.value->origins)
        write.policy_comments.push_back(drl::origin_comment(origin));
      const auto written = pdbt::logic::write_policy_text(imported.value->set, write);
      auto reread = pdbt::logic::parse_policy_text(written, name);
      ASSERT_TRUE(reread.ok()) << name << ":\n" << written;
      EXPECT_EQ(reread.value->policies.size(), imported.value->set.policies.size()) << written;
    });
  }
  EXPECT_GE(seeds, 7);
}

TEST(FuzzCorpus, DrlMappingSeedsLoadAndDriveTheHouseImportOrGiveLocatedErrors) {
  const auto ontology = house_ontology();
  int seeds = for_each_seed("drl_mapping", [&](const std::string& name, const std::string& text) {
    auto mapping = drl::load_mapping_text(text, name);
    expect_value_or_located_error(mapping, name);
    if (!mapping.ok()) return;
    drl::ImportOptions options;
    options.mapping = *mapping.value;
    expect_value_or_located_error(
        drl::import_file_detailed(kHouse + "rules.drl", ontology, options), name);
  });
  EXPECT_GE(seeds, 2);
}
