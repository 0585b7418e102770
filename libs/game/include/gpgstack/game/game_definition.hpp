#pragma once
// Everything that defines one generalized potential game: the vehicles and their
// models, who decides, the parameter vector θ, cost terms, collision pairs, road,
// sampling time and horizon. Built from a scenario file (scenario.hpp); nothing
// about a particular scenario is hard-coded.
#include "gpgstack/game/collision.hpp"
#include "gpgstack/game/cost_terms.hpp"
#include "gpgstack/game/dynamics.hpp"
#include "gpgstack/game/road.hpp"
#include "gpgstack/names/name_table.hpp"

#include <array>
#include <string>
#include <vector>

namespace gpgstack::game {

/// Who a vehicle is in the game. The order is the wire order of
/// messages::VehicleRole (idl/world_state.idl); gpgstack::conversions maps the two
/// by name, and its test checks every value.
enum class VehicleRole { Human, Autonomous, Obstacle };

/// The roles' names in scenario files and logs.
inline constexpr names::NameTable kVehicleRoleNames{
    std::pair{VehicleRole::Human, std::string_view("human")},
    std::pair{VehicleRole::Autonomous, std::string_view("autonomous")},
    std::pair{VehicleRole::Obstacle, std::string_view("obstacle")}};

struct Vehicle {
  std::string name;
  VehicleRole role = VehicleRole::Obstacle;
  DynamicsModel dynamics = DynamicsModel::Stationary;
  DynamicsParameters dynamics_parameters;
  VehicleShape shape;
  std::vector<double> input_lower;  ///< size input_size(dynamics)
  std::vector<double> input_upper;
  bool road_boundary = false;  ///< keep this vehicle's corners on the road (ALM constraints)
};

/// One entry of θ, owned by a vehicle.
struct Parameter {
  std::string name;
  int vehicle = 0;
  double value = 0.0;
};

struct GameDefinition {
  double ts = 0.2;
  int horizon = 15;
  /// Stages of its last plan a car applies while no newer plan comes (the plan
  /// shifted, stage after stage) before it brakes (a safe stop): the contingency
  /// every plan is checked for (planning::PlanChecker's braking tail), and what the
  /// planner's fallback and the car's controller do. 1 … horizon.
  int fallback_stages = 5;
  std::vector<Vehicle> vehicles;
  /// Vehicles that decide (GPG players), in the order of the decision vector.
  std::vector<int> players;
  std::vector<Parameter> parameters;
  /// Each player's private terms (term owner: the player listed with it).
  std::vector<std::pair<int, CostTerm>> private_terms;
  /// Terms in every player's cost, counted once in the potential.
  std::vector<CostTerm> shared_terms;
  std::vector<std::array<int, 2>> collision_pairs;
  CollisionSettings collision;
  Road road;

  /// θ as a vector, in parameter order.
  std::vector<double> parameter_values() const;
  /// Index of the parameter `name` of vehicle `vehicle`, or −1.
  int parameter_index(int vehicle, const std::string& name) const;
  /// Index of the vehicle called `name`, or −1.
  int vehicle_index(const std::string& name) const;
  /// Every pair of vehicles (a < b) of which at least one decides: the pairs whose
  /// distance a plan can change (two obstacles are nobody's to move).
  std::vector<std::array<int, 2>> pairs_with_a_player() const;
};

}  // namespace gpgstack::game
