#pragma once
// Small 2D helpers on sim::Vec2 (metres).
#include <algorithm>
#include <cmath>

#include "pdbt/sim/world_def.hpp"

namespace pdbt::sim {

inline Vec2 add(Vec2 a, Vec2 b) {
  return {a.x + b.x, a.y + b.y};
}
inline Vec2 sub(Vec2 a, Vec2 b) {
  return {a.x - b.x, a.y - b.y};
}
inline Vec2 scale(Vec2 a, double s) {
  return {a.x * s, a.y * s};
}
inline double dot(Vec2 a, Vec2 b) {
  return a.x * b.x + a.y * b.y;
}
inline double cross(Vec2 a, Vec2 b) {
  return a.x * b.y - a.y * b.x;
}
inline double norm(Vec2 a) {
  return std::hypot(a.x, a.y);
}
inline double distance(Vec2 a, Vec2 b) {
  return norm(sub(a, b));
}
inline Vec2 midpoint(Vec2 a, Vec2 b) {
  return {(a.x + b.x) / 2, (a.y + b.y) / 2};
}

/// The angle in (-pi, pi] equal to `a` modulo 2 pi.
inline double wrap_angle(double a) {
  a = std::fmod(a + M_PI, 2 * M_PI);
  if (a <= 0) a += 2 * M_PI;
  return a - M_PI;
}

/// Distance from point p to segment a-b.
inline double point_segment_distance(Vec2 p, Vec2 a, Vec2 b) {
  Vec2 ab = sub(b, a);
  double len2 = dot(ab, ab);
  double t = len2 > 0 ? std::clamp(dot(sub(p, a), ab) / len2, 0.0, 1.0) : 0.0;
  return distance(p, add(a, scale(ab, t)));
}

/// Distance between segments a-b and c-d (0 when they cross).
inline double segment_distance(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
  double d1 = cross(sub(b, a), sub(c, a)), d2 = cross(sub(b, a), sub(d, a));
  double d3 = cross(sub(d, c), sub(a, c)), d4 = cross(sub(d, c), sub(b, c));
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) {
    return 0.0;
  }
  return std::min({point_segment_distance(a, c, d), point_segment_distance(b, c, d),
                   point_segment_distance(c, a, b), point_segment_distance(d, a, b)});
}

}  // namespace pdbt::sim
