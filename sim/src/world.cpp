#include "pdbt/sim/world.hpp"

#include <box2d/box2d.h>

#include <cmath>

#include "geometry.hpp"

namespace pdbt::sim {

namespace {

// Stops at the first wall or blocking door of one floor; skips robots and other floors.
class SightBlocked : public b2RayCastCallback {
 public:
  explicit SightBlocked(std::uint16_t category) : category_(category) {}
  float ReportFixture(b2Fixture* fixture, const b2Vec2&, const b2Vec2&, float) override {
    if ((fixture->GetFilterData().categoryBits & category_) == 0) return -1.0f;
    if (fixture->GetUserData().pointer == static_cast<std::uintptr_t>(FixtureKind::Robot)) {
      return -1.0f;
    }
    blocked = true;
    return 0.0f;
  }
  bool blocked = false;

 private:
  std::uint16_t category_;
};

b2Vec2 to_b2(Vec2 v) {
  return {static_cast<float>(v.x), static_cast<float>(v.y)};
}

}  // namespace

World::World(const WorldDef& def, std::vector<ObjectState> extra)
    : def_(&def), physics_(std::make_unique<b2World>(b2Vec2(0.0f, 0.0f))) {
  for (int f = 0; f < floor_count(); ++f) build_floor(f);
  for (auto& o : extra) objects_.push_back(std::move(o));
}

World::~World() = default;

b2Body* World::make_static_box(int floor, Vec2 a, Vec2 b, double thickness, FixtureKind kind) {
  b2BodyDef body_def;
  body_def.position = to_b2({(a.x + b.x) / 2, (a.y + b.y) / 2});
  body_def.angle = static_cast<float>(std::atan2(b.y - a.y, b.x - a.x));
  b2Body* body = physics_->CreateBody(&body_def);
  b2PolygonShape box;
  box.SetAsBox(static_cast<float>(distance(a, b) / 2), static_cast<float>(thickness / 2));
  b2FixtureDef fixture;
  fixture.shape = &box;
  fixture.filter.categoryBits = category(floor);
  fixture.filter.maskBits = category(floor);
  fixture.userData.pointer = static_cast<std::uintptr_t>(kind);
  body->CreateFixture(&fixture);
  return body;
}

void World::build_floor(int index) {
  const FloorDef& floor = def_->floors[index];
  for (const auto& wall : floor.walls) {
    if (wall.points.size() == 2) {
      make_static_box(index, wall.points[0], wall.points[1], wall.thickness_m, FixtureKind::Wall);
      continue;
    }
    b2BodyDef body_def;
    b2Body* body = physics_->CreateBody(&body_def);
    std::vector<b2Vec2> points;
    for (Vec2 p : wall.points) points.push_back(to_b2(p));
    b2PolygonShape shape;
    shape.Set(points.data(), static_cast<int>(points.size()));
    b2FixtureDef fixture;
    fixture.shape = &shape;
    fixture.filter.categoryBits = category(index);
    fixture.filter.maskBits = category(index);
    fixture.userData.pointer = static_cast<std::uintptr_t>(FixtureKind::Wall);
    body->CreateFixture(&fixture);
  }
  for (const auto& door : floor.doors) {
    DoorStateRt rt{&door, index, door.state,
                   make_static_box(index, door.from, door.to, door.thickness_m, FixtureKind::Door)};
    rt.body->SetEnabled(door.state != DoorState::Open);
    doors_.push_back(rt);
  }
  for (const auto& object : floor.objects) objects_.push_back({object, index, false});
}

std::optional<int> World::find_floor(const std::string& name) const {
  for (int f = 0; f < floor_count(); ++f) {
    if (def_->floors[f].name == name) return f;
  }
  return std::nullopt;
}

std::optional<int> World::find_door(const std::string& name) const {
  for (std::size_t i = 0; i < doors_.size(); ++i) {
    if (doors_[i].def->name == name) return static_cast<int>(i);
  }
  return std::nullopt;
}

std::optional<int> World::find_object(const std::string& name) const {
  for (std::size_t i = 0; i < objects_.size(); ++i) {
    if (objects_[i].def.name == name) return static_cast<int>(i);
  }
  return std::nullopt;
}

std::optional<Place> World::find_place(const std::string& name) const {
  for (int f = 0; f < floor_count(); ++f) {
    for (const auto& w : def_->floors[f].waypoints) {
      if (w.name == name) return Place{Place::Kind::Waypoint, f, w.at, -1};
    }
  }
  if (auto d = find_door(name)) {
    const DoorStateRt& door = doors_[*d];
    return Place{Place::Kind::Door, door.floor, midpoint(door.def->from, door.def->to), *d};
  }
  if (auto o = find_object(name)) {
    return Place{Place::Kind::Object, objects_[*o].floor, objects_[*o].def.at, *o};
  }
  return std::nullopt;
}

void World::set_door_open(int door, bool open) {
  DoorStateRt& d = doors_[door];
  if (d.state == DoorState::Locked) return;
  d.state = open ? DoorState::Open : DoorState::Closed;
  d.body->SetEnabled(!open);
}

bool World::line_of_sight(int floor, Vec2 a, Vec2 b) const {
  if (distance(a, b) < 1e-6) return true;
  SightBlocked callback(category(floor));
  physics_->RayCast(&callback, to_b2(a), to_b2(b));
  return !callback.blocked;
}

bool World::corridor_clear(int floor, Vec2 a, Vec2 b, double r, bool doors_block) const {
  double len = distance(a, b);
  if (len < 1e-6) return !inside_wall(floor, a);
  Vec2 n{-(b.y - a.y) / len * r, (b.x - a.x) / len * r};
  for (double side : {0.0, 1.0, -1.0}) {
    Vec2 off{n.x * side, n.y * side};
    if (!line_of_sight(floor, add(a, off), add(b, off))) return false;
  }
  if (doors_block) {
    for (const auto& d : doors_) {
      if (d.floor != floor) continue;
      if (segment_distance(a, b, d.def->from, d.def->to) < r + d.def->thickness_m / 2) {
        return false;
      }
    }
  }
  return !inside_wall(floor, a) && !inside_wall(floor, b);
}

bool World::inside_wall(int floor, Vec2 p) const {
  b2Vec2 q = to_b2(p);
  for (b2Body* body = physics_->GetBodyList(); body; body = body->GetNext()) {
    for (b2Fixture* f = body->GetFixtureList(); f; f = f->GetNext()) {
      if (f->GetUserData().pointer != static_cast<std::uintptr_t>(FixtureKind::Wall)) continue;
      if ((f->GetFilterData().categoryBits & category(floor)) && f->TestPoint(q)) return true;
    }
  }
  return false;
}

}  // namespace pdbt::sim
