// SVG drawing of one floor after a run (report.hpp).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

#include "pdbt/logic/markup.hpp"
#include "pdbt/sim/report.hpp"

namespace pdbt::sim {

namespace {

constexpr double kScale = 40.0;  // pixels per metre
constexpr double kMargin_m = 1.5;

struct Frame {
  double min_x, min_y, max_x, max_y;
  double x(double v) const { return (v - min_x + kMargin_m) * kScale; }
  double y(double v) const { return (max_y - v + kMargin_m) * kScale; }  // y up
  double width() const { return (max_x - min_x + 2 * kMargin_m) * kScale; }
  double height() const { return (max_y - min_y + 2 * kMargin_m) * kScale; }
};

Frame frame_of(const FloorDef& floor) {
  Frame f{std::numeric_limits<double>::max(), std::numeric_limits<double>::max(),
          std::numeric_limits<double>::lowest(), std::numeric_limits<double>::lowest()};
  auto grow = [&](Vec2 p) {
    f.min_x = std::min(f.min_x, p.x), f.min_y = std::min(f.min_y, p.y);
    f.max_x = std::max(f.max_x, p.x), f.max_y = std::max(f.max_y, p.y);
  };
  for (const auto& w : floor.walls) std::for_each(w.points.begin(), w.points.end(), grow);
  for (const auto& w : floor.waypoints) grow(w.at);
  if (f.min_x > f.max_x) f = {0, 0, 1, 1};
  return f;
}

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.1f", v);
  return b;
}

void draw_walls(std::ostream& o, const Frame& f, const FloorDef& floor) {
  for (const auto& w : floor.walls) {
    if (w.points.size() == 2) {
      o << "<line x1='" << num(f.x(w.points[0].x)) << "' y1='" << num(f.y(w.points[0].y))
        << "' x2='" << num(f.x(w.points[1].x)) << "' y2='" << num(f.y(w.points[1].y))
        << "' stroke='#333' stroke-width='" << num(std::max(2.0, w.thickness_m * kScale))
        << "'/>\n";
      continue;
    }
    o << "<polygon fill='#999' points='";
    for (Vec2 p : w.points) o << num(f.x(p.x)) << "," << num(f.y(p.y)) << " ";
    o << "'/>\n";
  }
}

void draw_doors(std::ostream& o, const Frame& f, const SimResult& r, const WorldDef& world,
                int floor) {
  std::size_t index = 0;
  for (int fl = 0; fl < static_cast<int>(world.floors.size()); ++fl) {
    for (const auto& d : world.floors[static_cast<std::size_t>(fl)].doors) {
      DoorState st = index < r.doors.size() ? r.doors[index] : d.state;
      ++index;
      if (fl != floor) continue;
      const char* colour = st == DoorState::Open     ? "#7c7"
                           : st == DoorState::Locked ? "#a00"
                                                     : "#c84";
      o << "<line x1='" << num(f.x(d.from.x)) << "' y1='" << num(f.y(d.from.y)) << "' x2='"
        << num(f.x(d.to.x)) << "' y2='" << num(f.y(d.to.y)) << "' stroke='" << colour
        << "' stroke-width='5'" << (st == DoorState::Open ? " stroke-dasharray='4 3'" : "")
        << "><title>" << logic::xml_escape(d.name) << " (" << to_string(st) << ")</title></line>\n";
    }
  }
}

void draw_path(std::ostream& o, const Frame& f, const SimResult& r, int floor) {
  // One polyline per run of points with the same floor and the same motion permission.
  std::vector<std::pair<Vec2, bool>> run;
  auto flush = [&]() {
    if (run.size() >= 2) {
      o << "<polyline fill='none' stroke-width='2' stroke='"
        << (run.front().second ? "#d22" : "#26c") << "' points='";
      for (const auto& [p, forbidden] : run) o << num(f.x(p.x)) << "," << num(f.y(p.y)) << " ";
      o << "'/>\n";
    }
    run.clear();
  };
  for (std::size_t i = 0; i < r.path.size(); ++i) {
    int tick = r.path_tick[i];
    bool forbidden = tick >= 1 && r.ticks[static_cast<std::size_t>(tick - 1)].move_forbidden;
    if (r.path[i].floor != floor) {
      flush();
      continue;
    }
    if (!run.empty() && run.back().second != forbidden) {
      Vec2 last = run.back().first;
      flush();
      run.push_back({last, forbidden});
    }
    run.push_back({r.path[i].at, forbidden});
  }
  flush();
}

void draw_markers(std::ostream& o, const Frame& f, const SimResult& r, const WorldDef& world,
                  int floor) {
  for (const auto& wp : world.floors[static_cast<std::size_t>(floor)].waypoints) {
    o << "<circle cx='" << num(f.x(wp.at.x)) << "' cy='" << num(f.y(wp.at.y))
      << "' r='3' fill='#555'/><text x='" << num(f.x(wp.at.x) + 5) << "' y='"
      << num(f.y(wp.at.y) - 5) << "' font-size='10' fill='#555'>" << logic::xml_escape(wp.name)
      << "</text>\n";
  }
  for (const auto& obj : r.objects) {
    if (obj.floor != floor) continue;
    o << "<circle cx='" << num(f.x(obj.def.at.x)) << "' cy='" << num(f.y(obj.def.at.y)) << "' r='"
      << num(std::max(4.0, obj.def.radius_m * kScale)) << "' fill='"
      << (obj.removed ? "none" : "#e80") << "' stroke='#e80' stroke-width='2'"
      << (obj.def.hidden ? " stroke-dasharray='2 2'" : "") << "><title>"
      << logic::xml_escape(obj.def.name) << " (" << logic::xml_escape(obj.def.ontology_class)
      << ")</title></circle>\n";
  }
  for (const auto& t : r.ticks) {
    if (t.pose.floor != floor) continue;
    for (int s : t.sighted) {
      const auto& obj = r.objects[static_cast<std::size_t>(s)];
      o << "<line x1='" << num(f.x(t.pose.at.x)) << "' y1='" << num(f.y(t.pose.at.y)) << "' x2='"
        << num(f.x(obj.def.at.x)) << "' y2='" << num(f.y(obj.def.at.y))
        << "' stroke='#e80' stroke-dasharray='3 3'/>\n";
    }
  }
  for (const auto& p : r.summary.properties) {
    if (p.verdict != PropertyOutcome::Verdict::Violated || p.floor != floor) continue;
    o << "<text x='" << num(f.x(p.at.x) - 6) << "' y='" << num(f.y(p.at.y) + 6)
      << "' font-size='18' fill='#d00'>&#x2716;<title>" << logic::xml_escape(p.name) << " at tick "
      << p.tick << ": " << logic::xml_escape(p.cause) << "</title></text>\n";
  }
}

}  // namespace

std::string floor_svg(const SimResult& result, const WorldDef& world, int floor) {
  const FloorDef& def = world.floors[static_cast<std::size_t>(floor)];
  Frame f = frame_of(def);
  std::ostringstream o;
  o << "<svg xmlns='http://www.w3.org/2000/svg' width='" << num(f.width()) << "' height='"
    << num(f.height() + 20) << "' font-family='sans-serif'>\n"
    << "<rect width='100%' height='100%' fill='white'/>\n<text x='10' y='16' font-size='13'>"
    << logic::xml_escape(world.name) << " - floor " << logic::xml_escape(def.name)
    << " (path: blue = motion allowed, red = motion forbidden)</text>\n<g "
       "transform='translate(0,20)'>\n";
  draw_walls(o, f, def);
  draw_doors(o, f, result, world, floor);
  draw_path(o, f, result, floor);
  draw_markers(o, f, result, world, floor);
  o << "</g>\n</svg>\n";
  return o.str();
}

}  // namespace pdbt::sim
