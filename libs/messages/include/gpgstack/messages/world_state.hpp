#pragma once
// The world as perception sees it at one instant (idl/world_state.idl).
#include "gpgstack/names/name_table.hpp"

#include <array>
#include <cstdint>
#include <vector>

namespace gpgstack::messages {

/// The wire order of idl/world_state.idl (game::VehicleRole has the same order;
/// gpgstack::conversions maps the two).
enum class VehicleRole : std::uint8_t { Human, Autonomous, Obstacle };

inline constexpr names::NameTable kVehicleRoleNames{
    std::pair{VehicleRole::Human, std::string_view("human")},
    std::pair{VehicleRole::Autonomous, std::string_view("autonomous")},
    std::pair{VehicleRole::Obstacle, std::string_view("obstacle")}};

inline const char* to_string(VehicleRole role) { return kVehicleRoleNames.name(role).data(); }

struct VehicleState {
  int id = 0;
  VehicleRole role = VehicleRole::Human;
  double px = 0.0;                             ///< m, road frame
  double py = 0.0;                             ///< m
  double heading = 0.0;                        ///< rad
  double speed = 0.0;                          ///< m/s
  double length = 0.0;                         ///< m, the vehicle rectangle
  double width = 0.0;                          ///< m
  std::array<double, 2> last_input{0.0, 0.0};  ///< input applied over the last step
  bool operator==(const VehicleState&) const = default;
};

struct WorldState {
  std::uint64_t cycle = 0;
  std::int64_t stamp_ns = 0;  ///< perception time of the states
  std::vector<VehicleState> vehicles;
  bool operator==(const WorldState&) const = default;
};

}  // namespace gpgstack::messages
