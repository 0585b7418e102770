// The other side of v2v_security_test: one participant in its own process (Cyclone
// DDS 0.10 loads the security plugins once per domain and process, with the first
// participant's identity, so differing identities need differing processes). It
// sends, every 100 ms, red's parameters on a car's topic (--kind parameters), or
// red's plans, world states or red's learner's estimates on their topics (the
// plans and estimates on the topic of the car `--topic-of`, default red: each car
// has its own), every value `--marker` where the message has one to carry, and
// prints what happened:
//
//   participant refused: <why>         exit 3
//   writer refused: <why>              exit 4
//   sent N matched M authorized A unauthorized U errors E   exit 0
//
//   v2v_sender --vendor cyclonedds (--plain | --fleet DIR --identity NAME)
//              [--kind parameters|plan|world_state|estimates] [--marker X]
//              --topic-of red --vehicle-id 0 --seconds 3
#include "gpgstack/conversions/game_messages.hpp"
#include "gpgstack/conversions/plan_messages.hpp"
#include "gpgstack/scenario/scenario.hpp"
#include "gpgstack/sharing/own_parameters.hpp"
#include "gpgstack/sharing/parameters_topic.hpp"
#include "gpgstack/transport/car_topics.hpp"
#include "gpgstack/transport/participant.hpp"
#include "gpgstack/transport/qos.hpp"

#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>
#include <functional>
#include <optional>
#include <thread>

using namespace gpgstack;

namespace {

std::int64_t now_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

// Writes `next()` every 100 ms for `seconds` on a writer of `topic`; returns the
// exit code and prints the last line.
template <class T>
int send_every_100ms(transport::Participant& p, const std::string& topic, const char* profile,
                     double seconds, const std::function<T()>& next) {
  std::optional<transport::Publisher<T>> writer;
  try {
    writer.emplace(p.create_publisher<T>(topic, transport::qos_profile(profile)));
  } catch (const std::exception& e) {
    std::printf("writer refused: %s\n", e.what());
    return 4;
  }
  int sent = 0;
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < until) {
    if (writer->write(next())) ++sent;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  const transport::SecurityStatus st = p.security_status();
  std::printf("sent %d matched %d authorized %d unauthorized %d errors %d\n", sent,
              writer->status().matched, st.authorized, st.unauthorized, st.errors);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"v2v_sender: sends one kind of message once a 100 ms (v2v_security_test)"};
  std::string vendor = "cyclonedds", fleet, identity, topic_of = "red", kind = "parameters";
  bool plain = false;
  int vehicle_id = -1;
  double seconds = 3.0, marker = 0.123456789012345;
  app.add_option("--vendor", vendor)->required();
  app.add_option("--fleet", fleet);
  app.add_option("--identity", identity);
  app.add_flag("--plain", plain);
  app.add_option("--kind", kind)
      ->check(CLI::IsMember({"parameters", "plan", "world_state", "estimates"}));
  app.add_option("--marker", marker, "the value carried (plans, world states, estimates)");
  app.add_option("--topic-of", topic_of);
  app.add_option("--vehicle-id", vehicle_id, "the id the values name (default: red's)");
  app.add_option("--seconds", seconds);
  CLI11_PARSE(app, argc, argv);
  spdlog::set_level(spdlog::level::warn);
  const scenario::Scenario s = scenario::load_scenario(std::string(GPGSTACK_CONFIG_DIR) +
                                                       "/scenarios/merging-two-autonomous.yaml");
  transport::ParticipantConfig c;
  c.vendor = transport::parse_vendor(vendor);
  c.name = "v2v-sender";
  if (!plain)
    c.security =
        transport::SecurityConfig{.fleet = fleet, .identity = identity, .domain_vendor = c.vendor};
  std::unique_ptr<transport::Participant> p;
  try {
    p = transport::Participant::create(c);
  } catch (const std::exception& e) {
    std::printf("participant refused: %s\n", e.what());
    return 3;
  }
  const int red = s.game.vehicle_index("red");
  const int named = vehicle_id >= 0 ? vehicle_id : red;
  using transport::MessageTraits;
  if (kind == "plan") {
    std::uint64_t cycle = 0;
    return send_every_100ms<messages::Plan>(
        *p, transport::car_topic<messages::Plan>(topic_of), "plan", seconds, [&] {
          messages::Plan m;
          m.vehicle_id = named;
          m.cycle = cycle++;
          m.stamp_ns = m.world_stamp_ns = now_ns();
          m.status = messages::PlanStatus::Solved;
          m.horizon = s.game.horizon;
          m.step_time = s.game.ts;
          m.inputs.assign(2 * static_cast<std::size_t>(m.horizon), 0.0);
          m.inputs[0] = marker;
          return m;
        });
  }
  if (kind == "world_state") {
    std::uint64_t cycle = 0;
    return send_every_100ms<messages::WorldState>(
        *p, MessageTraits<messages::WorldState>::default_topic, "state", seconds, [&] {
          messages::WorldState w = conversions::to_world_state(
              s.game,
              {s.initial_states,
               std::vector<Eigen::Vector2d>(s.initial_states.size(), Eigen::Vector2d::Zero())},
              cycle++, now_ns());
          w.vehicles[0].px = marker;
          return w;
        });
  }
  if (kind == "estimates") {
    std::uint64_t cycle = 0;
    return send_every_100ms<messages::ParameterEstimates>(
        *p, transport::car_topic<messages::ParameterEstimates>(topic_of), "estimates", seconds,
        [&] {
          messages::ParameterEstimates e;
          e.estimator_id = named;
          e.cycle = cycle++;
          e.stamp_ns = e.world_stamp_ns = now_ns();
          std::vector<double> theta = s.game.parameter_values();
          std::vector<int> learned;
          for (std::size_t j = 0; j < s.game.parameters.size(); ++j)
            if (s.game.parameters[j].vehicle != named) {
              learned.push_back(static_cast<int>(j));
              theta[j] = marker;  // what a shared value copied into an estimate would be
            }
          conversions::fill_estimates(s.game, theta, learned, e);
          return e;
        });
  }
  messages::VehicleParameters m = sharing::own_parameters(s.game, red, s.game.parameter_values());
  m.vehicle_id = named;
  return send_every_100ms<messages::VehicleParameters>(
      *p, sharing::parameters_topic(topic_of), "vehicle_parameters", seconds, [&] {
        m.stamp_ns = now_ns();
        m.valid_until_ns = m.stamp_ns + 2'000'000'000;
        ++m.version;
        return m;
      });
}
