// Names from a mission's inputs cannot become markup in report.html: the floor map drawn by the
// simulation (sim::floor_svg) and the report around it escape world, floor, door, waypoint,
// object and property names.
#include <gtest/gtest.h>
#include <tinyxml2.h>

#include "pdbt/mission/report_html.hpp"
#include "pdbt/sim/report.hpp"
#include "sample_report.hpp"

namespace {

using namespace pdbt;

const std::string kEvil = "<script>alert(\"x\")</script> & \"q\" 'a'";

sim::WorldDef evil_world() {
  sim::WorldDef world;
  world.name = kEvil;
  sim::FloorDef floor;
  floor.name = kEvil;
  sim::DoorDef door;
  door.name = kEvil;
  door.to = {1, 0};
  floor.doors.push_back(door);
  sim::WaypointDef waypoint;
  waypoint.name = kEvil;
  waypoint.at = {2, 2};
  floor.waypoints.push_back(waypoint);
  world.floors.push_back(floor);
  return world;
}

sim::SimResult evil_result() {
  sim::SimResult result;
  sim::ObjectState object;
  object.def.name = kEvil;
  object.def.ontology_class = kEvil;
  result.objects.push_back(object);
  sim::PropertyOutcome property;
  property.name = kEvil;
  property.cause = kEvil;
  property.verdict = sim::PropertyOutcome::Verdict::Violated;
  result.summary.properties.push_back(property);
  return result;
}

TEST(ReportInjection, NamesInTheFloorMapStayText) {
  std::string svg = sim::floor_svg(evil_result(), evil_world(), 0);
  EXPECT_EQ(svg.find("<script"), std::string::npos) << svg;
  tinyxml2::XMLDocument doc;
  EXPECT_EQ(doc.Parse(svg.c_str()), tinyxml2::XML_SUCCESS) << doc.ErrorStr();
}

TEST(ReportInjection, ReportWithEvilNamesParsesAndHasNoScript) {
  nlohmann::json report = sample_report();
  report["mission"] = kEvil;
  nlohmann::json floor;
  floor["name"] = kEvil;
  floor["svg"] = sim::floor_svg(evil_result(), evil_world(), 0);
  report["simulation"]["floors"] = nlohmann::json::array();
  report["simulation"]["floors"].push_back(floor);
  std::string page = mission::render_report_html(report);
  EXPECT_EQ(page.find("<script"), std::string::npos);
  tinyxml2::XMLDocument doc;
  ASSERT_EQ(doc.Parse(page.substr(page.find("<html")).c_str()), tinyxml2::XML_SUCCESS)
      << doc.ErrorStr();
}

}  // namespace
