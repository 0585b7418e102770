#include "gpgstack/service/shared_parameters_link.hpp"

#include "gpgstack/service/notifier.hpp"

#include "gpgstack/service/endpoint_figures.hpp"
#include "gpgstack/transport/log_rate.hpp"

#include "gpgstack/sharing/own_parameters.hpp"
#include "gpgstack/sharing/parameter_version.hpp"
#include "gpgstack/sharing/parameters_topic.hpp"
#include "gpgstack/transport/qos.hpp"

#include <algorithm>
#include <thread>

namespace gpgstack::service {
namespace {

// One writer per car (transport::WriterTrust), released once its last value would
// have expired: a sender silent that long is gone, and a sharing period longer
// than the default 1 s must not let another writer in between two sends.
transport::SubscriberOptions<messages::VehicleParameters> reader_options(
    spdlog::logger& log, std::chrono::milliseconds validity) {
  transport::SubscriberOptions<messages::VehicleParameters> o;
  o.trust = transport::WriterTrust::one_per_key(
      std::max<std::chrono::nanoseconds>(validity, std::chrono::seconds(1)));
  o.on_event = [&log](const transport::Event& e) {
    if ((e.kind == transport::EventKind::MessageRejected ||
         e.kind == transport::EventKind::ForeignWriter) &&
        transport::worth_logging(static_cast<std::uint64_t>(e.total_count)))
      log.warn("refused shared parameters on '{}': {} ({} so far)", e.topic, e.detail,
               e.total_count);
    else if (e.kind == transport::EventKind::Matched)
      log.info("shared parameters: '{}' matched {} writer(s)", e.topic, e.total_count);
  };
  o.queue_depth = 8;
  return o;
}

}  // namespace

SharedParametersLink::SharedParametersLink(transport::Participant& participant,
                                           const game::GameDefinition& def, int own_vehicle,
                                           const std::vector<double>& theta,
                                           SharedParametersLinkOptions options, spdlog::logger& log)
    : def_(def),
      log_(log),
      options_(options),
      table_(def, own_vehicle, options.bounds),
      own_(sharing::own_parameters(def, own_vehicle, theta)) {
  // The start time in the version's high bits: a restarted car's values are newer
  // than its last run's (parameter_version.hpp).
  own_.version = sharing::first_version(options.start_ns);
  const transport::Qos qos = transport::qos_profile("vehicle_parameters");
  const std::string own_name = def.vehicles[static_cast<std::size_t>(own_vehicle)].name;
  if (options_.publish_own)
    writer_.emplace(participant.create_publisher<messages::VehicleParameters>(
        sharing::parameters_topic(own_name), qos, [&log](const transport::Event& e) {
          if (e.kind == transport::EventKind::Matched)
            log.info("own parameters: '{}' matched {} reader(s)", e.topic, e.total_count);
        }));
  if (options_.read_own)
    own_reader_.emplace(participant.create_subscriber<messages::VehicleParameters>(
        sharing::parameters_topic(own_name), qos, reader_options(log, options.validity)));
  std::string others;
  for (int v : table_.others()) {
    const std::string& name = def.vehicles[static_cast<std::size_t>(v)].name;
    readers_.emplace_back(
        v, participant.create_subscriber<messages::VehicleParameters>(
               sharing::parameters_topic(name), qos, reader_options(log, options.validity)));
    others += (others.empty() ? "'" : ", '") + name + "'";
  }
  log_.info("vehicle-to-vehicle sharing: {} '{}' (valid {} ms, sent every {} ms); reads {}",
            options_.publish_own ? "sends the parameters of" : "does not send for",
            sharing::parameters_topic(own_name), options_.validity.count(), options_.period.count(),
            others.empty() ? "no other car (none in the scene)" : others);
}

void SharedParametersLink::send(std::int64_t now_ns) {
  if (!writer_) return;
  own_.stamp_ns = now_ns;
  own_.valid_until_ns = now_ns + std::chrono::nanoseconds(options_.validity).count();
  if (const transport::WriteResult r = writer_->write(own_); !r)
    log_.error("cannot send this car's parameters (version {}): {}",
               sharing::version_text(own_.version), r.error);
  next_send_ns_ = now_ns + std::chrono::nanoseconds(options_.period).count();
}

void SharedParametersLink::change_own(const std::vector<double>& theta, std::int64_t now_ns) {
  const messages::VehicleParameters next = sharing::own_parameters(def_, own_.vehicle_id, theta);
  own_.cost_weights = next.cost_weights;
  ++own_.version;
  log_.info("own parameters changed: version {} sent", sharing::version_text(own_.version));
  send(now_ns);
}

void SharedParametersLink::poll(std::int64_t now_ns) {
  if (writer_ && now_ns >= next_send_ns_) send(now_ns);
  const auto report = [&](const sharing::SharedParameterTable::Verdict& v, int vehicle,
                          const std::string& topic, const messages::VehicleParameters& m) {
    if (!v.accepted) {
      const std::uint64_t refused = table_.counters().rejected_total();
      if (!transport::worth_logging(refused)) return;
      const messages::VehicleParameters* last = table_.value(vehicle);
      log_.warn("refused shared parameters on '{}' ({}): {}; {} ({} refused so far)", topic,
                sharing::kRejectionNames.name(v.reason), v.detail,
                last ? "still using version " + sharing::version_text(last->version)
                     : std::string("none accepted yet"),
                refused);
    } else if (v.new_version) {
      const std::string& name = def_.vehicles[static_cast<std::size_t>(vehicle)].name;
      const double age_ms = static_cast<double>(now_ns - m.stamp_ns) * 1e-6;
      log_.info("shared parameters of '{}': version {} accepted, sent {:.2f} ms ago", name,
                sharing::version_text(m.version), age_ms);
      Notifier::instance().event(
          fmt::format("shared accepted {} {} {} {:.2f}", name, sharing::version_changes(m.version),
                      sharing::version_start_ns(m.version) / 1'000'000, age_ms));
    }
  };
  for (auto& [vehicle, reader] : readers_)
    while (std::optional<messages::VehicleParameters> m = reader.take())
      report(table_.offer(*m, vehicle, now_ns), vehicle, reader.topic(), *m);
  // This car's own values, as its planner sends them: checked like another car's,
  // so that a faulty or hostile writer on the own topic cannot set what the
  // learner takes for its own car's weights.
  if (own_reader_)
    while (std::optional<messages::VehicleParameters> m = own_reader_->take())
      report(table_.offer_own(*m, now_ns), own_.vehicle_id, own_reader_->topic(), *m);
  for (int v : table_.newly_expired(now_ns))
    log_.warn(
        "the shared parameters of '{}' expired (version {}): treated like a human driver, "
        "learned, until they come back",
        def_.vehicles[static_cast<std::size_t>(v)].name, table_.value(v)->version);
}

std::size_t SharedParametersLink::valid(std::vector<messages::VehicleParameters>& out,
                                        std::int64_t now_ns) const {
  std::size_t n = 0;
  for (int v : table_.others()) {
    if (!table_.valid(v, now_ns)) continue;
    if (out.size() <= n) out.emplace_back();
    out[n++] = *table_.value(v);  // reuses the storage of out[n]
  }
  return n;
}

bool SharedParametersLink::all_valid(std::int64_t now_ns) const {
  for (int v : table_.others())
    if (!table_.valid(v, now_ns)) return false;
  return true;
}

bool SharedParametersLink::wait_for_all(std::chrono::milliseconds timeout, const StopFlag& stop,
                                        const Clock& clock) {
  const auto until = clock.steady_now() + timeout;
  poll(clock.stamp_now_ns());
  while (!all_valid(clock.stamp_now_ns()) && !stop.stop_requested()) {
    if (clock.steady_now() >= until) {
      log_.warn(
          "not every other car's parameters arrived within {} ms: going on without them (they "
          "are learned meanwhile)",
          timeout.count());
      return false;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    poll(clock.stamp_now_ns());
  }
  return all_valid(clock.stamp_now_ns());
}

std::int64_t SharedParametersLink::refused_by_transport() const {
  std::int64_t n = 0;
  for (const auto& [vehicle, reader] : readers_) n += reader.status().rejected;
  if (own_reader_) n += own_reader_->status().rejected;
  return n;
}

void SharedParametersLink::report(TelemetryFigures& f) const {
  const sharing::SharingCounters& c = table_.counters();
  f.set("shared_accepted", static_cast<double>(c.accepted));
  f.set("shared_refreshed", static_cast<double>(c.refreshed));
  f.set("shared_expirations", static_cast<double>(c.expirations));
  for (const auto& [reason, name] : sharing::kRejectionNames.entries) {
    double n = static_cast<double>(c.rejected_for(reason));
    if (reason == sharing::Rejection::Malformed) n += static_cast<double>(refused_by_transport());
    f.set(std::string("shared_refused_") + std::string(name), n);
  }
  // The changes since this process started (the high bits are its start time).
  f.set("own_parameters_changes", static_cast<double>(sharing::version_changes(own_.version)));
  // Labelled, not named by topic: a figure name is bounded (messages/limits.hpp)
  // and a car's name is not; the other cars' readers are summed, so that the
  // message's figure count does not grow with the fleet.
  if (writer_) set_writer_figures(f, "vehicle_parameters/own", writer_->status());
  transport::EndpointStatus others;
  for (const auto& [id, reader] : readers_) {
    const transport::EndpointStatus s = reader.status();
    others.received += s.received;
    others.rejected += s.rejected;
    others.samples_lost += s.samples_lost;
    others.overflowed += s.overflowed;
    others.foreign += s.foreign;
  }
  std::int64_t foreign = others.foreign;
  if (!readers_.empty()) set_reader_figures(f, "vehicle_parameters/others", others);
  if (own_reader_) {
    const transport::EndpointStatus own = own_reader_->status();
    set_reader_figures(f, "vehicle_parameters/own", own);
    foreign += own.foreign;
  }
  f.set("shared_refused_foreign_writer", static_cast<double>(foreign));
}

}  // namespace gpgstack::service
