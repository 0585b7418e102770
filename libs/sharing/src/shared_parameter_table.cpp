#include "gpgstack/sharing/shared_parameter_table.hpp"

#include "gpgstack/messages/validation.hpp"
#include "gpgstack/sharing/own_parameters.hpp"
#include "gpgstack/sharing/parameter_version.hpp"

#include <numeric>
#include <sstream>
#include <stdexcept>

namespace gpgstack::sharing {
namespace {

bool same_values(const messages::VehicleParameters& a, const messages::VehicleParameters& b) {
  return a.vehicle_id == b.vehicle_id && a.cost_weights == b.cost_weights &&
         a.collision_epsilon == b.collision_epsilon && a.road_margin == b.road_margin &&
         a.input_bounds == b.input_bounds && a.length == b.length && a.width == b.width;
}

}  // namespace

std::uint64_t SharingCounters::rejected_total() const {
  return std::accumulate(rejected.begin(), rejected.end(), std::uint64_t{0});
}

SharedParameterTable::SharedParameterTable(const game::GameDefinition& def, int own_vehicle,
                                           ParameterBounds bounds)
    : def_(def),
      own_(own_vehicle),
      bounds_(bounds),
      values_(def.vehicles.size()),
      was_valid_(def.vehicles.size(), 0) {
  if (own_vehicle < 0 || own_vehicle >= static_cast<int>(def.vehicles.size()) ||
      def.vehicles[static_cast<std::size_t>(own_vehicle)].role != game::VehicleRole::Autonomous)
    throw std::invalid_argument("shared parameters: vehicle " + std::to_string(own_vehicle) +
                                " is not an autonomous car of the game");
  if (const std::string e = bounds.check(); !e.empty())
    throw std::invalid_argument("shared parameters: bounds: " + e);
  for (int p : def.players)
    if (p != own_vehicle &&
        def.vehicles[static_cast<std::size_t>(p)].role == game::VehicleRole::Autonomous)
      others_.push_back(p);
}

const SharedParameterTable::Verdict& SharedParameterTable::refuse(Rejection reason,
                                                                  std::string detail) {
  ++counters_.rejected[static_cast<std::size_t>(reason)];
  verdict_.accepted = false;
  verdict_.new_version = false;
  verdict_.reason = reason;
  verdict_.detail = std::move(detail);
  return verdict_;
}

void SharedParameterTable::reject_malformed() {
  ++counters_.rejected[static_cast<std::size_t>(Rejection::Malformed)];
}

const SharedParameterTable::Verdict& SharedParameterTable::offer(
    const messages::VehicleParameters& m, int sender_vehicle, std::int64_t now_ns) {
  if (m.vehicle_id != sender_vehicle)
    return refuse(Rejection::WrongSender, "it names vehicle " + std::to_string(m.vehicle_id) +
                                              " but came on the topic of vehicle " +
                                              std::to_string(sender_vehicle));
  if (m.vehicle_id == own_)
    return refuse(Rejection::WrongSender, "it names this car's own id " + std::to_string(own_) +
                                              ": only this car says that");
  return check_and_keep(m, now_ns);
}

const SharedParameterTable::Verdict& SharedParameterTable::offer_own(
    const messages::VehicleParameters& m, std::int64_t now_ns) {
  if (m.vehicle_id != own_)
    return refuse(Rejection::WrongSender, "it names vehicle " + std::to_string(m.vehicle_id) +
                                              " but came on this car's own topic (vehicle " +
                                              std::to_string(own_) + ")");
  return check_and_keep(m, now_ns);
}

const SharedParameterTable::Verdict& SharedParameterTable::check_and_keep(
    const messages::VehicleParameters& m, std::int64_t now_ns) {
  // The transport validated it already; a value built in process is checked here.
  if (std::string e = messages::validate(m); !e.empty()) return refuse(Rejection::Malformed, e);
  if (std::string e = game_mismatch(def_, m); !e.empty()) return refuse(Rejection::NotTheGame, e);
  if (std::string e = bounds_.violation(m); !e.empty()) return refuse(Rejection::OutOfBounds, e);
  const std::int64_t ahead = m.stamp_ns - now_ns;
  if (ahead > std::chrono::nanoseconds(bounds_.max_future_stamp).count()) {
    std::ostringstream o;
    o << "stamped " << static_cast<double>(ahead) * 1e-9 << " s in the future (limit "
      << bounds_.max_future_stamp.count() << " ms)";
    return refuse(Rejection::FutureStamp, o.str());
  }
  if (m.valid_until_ns <= now_ns) {
    std::ostringstream o;
    o << "expired " << static_cast<double>(now_ns - m.valid_until_ns) * 1e-9 << " s ago";
    return refuse(Rejection::Expired, o.str());
  }
  const std::int64_t started_ahead = version_start_ns(m.version) - now_ns;
  if (started_ahead > std::chrono::nanoseconds(bounds_.max_future_stamp).count()) {
    std::ostringstream o;
    o << "version " << m.version << " says its sender started "
      << static_cast<double>(started_ahead) * 1e-9 << " s in the future (limit "
      << bounds_.max_future_stamp.count() << " ms)";
    return refuse(Rejection::ImplausibleVersion, o.str());
  }
  std::optional<messages::VehicleParameters>& slot =
      values_[static_cast<std::size_t>(m.vehicle_id)];
  if (slot && m.version < slot->version)
    return refuse(Rejection::OldVersion, "version " + std::to_string(m.version) +
                                             " is older than the accepted " +
                                             std::to_string(slot->version));
  if (slot && m.version == slot->version && !same_values(m, *slot))
    return refuse(Rejection::ConflictingVersion,
                  "version " + std::to_string(m.version) + " again, with other values");
  verdict_.new_version = !slot || m.version > slot->version;
  if (verdict_.new_version)
    ++counters_.accepted;
  else
    ++counters_.refreshed;
  // A refresh may only extend the validity: an older copy (a late duplicate)
  // leaves the newer one in place.
  if (!slot || verdict_.new_version || m.valid_until_ns > slot->valid_until_ns) slot = m;
  verdict_.accepted = true;
  verdict_.detail.clear();
  return verdict_;
}

bool SharedParameterTable::valid(int vehicle, std::int64_t now_ns) const {
  if (vehicle < 0 || vehicle >= static_cast<int>(values_.size())) return false;
  const auto& v = values_[static_cast<std::size_t>(vehicle)];
  return v && v->valid_until_ns > now_ns;
}

const messages::VehicleParameters* SharedParameterTable::value(int vehicle) const {
  if (vehicle < 0 || vehicle >= static_cast<int>(values_.size())) return nullptr;
  const auto& v = values_[static_cast<std::size_t>(vehicle)];
  return v ? &*v : nullptr;
}

const std::vector<int>& SharedParameterTable::newly_expired(std::int64_t now_ns) {
  expired_.clear();
  for (int v : others_) {
    const bool now_valid = valid(v, now_ns);
    if (was_valid_[static_cast<std::size_t>(v)] && !now_valid) {
      expired_.push_back(v);
      ++counters_.expirations;
    }
    was_valid_[static_cast<std::size_t>(v)] = now_valid ? 1 : 0;
  }
  return expired_;
}

bool SharedParameterTable::apply(std::vector<double>& theta, std::int64_t now_ns) const {
  bool changed = false;
  for (int v : others_)
    if (valid(v, now_ns)) changed = write_cost_weights(def_, *value(v), theta) || changed;
  return changed;
}

}  // namespace gpgstack::sharing
