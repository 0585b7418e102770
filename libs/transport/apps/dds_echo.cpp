// gpgstack-dds-echo: subscribes to one gpgstack topic and prints a line per
// message that arrives, with the endpoint's events (matches, deadline misses,
// incompatible QoS, rejected samples). Stops after --count messages or --timeout
// seconds, whichever comes first.
//
//   gpgstack-dds-echo --dds fastdds --type plan --car red
#include "gpgstack/messages/describe.hpp"
#include "gpgstack/transport/car_topics.hpp"
#include "gpgstack/transport/command_line.hpp"

#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <thread>

using namespace gpgstack;
using namespace gpgstack::transport;

namespace {

template <class T>
int echo(Participant& participant, const std::string& topic, const std::string& profile, int count,
         double timeout) {
  std::atomic<int> received{0};
  SubscriberOptions<T> options;
  options.on_event = [](const Event& e) {
    std::printf("event: %s on '%s' (total %d%s%s)\n", to_string(e.kind), e.topic.c_str(),
                e.total_count, e.detail.empty() ? "" : ", ", e.detail.c_str());
    std::fflush(stdout);
  };
  options.on_message = [&](const T& m) {
    std::printf("%s\n", messages::describe(m).c_str());
    std::fflush(stdout);
    ++received;
  };
  auto sub = participant.create_subscriber<T>(topic, qos_profile(profile), std::move(options));
  spdlog::info("gpgstack-dds-echo: listening on '{}' with QoS profile '{}' for {} messages or {} s",
               topic, profile, count, timeout);
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout);
  while (received < count && std::chrono::steady_clock::now() < end)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  const EndpointStatus s = sub.status();
  spdlog::info("gpgstack-dds-echo: {} received, {} rejected, {} deadline misses, {} matched",
               s.received, s.rejected, s.deadline_missed, s.matched);
  return received >= count ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"gpgstack-dds-echo: print what arrives on a gpgstack topic"};
  DdsCommandLine dds;
  add_dds_options(app, dds);
  std::string type = "world_state", topic, car;
  int count = 10;
  double timeout = 10.0;
  app.add_option("--type", type, "message type")
      ->check(CLI::IsMember(
          {"world_state", "plan", "parameter_estimates", "vehicle_parameters", "telemetry"}));
  app.add_option("--topic", topic, "topic name (default: the type's gpgstack topic)");
  app.add_option("--car", car,
                 "plan, parameter_estimates, vehicle_parameters: the car whose topic to read (each "
                 "car has its own)");
  app.add_option("--count", count, "stop after this many messages")->check(CLI::Range(1, 1000000));
  app.add_option("--timeout", timeout, "stop after this many seconds")
      ->check(CLI::Range(0.1, 86400.0));
  CLI11_PARSE(app, argc, argv);
  try {
    auto participant = Participant::create(participant_config(dds, "gpgstack-dds-echo"));
    auto run = [&]<class T>(T*, const char* profile) {
      if constexpr (std::is_same_v<T, messages::WorldState> ||
                    std::is_same_v<T, messages::Telemetry>) {
        if (!car.empty()) throw std::invalid_argument("--car: " + type + " has one topic");
        if (topic.empty()) topic = MessageTraits<T>::default_topic;
      } else if (topic.empty()) {
        if (car.empty())
          throw std::invalid_argument("--type " + type +
                                      " has one topic per car: give --car NAME or --topic");
        topic = car_topic<T>(car);
      }
      return echo<T>(*participant, topic, profile, count, timeout);
    };
    if (type == "world_state") return run(static_cast<messages::WorldState*>(nullptr), "state");
    if (type == "plan") return run(static_cast<messages::Plan*>(nullptr), "plan");
    if (type == "parameter_estimates")
      return run(static_cast<messages::ParameterEstimates*>(nullptr), "estimates");
    if (type == "vehicle_parameters")
      return run(static_cast<messages::VehicleParameters*>(nullptr), "vehicle_parameters");
    return run(static_cast<messages::Telemetry*>(nullptr), "telemetry");
  } catch (const std::exception& e) {
    spdlog::error("gpgstack-dds-echo: {}", e.what());
    return 2;
  }
}
