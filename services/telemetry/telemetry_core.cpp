#include "telemetry_core.hpp"

#include <variant>

namespace gpgstack::telemetry {

const char* hop_name(Hop hop) {
  switch (hop) {
    case Hop::WorldStateToPlan: return "world_state_to_plan";
    case Hop::WorldStateToPlanPublish: return "world_state_to_plan_publish";
    case Hop::PlanTransit: return "plan_transit";
    case Hop::WorldStateTransit: return "world_state_transit";
    case Hop::WorldStateToEstimates: return "world_state_to_estimates";
    case Hop::EstimatesTransit: return "estimates_transit";
  }
  return "?";
}

TelemetryCore::TelemetryCore(Options options) : options_(std::move(options)) {}

std::string TelemetryCore::vehicle_name(int id) const {
  const auto it = options_.vehicle_names.find(id);
  return it != options_.vehicle_names.end() ? it->second : std::to_string(id);
}

double TelemetryCore::elapsed_s(std::int64_t receive_ns) const {
  return first_ns_ ? static_cast<double>(receive_ns - *first_ns_) * 1e-9 : 0.0;
}

bool TelemetryCore::admit_vehicle(int id) {
  if (vehicles_.count(id)) return true;
  if (vehicles_.size() >= options_.max_vehicles) {
    ++overflow_.vehicles;
    return false;
  }
  vehicles_.insert(id);
  return true;
}

void TelemetryCore::observe(const records::RecordEntry& entry) {
  if (!first_ns_) first_ns_ = entry.receive_ns;
  last_ns_ = entry.receive_ns;
  ++received_[entry.topic];
  std::visit([&](const auto& message) { on(entry.receive_ns, message); }, entry.message);
}

void TelemetryCore::add(std::map<std::string, LatencySeries>& series, const std::string& key,
                        double time_s, double value_ms) {
  auto it = series.find(key);
  if (it == series.end()) {
    it = series.emplace(key, LatencySeries(options_.max_samples)).first;
    it->second.preallocate();  // its whole memory now: telemetry does not grow over a run
  }
  it->second.add(time_s, value_ms);
}

void TelemetryCore::add(Hop hop, const std::string& key, double time_s, std::int64_t from_ns,
                        std::int64_t to_ns) {
  add(hops_[static_cast<std::size_t>(hop)], key, time_s,
      static_cast<double>(to_ns - from_ns) * 1e-6);
}

void TelemetryCore::on(std::int64_t receive_ns, const messages::WorldState& world) {
  const double t = elapsed_s(receive_ns);
  if (last_world_cycle_ && world.cycle == *last_world_cycle_) {
    // Lockstep resends of the same cycle (stamped anew): a repeat, measured once.
    ++repeated_world_states_;
    return;
  }
  if (last_world_cycle_ && world.cycle < *last_world_cycle_) tracks_.clear();  // a new run
  last_world_cycle_ = world.cycle;
  ++world_states_;
  add(Hop::WorldStateTransit, "perception", t, world.stamp_ns, receive_ns);
  for (const messages::VehicleState& v : world.vehicles) {
    if (!admit_vehicle(v.id)) continue;
    Track& track = tracks_[v.id];
    track.role = messages::to_string(v.role);
    if (track.points.size() >= options_.max_track_points) {
      // Every second point goes: the whole run's shape at half the resolution.
      std::size_t kept = 0;
      for (std::size_t i = 0; i < track.points.size(); i += 2)
        track.points[kept++] = track.points[i];
      track.points.resize(kept);
      ++overflow_.track_thinnings;
    }
    track.points.push_back({v.px, v.py});
  }
}

void TelemetryCore::on(std::int64_t receive_ns, const messages::Plan& plan) {
  if (!admit_vehicle(plan.vehicle_id)) return;
  const std::string name = vehicle_name(plan.vehicle_id);
  PlanOutcomes& outcome = outcomes_[name];
  auto last = last_plan_cycle_.find(plan.vehicle_id);
  if (last != last_plan_cycle_.end() && plan.cycle == last->second) {
    ++outcome.repeated;
    return;
  }
  last_plan_cycle_[plan.vehicle_id] = plan.cycle;
  switch (plan.status) {
    case messages::PlanStatus::Solved: ++outcome.solved; break;
    case messages::PlanStatus::FallbackShifted: ++outcome.shifted; break;
    case messages::PlanStatus::SafeStop: ++outcome.safe_stop; break;
    case messages::PlanStatus::Failed: ++outcome.failed; break;
  }
  // A safe stop answers the absence of a usable state or plan, not the state whose
  // stamp it carries: it is counted, but neither late nor measured.
  if (plan.status == messages::PlanStatus::SafeStop) return;
  const std::int64_t deadline_ns =
      std::chrono::duration_cast<std::chrono::nanoseconds>(options_.deadline).count();
  if (receive_ns - plan.world_stamp_ns > deadline_ns) ++outcome.late;
  const double t = elapsed_s(receive_ns);
  add(Hop::WorldStateToPlan, name, t, plan.world_stamp_ns, receive_ns);
  add(Hop::WorldStateToPlanPublish, name, t, plan.world_stamp_ns, plan.stamp_ns);
  add(Hop::PlanTransit, name, t, plan.stamp_ns, receive_ns);
  if (plan.status == messages::PlanStatus::Solved) {
    add(solve_ms_, name, t, plan.solver.solve_time_ms);
    add(iterations_, name, t, plan.solver.inner_iterations);
    add(overhead_ms_, name, t,
        static_cast<double>(receive_ns - plan.world_stamp_ns) * 1e-6 - plan.solver.solve_time_ms);
  }
}

void TelemetryCore::on(std::int64_t receive_ns, const messages::ParameterEstimates& estimates) {
  if (!admit_vehicle(estimates.estimator_id)) return;
  auto last = last_estimate_cycle_.find(estimates.estimator_id);
  if (last != last_estimate_cycle_.end() && estimates.cycle == last->second) return;  // a resend
  ++estimates_received_[vehicle_name(estimates.estimator_id)];
  last_estimate_cycle_[estimates.estimator_id] = estimates.cycle;
  const std::string name = vehicle_name(estimates.estimator_id);
  const double t = elapsed_s(receive_ns);
  add(Hop::WorldStateToEstimates, name, t, estimates.world_stamp_ns, receive_ns);
  add(Hop::EstimatesTransit, name, t, estimates.stamp_ns, receive_ns);
  add(learning_ms_, name, t, estimates.learner.solve_time_ms);
}

void TelemetryCore::on(std::int64_t, const messages::Telemetry& telemetry) {
  auto found = figures_.find(telemetry.service);
  if (found == figures_.end()) {
    if (figures_.size() >= options_.max_services) {
      ++overflow_.services;
      return;
    }
    found = figures_.emplace(telemetry.service, std::map<std::string, double>{}).first;
  }
  std::map<std::string, double>& figures = found->second;
  SequenceGaps& gaps = telemetry_gaps_[telemetry.service];
  if (gaps.received++ > 0) {
    if (telemetry.sequence_number > gaps.last + 1)
      gaps.missing += telemetry.sequence_number - gaps.last - 1;
    else if (telemetry.sequence_number <= gaps.last)
      ++gaps.restarts;
  }
  gaps.last = telemetry.sequence_number;
  for (const messages::Figure& f : telemetry.figures) {
    auto it = figures.find(f.name);
    if (it != figures.end()) {
      it->second = f.value;
    } else if (figures.size() < options_.max_figures_per_service) {
      figures.emplace(f.name, f.value);
    } else {
      ++overflow_.figures;
    }
  }
}

}  // namespace gpgstack::telemetry
