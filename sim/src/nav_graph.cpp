#include "pdbt/sim/nav_graph.hpp"

#include <algorithm>
#include <limits>
#include <queue>

#include "geometry.hpp"

namespace pdbt::sim {

namespace {

constexpr double kClearanceMargin_m = 0.05;
// A closed door on a route costs its opening time at this nominal speed (m/s).
constexpr double kDoorPenalty_mps = 1.0;

std::pair<Vec2, Vec2> approach_points(const DoorDef& door) {
  Vec2 mid = midpoint(door.from, door.to);
  Vec2 along = sub(door.to, door.from);
  double len = norm(along);
  Vec2 normal{-along.y / len * door.approach_m, along.x / len * door.approach_m};
  return {add(mid, normal), sub(mid, normal)};
}

}  // namespace

NavGraph::NavGraph(const World& world, double radius_m)
    : world_(&world), clearance_(radius_m + kClearanceMargin_m) {
  const WorldDef& def = world.def();
  for (int f = 0; f < world.floor_count(); ++f) {
    for (const auto& w : def.floors[f].waypoints) nodes_.push_back({f, w.at});
  }
  for (const auto& door : world.doors()) {
    door_node_.push_back(static_cast<int>(nodes_.size()));
    auto [a, b] = approach_points(*door.def);
    nodes_.push_back({door.floor, a});
    nodes_.push_back({door.floor, b});
  }
  edges_.resize(nodes_.size());
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    for (std::size_t j = i + 1; j < nodes_.size(); ++j) {
      if (nodes_[i].floor != nodes_[j].floor) continue;
      if (world.corridor_clear(nodes_[i].floor, nodes_[i].at, nodes_[j].at, clearance_, true)) {
        link(static_cast<int>(i), static_cast<int>(j), Via::Walk, -1);
      }
    }
  }
  for (std::size_t d = 0; d < door_node_.size(); ++d) {
    link(door_node_[d], door_node_[d] + 1, Via::Door, static_cast<int>(d));
  }
  for (std::size_t s = 0; s < def.stairs.size(); ++s) {
    auto bottom = world.find_place(def.stairs[s].bottom), top = world.find_place(def.stairs[s].top);
    auto index_of = [&](const Place& p) {
      for (std::size_t n = 0; n < nodes_.size(); ++n) {
        if (nodes_[n].floor == p.floor && distance(nodes_[n].at, p.at) < 1e-9) return int(n);
      }
      return -1;
    };
    if (bottom && top) link(index_of(*bottom), index_of(*top), Via::Stairs, static_cast<int>(s));
  }
}

void NavGraph::link(int a, int b, Via via, int index) {
  double len = via == Via::Stairs ? world_->def().stairs[index].length_m
                                  : distance(nodes_[a].at, nodes_[b].at);
  edges_[a].push_back({b, len, via, index});
  edges_[b].push_back({a, len, via, index});
}

std::size_t NavGraph::edge_count() const {
  std::size_t n = 0;
  for (const auto& e : edges_) n += e.size();
  return n / 2;
}

double NavGraph::edge_cost(const Edge& e) const {
  if (e.via != Via::Door) return e.length;
  const DoorStateRt& door = world_->doors()[e.index];
  if (door.state == DoorState::Locked) return std::numeric_limits<double>::infinity();
  if (door.state == DoorState::Closed) return e.length + door.def->open_time_s * kDoorPenalty_mps;
  return e.length;
}

std::vector<NavGoal> NavGraph::goals_for(const Place& place) const {
  if (place.kind != Place::Kind::Door) return {{place.floor, place.at}};
  int n = door_node_[place.index];
  return {{nodes_[n].floor, nodes_[n].at}, {nodes_[n + 1].floor, nodes_[n + 1].at}};
}

std::optional<Path> NavGraph::plan(int floor, Vec2 from, const std::vector<NavGoal>& goals) const {
  // Ids: static nodes, then the start, then the goals. Edges touching the start or a goal are
  // found by corridor tests now.
  const int n = static_cast<int>(nodes_.size()), start = n, first_goal = n + 1;
  const int total = first_goal + static_cast<int>(goals.size());
  auto node_at = [&](int id) -> Node {
    if (id < n) return nodes_[id];
    if (id == start) return {floor, from};
    return {goals[id - first_goal].floor, goals[id - first_goal].at};
  };
  auto clear = [&](int a, int b) {
    Node x = node_at(a), y = node_at(b);
    return x.floor == y.floor && world_->corridor_clear(x.floor, x.at, y.at, clearance_, true);
  };
  std::vector<std::vector<Edge>> extra(total);
  for (int g = first_goal; g < total; ++g) {
    for (int u = 0; u <= start; ++u) {
      if (clear(u, g))
        extra[u].push_back({g, distance(node_at(u).at, node_at(g).at), Via::Walk, -1});
      // A goal that coincides with a graph node is reached through it.
      if (u < n && nodes_[u].floor == goals[g - first_goal].floor &&
          distance(nodes_[u].at, goals[g - first_goal].at) < 1e-9) {
        extra[u].push_back({g, 0.0, Via::Walk, -1});
      }
    }
  }
  for (int u = 0; u < n; ++u) {
    if (clear(start, u)) extra[start].push_back({u, distance(from, nodes_[u].at), Via::Walk, -1});
  }
  bool one_floor = std::all_of(goals.begin(), goals.end(),
                               [&](const NavGoal& g) { return g.floor == goals.front().floor; });
  auto heuristic = [&](int id) {
    Node x = node_at(id);
    if (!one_floor || goals.empty() || x.floor != goals.front().floor) return 0.0;
    double h = std::numeric_limits<double>::infinity();
    for (const auto& g : goals) h = std::min(h, distance(x.at, g.at));
    return h;
  };
  std::vector<double> cost(total, std::numeric_limits<double>::infinity());
  std::vector<int> parent(total, -1);
  std::vector<Edge> via(total, Edge{-1, 0, Via::Walk, -1});
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  cost[start] = 0;
  open.push({heuristic(start), start});
  int reached = -1;
  while (!open.empty()) {
    // Not a structured binding: clang before 16 cannot capture one in the lambda below.
    const double f = open.top().first;
    const int u = open.top().second;
    open.pop();
    if (f > cost[u] + heuristic(u) + 1e-12) continue;
    if (u >= first_goal) {
      reached = u;
      break;
    }
    auto relax = [&](const Edge& e, double c) {
      if (cost[u] + c < cost[e.to]) {
        cost[e.to] = cost[u] + c;
        parent[e.to] = u;
        via[e.to] = e;
        open.push({cost[e.to] + heuristic(e.to), e.to});
      }
    };
    if (u < n) {
      for (const Edge& e : edges_[u]) relax(e, edge_cost(e));
    }
    for (const Edge& e : extra[u]) relax(e, e.length);
  }
  if (reached < 0) return std::nullopt;
  Path path;
  for (int id = reached; id != -1; id = parent[id]) {
    Node x = node_at(id);
    path.steps.push_back({x.floor, x.at, via[id].via, via[id].index});
    path.length_m += id == start ? 0.0 : via[id].length;
  }
  std::reverse(path.steps.begin(), path.steps.end());
  // Consecutive duplicates (a goal on a node) are dropped.
  path.steps.erase(std::unique(path.steps.begin(), path.steps.end(),
                               [](const PathStep& a, const PathStep& b) {
                                 return a.floor == b.floor && distance(a.at, b.at) < 1e-9 &&
                                        b.via == Via::Walk;
                               }),
                   path.steps.end());
  return path;
}

}  // namespace pdbt::sim
