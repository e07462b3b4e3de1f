// The HTML report renders every section, escapes what it shows and is well-formed XML.
#include <gtest/gtest.h>
#include <tinyxml2.h>

#include "pdbt/mission/html.hpp"
#include "pdbt/mission/report_chart_svg.hpp"
#include "pdbt/mission/report_html.hpp"
#include "sample_report.hpp"

using namespace pdbt::mission;

TEST(ReportHtml, IsWellFormedXml) {
  std::string page = render_report_html(sample_report());
  tinyxml2::XMLDocument doc;
  // tinyxml2 does not take the DOCTYPE line; the rest must parse as XML.
  std::string body = page.substr(page.find("<html"));
  ASSERT_EQ(doc.Parse(body.c_str()), tinyxml2::XML_SUCCESS) << doc.ErrorStr();
}

TEST(ReportHtml, HasEveryMainSection) {
  std::string page = render_report_html(sample_report());
  for (const char* id : {"summary", "policies", "ontology", "tree", "properties", "probabilities",
                         "simulation", "log"}) {
    EXPECT_NE(page.find(std::string("<section id=\"") + id + "\">"), std::string::npos) << id;
  }
}

TEST(ReportHtml, EscapesUserText) {
  std::string page = render_report_html(sample_report());
  EXPECT_EQ(page.find("Evil<script>"), std::string::npos);
  EXPECT_NE(page.find("Evil&lt;script&gt;"), std::string::npos);
}

TEST(ReportHtml, WritesPoliciesInTheThesisNotation) {
  EXPECT_EQ(thesis_notation("(A | B) & !C -> O move"), "(A \u2228 B) \u2227 \u00acC \u2283 O move");
  EXPECT_EQ(thesis_notation("a <-> b && c || d"), "a \u2194 b \u2227 c \u2228 d");
  std::string page = render_report_html(sample_report());
  EXPECT_NE(page.find("Boobytrap \u2283 F move \u2227 F search"), std::string::npos);
}

TEST(ReportHtml, ExplainsWitnessesInWords) {
  std::string page = render_report_html(sample_report());
  EXPECT_NE(page.find("when Boobytrap and not operatorSaysMove"), std::string::npos);
}

TEST(ReportHtml, ExplainsNumericWitnessesAsIntervals) {
  nlohmann::json report = sample_report();
  auto& witness = report["policies"]["check"]["conflicts"][0]["witness"];
  witness["battery"] = {{"min", 0}, {"max", 24}};
  witness["distance"] = {{"min", 1.5}, {"min_open", true}, {"except", {2}}};
  std::string page = render_report_html(report);
  EXPECT_NE(page.find("battery in [0, 24]"), std::string::npos);
  EXPECT_NE(page.find("distance in (1.5, +inf) except 2"), std::string::npos);
}

TEST(ReportHtml, ShowsCounterexampleTickByTickWithReplay) {
  std::string page = render_report_html(sample_report());
  EXPECT_NE(page.find("counterexample"), std::string::npos);
  EXPECT_NE(page.find("MainTree/Move \u2192 RUNNING"), std::string::npos);
  EXPECT_NE(page.find("reproduced"), std::string::npos);
  EXPECT_NE(page.find("up to depth 20"), std::string::npos);
}

TEST(ReportHtml, MissingPartsSayNotRun) {
  std::string page = render_report_html(nlohmann::json{{"mission", "m.json"}, {"status", "error"}});
  EXPECT_NE(page.find("not run"), std::string::npos);
  tinyxml2::XMLDocument doc;
  EXPECT_EQ(doc.Parse(page.substr(page.find("<html")).c_str()), tinyxml2::XML_SUCCESS);
}

TEST(ReportHtml, HistogramCountsEveryValue) {
  std::string svg = render_histogram_svg({1, 1, 2, 10}, 3, "s");
  EXPECT_NE(svg.find("3 runs in [1, 4)"), std::string::npos);
  EXPECT_NE(svg.find("1 runs in [7, 10)"), std::string::npos);
  EXPECT_NE(render_histogram_svg({}, 3, "s").find("no runs"), std::string::npos);
}

TEST(ReportHtml, ProbabilitiesTableGivesIntervalsBoundsVerdictsAndMonteCarlo) {
  std::string page = render_report_html(sample_report());
  EXPECT_NE(page.find("MDP, 8 states, 21 transitions."), std::string::npos);
  EXPECT_NE(page.find("<td>[0.020929, 0.0309]</td><td>1e-12</td>"), std::string::npos);
  EXPECT_NE(page.find("violated</span> at most 0.01"), std::string::npos);
  EXPECT_NE(page.find("<td>[4.98, inf]</td>"), std::string::npos);
  EXPECT_NE(page.find("<td>reach within 3</td>"), std::string::npos);
  EXPECT_NE(page.find("0.025 in [0.0178, 0.035], 2000 runs"), std::string::npos);
  EXPECT_NE(page.find("length&lt;b&gt;"), std::string::npos);
}

TEST(ReportHtml, BoundedReachPropertyGetsItsCurve) {
  std::string page = render_report_html(sample_report());
  EXPECT_NE(page.find("<h3>P(fire-early within k), k = 1..3</h3>"), std::string::npos);
  EXPECT_NE(page.find("class=\"curve\""), std::string::npos);
  EXPECT_NE(page.find("class=\"band\""), std::string::npos);  // min and max differ
}

TEST(ReportHtml, MissionWithoutProbabilitiesSaysSo) {
  nlohmann::json report = sample_report();
  report.erase("probabilistic");
  std::string page = render_report_html(report);
  EXPECT_NE(page.find("The mission has no probabilistic property"), std::string::npos);
}

TEST(ReportChart, CurveHasAPointPerKAndABandOnlyForAnMdp) {
  std::string dtmc = render_curve_svg({0.1, 0.2, 0.3}, {0.1, 0.2, 0.3}, "P");
  EXPECT_NE(dtmc.find("points=\"40,116.67 275,63.33 510,10\""), std::string::npos) << dtmc;
  EXPECT_EQ(dtmc.find("class=\"band\""), std::string::npos);
  EXPECT_NE(dtmc.find(">0.3</text>"), std::string::npos);  // the top of the y axis
  EXPECT_NE(dtmc.find(">k = 3</text>"), std::string::npos);
  std::string mdp = render_curve_svg({0.0, 0.1}, {0.1, 0.2}, "P");
  EXPECT_NE(mdp.find("class=\"band\""), std::string::npos);
  EXPECT_NE(render_curve_svg({}, {}, "P").find("no values"), std::string::npos);
}

TEST(Html, EscapesMarkupAndDropsControlCharacters) {
  EXPECT_EQ(html::escape("a<b>&\"'\x01"), "a&lt;b&gt;&amp;&quot;&#39;");
  EXPECT_EQ(html::number(3.50), "3.5");
  EXPECT_EQ(html::number(12.0), "12");
}
