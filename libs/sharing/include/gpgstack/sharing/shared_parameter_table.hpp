#pragma once
// The parameters other autonomous cars shared with this one: every received value
// is checked, and the last good value of each car is kept until it expires. A
// refused value is counted by reason and leaves the last good value in use.
//
// Checks, in this order (Rejection names them):
//   - the sender: the value came on the topic of the vehicle it names (with DDS
//     Security only that vehicle's identity may write its topic, so this binds
//     the vehicle id to the sender's identity), and it is not this car's own id;
//   - the game: an autonomous car of this game, with its structure (own_parameters.hpp);
//   - physical bounds (parameter_bounds.hpp), non-finite values included;
//   - time: not stamped in the future, not expired on arrival;
//   - version: not started ahead of this clock (parameter_version.hpp: a forged
//     version far ahead would make every real one "old"), not older than the
//     last accepted one, and a repeated version must repeat the values (a
//     refresh that only extends the validity).
// Malformed samples the transport refuses before they reach here are counted
// with reject_malformed().
#include "gpgstack/game/game_definition.hpp"
#include "gpgstack/messages/vehicle_parameters.hpp"
#include "gpgstack/names/name_table.hpp"
#include "gpgstack/sharing/parameter_bounds.hpp"

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace gpgstack::sharing {

enum class Rejection {
  Malformed,           ///< refused by the transport (bad sizes, NaN, ...)
  WrongSender,         ///< the vehicle id is not that of the topic's vehicle, or is our own
  NotTheGame,          ///< not an autonomous car of this game, or another structure
  OutOfBounds,         ///< outside the physical bounds
  FutureStamp,         ///< stamped further ahead than the bounds allow
  Expired,             ///< valid_until already past on arrival
  OldVersion,          ///< older than the last accepted version
  ConflictingVersion,  ///< the last accepted version again, with other values
  ImplausibleVersion,  ///< a version whose sender would have started in the future
};
inline constexpr std::size_t kRejectionCount = 9;
inline constexpr names::NameTable kRejectionNames{
    std::pair{Rejection::Malformed, std::string_view("malformed")},
    std::pair{Rejection::WrongSender, std::string_view("wrong_sender")},
    std::pair{Rejection::NotTheGame, std::string_view("not_the_game")},
    std::pair{Rejection::OutOfBounds, std::string_view("out_of_bounds")},
    std::pair{Rejection::FutureStamp, std::string_view("future_stamp")},
    std::pair{Rejection::Expired, std::string_view("expired")},
    std::pair{Rejection::OldVersion, std::string_view("old_version")},
    std::pair{Rejection::ConflictingVersion, std::string_view("conflicting_version")},
    std::pair{Rejection::ImplausibleVersion, std::string_view("implausible_version")}};

struct SharingCounters {
  std::uint64_t accepted = 0;   ///< a new version taken
  std::uint64_t refreshed = 0;  ///< the same version again, its validity extended
  std::array<std::uint64_t, kRejectionCount> rejected{};  ///< by Rejection
  std::uint64_t expirations = 0;                          ///< values that expired with no successor
  std::uint64_t rejected_total() const;
  std::uint64_t rejected_for(Rejection r) const { return rejected[static_cast<std::size_t>(r)]; }
};

class SharedParameterTable {
 public:
  /// For the car `own_vehicle` of `def`. Throws std::invalid_argument when it is
  /// not an autonomous player or the bounds are invalid.
  SharedParameterTable(const game::GameDefinition& def, int own_vehicle, ParameterBounds bounds);

  struct Verdict {
    bool accepted = false;
    Rejection reason = Rejection::Malformed;  ///< when not accepted
    std::string detail;                       ///< when not accepted: what was wrong
    bool new_version = false;                 ///< accepted a version newer than the last
  };
  /// Checks `m`, received on the topic of `sender_vehicle` at `now_ns` (the
  /// receiver's stamp clock), and keeps it when it passes.
  const Verdict& offer(const messages::VehicleParameters& m, int sender_vehicle,
                       std::int64_t now_ns);
  /// The same checks for this car's own values, as its other processes read them
  /// (the learner learns with them): only the own id may come on the own topic,
  /// and a value out of bounds, stamped ahead, expired or older is refused and
  /// counted like another car's. The last accepted one is own_value().
  const Verdict& offer_own(const messages::VehicleParameters& m, std::int64_t now_ns);
  /// Counts a sample the transport refused as malformed.
  void reject_malformed();

  /// Whether `vehicle` has an accepted value still valid at `now_ns`.
  bool valid(int vehicle, std::int64_t now_ns) const;
  /// The last accepted value of `vehicle` (valid or not), or nullptr.
  const messages::VehicleParameters* value(int vehicle) const;
  /// The vehicles whose value was valid at the previous call and is not at
  /// `now_ns` (counted as expirations). Returns its own storage.
  const std::vector<int>& newly_expired(std::int64_t now_ns);
  /// Writes the cost weights of every vehicle valid at `now_ns` into θ; returns
  /// whether an entry changed.
  bool apply(std::vector<double>& theta, std::int64_t now_ns) const;

  /// This car's own values last accepted by offer_own (valid or not), or nullptr.
  const messages::VehicleParameters* own_value() const { return value(own_); }
  /// The other autonomous cars of the game (the ones that may share).
  const std::vector<int>& others() const { return others_; }
  int own_vehicle() const { return own_; }
  const SharingCounters& counters() const { return counters_; }
  const ParameterBounds& bounds() const { return bounds_; }

 private:
  const Verdict& refuse(Rejection reason, std::string detail);
  /// Every check after the sender's: keeps `m` as its vehicle's value if it passes.
  const Verdict& check_and_keep(const messages::VehicleParameters& m, std::int64_t now_ns);

  const game::GameDefinition& def_;
  int own_;
  ParameterBounds bounds_;
  std::vector<int> others_;
  std::vector<std::optional<messages::VehicleParameters>> values_;  // by vehicle index
  std::vector<char> was_valid_;                                     // at the last newly_expired
  std::vector<int> expired_;
  SharingCounters counters_;
  Verdict verdict_;
};

}  // namespace gpgstack::sharing
