#pragma once
// Plane geometry for the Keepaway skills and state variables, in double precision (Box2D's
// own vectors are float and stay inside world.cpp).

#include <cmath>

namespace game::keepaway {

struct Point {
  double x = 0.0;
  double y = 0.0;
};

inline Point operator+(Point a, Point b) { return {a.x + b.x, a.y + b.y}; }
inline Point operator-(Point a, Point b) { return {a.x - b.x, a.y - b.y}; }
inline Point operator*(double s, Point a) { return {s * a.x, s * a.y}; }
inline double dot(Point a, Point b) { return a.x * b.x + a.y * b.y; }
// sqrt rather than std::hypot: hypot's care for overflow costs several times more, and field
// coordinates are far from overflow.
inline double norm(Point a) { return std::sqrt(a.x * a.x + a.y * a.y); }
inline double distance(Point a, Point b) { return norm(a - b); }

// `a` scaled to length `length` (the zero vector stays zero).
inline Point with_length(Point a, double length) {
  const double n = norm(a);
  return n > 0 ? (length / n) * a : Point{};
}
// `a` shortened to at most `length`.
inline Point clamp_length(Point a, double length) { return norm(a) > length ? with_length(a, length) : a; }

// The cosine of the angle at `vertex` between the rays to `a` and `b` (1 when one is empty).
inline double cos_angle(Point a, Point vertex, Point b) {
  const Point u = a - vertex;
  const Point v = b - vertex;
  const double nn = norm(u) * norm(v);
  return nn == 0 ? 1.0 : dot(u, v) / nn;
}

// The angle at `vertex` between the rays to `a` and `b`, in degrees, 0-180.
inline double angle_deg(Point a, Point vertex, Point b) {
  const Point u = a - vertex;
  const Point v = b - vertex;
  const double nu = norm(u), nv = norm(v);
  if (nu == 0 || nv == 0) return 0.0;
  const double c = dot(u, v) / (nu * nv);
  return std::acos(c > 1 ? 1 : (c < -1 ? -1 : c)) * (180.0 / M_PI);
}

}  // namespace game::keepaway
