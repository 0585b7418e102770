#include "gpgstack/game/separation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace gpgstack::game {
namespace {

using P = Point<double>;

double point_segment_distance(const P& p, const P& s0, const P& s1) {
  const P d = s1 - s0;
  const double len2 = d.squaredNorm();
  const double t = len2 > 0 ? std::clamp((p - s0).dot(d) / len2, 0.0, 1.0) : 0.0;
  return (p - (s0 + t * d)).norm();
}

/// Gap of the projections of a and b on the unit axis n (negative: overlap).
double gap_along(const P& n, const Quad& a, const Quad& b) {
  double a_lo = std::numeric_limits<double>::infinity(), a_hi = -a_lo, b_lo = a_lo, b_hi = -a_lo;
  for (const P& v : a) {
    const double s = n.dot(v);
    a_lo = std::min(a_lo, s);
    a_hi = std::max(a_hi, s);
  }
  for (const P& v : b) {
    const double s = n.dot(v);
    b_lo = std::min(b_lo, s);
    b_hi = std::max(b_hi, s);
  }
  return std::max(b_lo - a_hi, a_lo - b_hi);
}

/// The largest projection gap over the edge normals of both (the SAT measure).
double largest_gap(const Quad& a, const Quad& b) {
  double best = -std::numeric_limits<double>::infinity();
  for (const Quad* q : {&a, &b})
    for (int i = 0; i < 4; ++i) {
      const P e = (*q)[(i + 1) % 4] - (*q)[i];
      const double len = e.norm();
      if (len <= 0) continue;
      best = std::max(best, gap_along(P(-e.y() / len, e.x() / len), a, b));
    }
  return best;
}

}  // namespace

SeparatingAxis best_separating_axis(const Quad& a, const Quad& b) {
  SeparatingAxis best;
  best.gap = -std::numeric_limits<double>::infinity();
  for (const Quad* q : {&a, &b})
    for (int i = 0; i < 4; ++i) {
      const P e = (*q)[(i + 1) % 4] - (*q)[i];
      const double len = e.norm();
      if (len <= 0) continue;
      for (const double sense : {1.0, -1.0}) {
        const P n = sense * P(-e.y() / len, e.x() / len);
        double a_hi = -std::numeric_limits<double>::infinity();
        double b_lo = std::numeric_limits<double>::infinity();
        for (const P& v : a) a_hi = std::max(a_hi, n.dot(v));
        for (const P& v : b) b_lo = std::min(b_lo, n.dot(v));
        if (b_lo - a_hi > best.gap) best = {n, 0.5 * (a_hi + b_lo), b_lo - a_hi};
      }
    }
  return best;
}

bool overlap(const Quad& a, const Quad& b) { return largest_gap(a, b) < 0.0; }

double signed_distance(const Quad& a, const Quad& b) {
  const double gap = largest_gap(a, b);
  if (gap < 0.0) return gap;  // overlapping: −(penetration depth)
  double d = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      d = std::min(d, point_segment_distance(a[i], b[j], b[(j + 1) % 4]));
      d = std::min(d, point_segment_distance(b[i], a[j], a[(j + 1) % 4]));
    }
  return d;
}

}  // namespace gpgstack::game
