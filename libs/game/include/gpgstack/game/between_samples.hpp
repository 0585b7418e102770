#pragma once
// What the exact collision model adds to its margin so that a line separating two
// vehicles at both ends of a step separates them at every instant of the step.
//
// Derivation. Within one step every input is held, so every point p of a vehicle
// moves smoothly, with |p̈| ≤ a_X for all points of vehicle X (bound below). For a
// fixed unit normal n the scalar g(t) = n·p(t) has g'' ≤ a_X, so
// g − chord − (a_X/2)(t − t₀)(t₁ − t) is convex and zero at both ends, hence ≤ 0:
//   n·p(t) ≤ max(n·p(t₀), n·p(t₁)) + a_X·T²/8     for t ∈ [t₀, t₁], T = t₁ − t₀.
// Every point of a rectangle is a fixed convex combination of its corners, so if
// all corners of A satisfy n·v ≤ c − D − a_A T²/8 at t₀ and at t₁, then every
// point of A satisfies n·p ≤ c − D throughout the step; likewise B on the other
// side with a_B. The same line (n, c) at both ends of the step therefore keeps the
// two rectangles 2D apart at every instant. Only each vehicle's own acceleration
// enters, not the relative speed: two cars passing each other fast are covered
// without the large margins that path-length bounds ((s_A + s_B)/2, 1 m at 5 m/s
// and T = 0.2 s) would need. (A bound on the distance between samples from the
// second derivative of the distance itself does not exist: the distance of two
// points passing each other is convex in time and dips below its chord.)
//
// The acceleration of a point at offset r from the reference point of a
// kinematic bicycle (slip angle β held, ψ̇ = ω = v sin β / lr) is
//   v̇·e_v + v·ω·e_v⊥ + ω̇·J r − ω²·r,   ω̇ = v̇ sin β / lr,
// so a ≤ A + V·Ω + (A sin β_max / lr + Ω²)·R with A ≥ |v̇|, V ≥ |v|,
// Ω = V sin β_max / lr and R the largest corner distance from the reference
// point. A double integrator's points all accelerate by v̇ (ψ is constant); a
// constant-velocity or stationary vehicle's by nothing.
#include "gpgstack/game/game_definition.hpp"

namespace gpgstack::game {

/// Bound on |v| of the vehicle over `duration` seconds from speed v0: |v0| plus
/// its largest acceleration input over that time (friction only slows it).
double speed_bound(const Vehicle& vehicle, double v0, double duration);

/// Bound on the acceleration of every point of the vehicle's rectangle during a
/// step with its input held, at speeds up to speed_bound, m/s².
double body_point_acceleration_bound(const Vehicle& vehicle, double speed_bound);

/// a·ts²/8: how far beyond the larger of its two end values a point's projection
/// on a fixed direction can go during a step of ts seconds, at acceleration ≤ a.
double between_samples_swing(double acceleration, double ts);

}  // namespace gpgstack::game
