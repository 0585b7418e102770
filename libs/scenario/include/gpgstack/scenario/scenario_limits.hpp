#pragma once
// What a scenario file may say: bounds past which a value is a mistake rather than a
// scene (a speed of 1e6 m/s, a steering angle past full lock, 2000 vehicles). The
// reader refuses values outside them with the key and the bound.
namespace gpgstack::scenario::limits {

/// Vehicles in one scene, obstacles included: a planner's neighbourhood on a road
/// (the message bounds of libs/messages are at least these, checked at compile time
/// in libs/conversions' test).
inline constexpr int kMaxVehicles = 16;
/// Parameters (cost weights θ) of one vehicle: a handful per cost term.
inline constexpr int kMaxParametersPerVehicle = 32;
/// Stages of the horizon: 100 × 0.2 s = 20 s of look-ahead, far past what a
/// real-time game plan is solved for (the paper: 15).
inline constexpr int kMaxHorizon = 100;
/// Sampling time [s]: RK4 with the input held is accurate for steps of a second
/// at most; below 10 ms a 200 ms deadline cannot hold a useful horizon.
inline constexpr double kMinSamplingTime = 0.01;
inline constexpr double kMaxSamplingTime = 1.0;
/// Closed-loop steps of one run.
inline constexpr int kMaxSteps = 100000;
/// Speed [m/s]: 80 m/s = 288 km/h forward, 20 m/s in reverse.
inline constexpr double kMaxSpeed = 80.0;
inline constexpr double kMaxReverseSpeed = 20.0;
/// Longitudinal acceleration bound [m/s²]: 15 m/s² ≈ 1.5 g, beyond any road tyre.
inline constexpr double kMaxAcceleration = 15.0;
/// Steering angle bound [rad]: 1.2 rad ≈ 69°, past any car's full lock.
inline constexpr double kMaxSteering = 1.2;
/// Vehicle half-lengths lr, lf and width [m]: from a scooter to a road train.
inline constexpr double kMinDimension = 0.1;
inline constexpr double kMaxDimension = 30.0;
/// Coordinates of positions and road lines [m]: a scene of ±100 km.
inline constexpr double kMaxCoordinate = 1e5;
/// Cost weights and parameter values: nonnegative (a negative weight rewards what
/// the term penalizes) and at most this.
inline constexpr double kMaxWeight = 1e6;
/// Distance the exact collision model keeps between vehicles [m]: more than a
/// few metres would keep cars out of adjacent lanes.
inline constexpr double kMaxCollisionMargin = 10.0;
/// Friction μ in v̇ = a − μv [1/s].
inline constexpr double kMaxFriction = 10.0;

}  // namespace gpgstack::scenario::limits
