#pragma once
// What the telemetry service measures, from the messages it receives and when it
// received them, kept apart from DDS so that tests drive it with hand-made
// entries. Every latency is a difference of stamps of one host's stamp clock
// (CLOCK_REALTIME, service/clock.hpp):
//
//   world_state_to_plan          world state's stamp → its plan received here (end to end)
//   world_state_to_plan_publish  world state's stamp → plan published (inside the planner)
//   plan_transit                 plan published → received here (the plan's DDS hop)
//   world_state_transit          world state's stamp → received here (perception's hop)
//   world_state_to_estimates     world state's stamp → the estimate of it received here
//   estimates_transit            estimate published → received here (the learner's hop)
//
// Plans and estimates are measured per vehicle; a plan or estimate for a cycle
// already seen (lockstep repeats) is counted as a repeat and measured once. Safe
// stops are counted but not measured: they answer a missing state (or no plan
// left to shift), not the state whose stamp they carry.
#include "latency_series.hpp"

#include "gpgstack/records/record_file.hpp"

#include <array>
#include <chrono>
#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace gpgstack::telemetry {

enum class Hop {
  WorldStateToPlan,
  WorldStateToPlanPublish,
  PlanTransit,
  WorldStateTransit,
  WorldStateToEstimates,
  EstimatesTransit,
};
inline constexpr std::size_t kHopCount = 6;
/// The hop's name as metrics and reports spell it (above).
const char* hop_name(Hop hop);

/// One plan-producing vehicle's outcomes, as the plans it published say.
struct PlanOutcomes {
  std::uint64_t solved = 0, shifted = 0, safe_stop = 0, failed = 0;
  std::uint64_t late = 0;      ///< received later than the deadline after its world state
  std::uint64_t repeated = 0;  ///< plans for a cycle already counted
  std::uint64_t total() const { return solved + shifted + safe_stop + failed; }
};

/// One service's telemetry stream: its sequence numbers go up by one per message,
/// so a gap is a message the reliable telemetry topic did not deliver.
struct SequenceGaps {
  std::uint64_t received = 0;
  std::uint64_t missing = 0;   ///< numbers skipped between two received messages
  std::uint64_t restarts = 0;  ///< the number went back: the service was restarted
  std::uint64_t last = 0;      ///< the last number received (valid once received > 0)
};

/// A vehicle's positions over the current run (restarted when perception's cycle
/// number goes back, as a soak's scenario restart does). Bounded: at
/// Options::max_track_points every second point is dropped, so a long run keeps
/// its whole shape at half the resolution.
struct Track {
  std::string role;
  std::vector<std::array<double, 2>> points;
};

class TelemetryCore {
 public:
  /// What telemetry holds is bounded whatever it receives (every service name,
  /// figure name and vehicle id costs memory that would otherwise stay for the
  /// run: 10 000 service names once took it from 25 to 118 MB). Past a bound the
  /// message's new entries are not kept, and counted in Overflow. The bound: about
  /// 10 series per vehicle × max_samples × 8 B (1.6 MB per vehicle at the
  /// defaults), max_services × max_figures_per_service figures (~2 MB), and
  /// max_track_points × 16 B per vehicle.
  struct Options {
    std::chrono::milliseconds deadline{200};
    /// Samples per latency series, taken at the series' first sample (8 B each;
    /// when full, the older half goes): 20 000 are 67 min at 5 Hz.
    std::size_t max_samples = 20000;
    /// id → name of the scenario's vehicles; others are named by their id.
    std::map<int, std::string> vehicle_names;
    /// Services whose telemetry is kept (a stack has a few per car).
    std::size_t max_services = 64;
    /// Figure names kept per service (a message carries at most 64).
    std::size_t max_figures_per_service = 256;
    /// Vehicles with series, outcomes and tracks (a world state holds at most 64).
    std::size_t max_vehicles = 64;
    /// Points per track before it is thinned (18 000 cycles are an hour at 5 Hz).
    std::size_t max_track_points = 4096;
  };
  /// Entries refused by the bounds above, and tracks thinned.
  struct Overflow {
    std::uint64_t services = 0;  ///< telemetry messages of a service beyond max_services
    std::uint64_t figures = 0;   ///< figures beyond a service's max_figures_per_service
    std::uint64_t vehicles = 0;  ///< messages about a vehicle beyond max_vehicles
    std::uint64_t track_thinnings = 0;
  };

  explicit TelemetryCore(Options options);

  /// Takes one received message.
  void observe(const records::RecordEntry& entry);

  /// The vehicle's name (scenario) or its id as text.
  std::string vehicle_name(int id) const;
  /// Seconds from the first message observed to `receive_ns`.
  double elapsed_s(std::int64_t receive_ns) const;
  double elapsed_s() const { return last_ns_ ? elapsed_s(*last_ns_) : 0.0; }

  /// Series of `hop` keyed by vehicle name ("perception" for world_state_transit).
  const std::map<std::string, LatencySeries>& hop(Hop hop) const {
    return hops_[static_cast<std::size_t>(hop)];
  }
  /// Solve time of each vehicle's solved plans, ms; inner iterations of those solves.
  const std::map<std::string, LatencySeries>& solve_ms() const { return solve_ms_; }
  const std::map<std::string, LatencySeries>& solve_iterations() const { return iterations_; }
  /// Per solved plan: its end-to-end latency minus its solve time, ms: what the
  /// middleware (transit, queues, conversions, scheduling) adds to the solve.
  const std::map<std::string, LatencySeries>& overhead_ms() const { return overhead_ms_; }
  /// Learning update time per estimator, ms.
  const std::map<std::string, LatencySeries>& learning_ms() const { return learning_ms_; }
  const std::map<std::string, PlanOutcomes>& outcomes() const { return outcomes_; }
  /// Estimates of a new cycle received per estimator (resends not counted).
  const std::map<std::string, std::uint64_t>& estimates_received() const {
    return estimates_received_;
  }
  /// Per service that published telemetry: its sequence numbers' gaps.
  const std::map<std::string, SequenceGaps>& telemetry_gaps() const { return telemetry_gaps_; }
  /// The last figures of every service that published telemetry: service → name → value.
  const std::map<std::string, std::map<std::string, double>>& figures() const { return figures_; }
  /// Messages observed per topic.
  const std::map<std::string, std::uint64_t>& received() const { return received_; }
  const std::map<int, Track>& tracks() const { return tracks_; }
  const Overflow& overflow() const { return overflow_; }
  std::uint64_t world_states() const { return world_states_; }
  std::uint64_t repeated_world_states() const { return repeated_world_states_; }
  std::chrono::milliseconds deadline() const { return options_.deadline; }

 private:
  void on(std::int64_t receive_ns, const messages::WorldState& world);
  void on(std::int64_t receive_ns, const messages::Plan& plan);
  void on(std::int64_t receive_ns, const messages::ParameterEstimates& estimates);
  void on(std::int64_t receive_ns, const messages::Telemetry& telemetry);
  void on(std::int64_t, const messages::VehicleParameters&) {}
  void add(std::map<std::string, LatencySeries>& series, const std::string& key, double time_s,
           double value_ms);
  void add(Hop hop, const std::string& key, double time_s, std::int64_t from_ns,
           std::int64_t to_ns);

  /// Whether messages about vehicle `id` are kept (a vehicle seen before, or room
  /// for one more); counts the overflow otherwise.
  bool admit_vehicle(int id);

  Options options_;
  Overflow overflow_;
  std::set<int> vehicles_;  // those admitted
  std::optional<std::int64_t> first_ns_, last_ns_;
  std::array<std::map<std::string, LatencySeries>, kHopCount> hops_;
  std::map<std::string, LatencySeries> solve_ms_, iterations_, learning_ms_, overhead_ms_;
  std::map<std::string, PlanOutcomes> outcomes_;
  std::map<int, std::uint64_t> last_plan_cycle_, last_estimate_cycle_;
  std::map<std::string, std::uint64_t> estimates_received_;
  std::map<std::string, SequenceGaps> telemetry_gaps_;
  std::map<std::string, std::map<std::string, double>> figures_;
  std::map<std::string, std::uint64_t> received_;
  std::map<int, Track> tracks_;
  std::optional<std::uint64_t> last_world_cycle_;
  std::uint64_t world_states_ = 0, repeated_world_states_ = 0;
};

}  // namespace gpgstack::telemetry
