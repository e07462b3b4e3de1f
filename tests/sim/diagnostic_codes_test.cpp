// Every error a loader reports carries a code (logic::Diagnostic::code), so that tools can
// classify it without reading its English message.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "pdbt/bt/json_form.hpp"
#include "pdbt/bt/mission.hpp"
#include "pdbt/bt/run_script.hpp"
#include "pdbt/bt/trace.hpp"
#include "pdbt/bt/xml.hpp"
#include "pdbt/logic/drl.hpp"
#include "pdbt/logic/parser.hpp"
#include "pdbt/sim/campaign.hpp"
#include "pdbt/sim/world_loader.hpp"

using namespace pdbt;

namespace {

// Adds a failure for every diagnostic of `diagnostics` without a code; `what` names the input.
void expect_coded(const std::vector<logic::Diagnostic>& diagnostics, const std::string& what) {
  EXPECT_TRUE(logic::has_errors(diagnostics)) << what << " should not load";
  for (const auto& d : diagnostics) EXPECT_FALSE(d.code.empty()) << what << ": " << format(d);
}

}  // namespace

TEST(DiagnosticCodes, EveryPolicyErrorHasACode) {
  for (std::string text :
       {"atoms { a b }", "atoms { O }", "atoms { a, a }", "levels { a < a }",
        "ontology { A > B; B > A; }", "atoms { a } actions { m } policy P: b -> O m;",
        "atoms { a } actions { m } policy P at x: a -> O m;", "atoms { a } @"})
    expect_coded(logic::parse_policy_text(text, "t.policy").diagnostics, text);
  expect_coded(logic::parse_policy_file("/nonexistent/x.policy").diagnostics, "missing policy");
}

TEST(DiagnosticCodes, EveryDrlErrorHasACode) {
  auto ontology = logic::parse_policy_text("ontology { Bomb; } actions { move }", "o.policy");
  ASSERT_TRUE(ontology.ok());
  for (std::string drl : {"rule \"R\" when Bomb() then", "/* open", "when",
                          "rule \"R\" when Bombe() then insert(new Forbid(\"move\")); end"}) {
    auto result = logic::drl::import_text(drl, "r.drl", *ontology.value, {});
    if (!result.ok()) expect_coded(result.diagnostics, drl);
    for (const auto& d : result.diagnostics) EXPECT_FALSE(d.code.empty()) << format(d);
  }
  for (std::string mapping : {"frobnicate x", "decision A X move", "action \"open"})
    expect_coded(logic::drl::load_mapping_text(mapping, "m.map").diagnostics, mapping);
}

TEST(DiagnosticCodes, EveryTreeErrorHasACode) {
  for (std::string xml :
       {"<root", "<foo/>", "<root BTCPP_format=\"5\"/>", "<root><Bogus/></root>",
        "<root><BehaviorTree ID=\"T\"/></root>",
        "<root BTCPP_format=\"4\"><BehaviorTree ID=\"T\"><Sequence/></BehaviorTree></root>"}) {
    auto doc = bt::load_xml_text(xml, "t.xml");
    if (!doc.ok()) {
      expect_coded(doc.diagnostics, xml);
      continue;
    }
    expect_coded(bt::build_tree(*doc.value).diagnostics, xml);
  }
  for (std::string json : {"{", "[]", "{\"format\": 7, \"trees\": []}", "{\"trees\": [1]}"})
    expect_coded(bt::load_json_text(json, "t.json").diagnostics, json);
}

TEST(DiagnosticCodes, EveryMissionTraceAndScriptErrorHasACode) {
  for (std::string mission : {"{", "[]", "{\"tree\": 3}", "{\"tree\": \"t.xml\", \"bindings\": 1}"})
    expect_coded(bt::load_mission_text(mission, "m.json").diagnostics, mission);
  for (std::string trace :
       {"{", "{\"format\": \"x\"}", "{\"format\": \"pdbt-trace\", \"version\": 2}"})
    expect_coded(bt::read_trace(trace, "t.json").diagnostics, trace);
}

TEST(DiagnosticCodes, EveryWorldAndCampaignErrorHasACode) {
  for (std::string world : {"{", "[]", "{\"format\": \"pdbt-world/9\"}", "{\"floors\": 1}"})
    expect_coded(sim::load_world_text(world, "w.json").diagnostics, world);
  for (std::string campaign : {"{", "{\"format\": \"x\"}"})
    expect_coded(sim::read_campaign(campaign, "c.json").diagnostics, campaign);
}
