// The other side of v2v_security_test: one participant in its own process (Cyclone
// DDS 0.10 loads the security plugins once per domain and process, with the first
// participant's identity, so differing identities need differing processes). It
// sends red's parameters on a car's topic every 100 ms and prints what happened:
//
//   participant refused: <why>         exit 3
//   writer refused: <why>              exit 4
//   sent N matched M authorized A unauthorized U errors E   exit 0
//
//   v2v_sender --vendor cyclonedds (--plain | --fleet DIR --identity NAME)
//              --topic-of red --vehicle-id 0 --seconds 3
#include "gpgstack/scenario/scenario.hpp"
#include "gpgstack/sharing/own_parameters.hpp"
#include "gpgstack/sharing/parameters_topic.hpp"
#include "gpgstack/transport/participant.hpp"
#include "gpgstack/transport/qos.hpp"

#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>
#include <thread>

using namespace gpgstack;

int main(int argc, char** argv) {
  CLI::App app{"v2v_sender: sends red's parameters once a 100 ms (v2v_security_test)"};
  std::string vendor = "cyclonedds", fleet, identity, topic_of = "red";
  bool plain = false;
  int vehicle_id = -1;
  double seconds = 3.0;
  app.add_option("--vendor", vendor)->required();
  app.add_option("--fleet", fleet);
  app.add_option("--identity", identity);
  app.add_flag("--plain", plain);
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
  std::optional<transport::Publisher<messages::VehicleParameters>> writer;
  try {
    writer.emplace(p->create_publisher<messages::VehicleParameters>(
        sharing::parameters_topic(topic_of), transport::qos_profile("vehicle_parameters")));
  } catch (const std::exception& e) {
    std::printf("writer refused: %s\n", e.what());
    return 4;
  }
  messages::VehicleParameters m =
      sharing::own_parameters(s.game, s.game.vehicle_index("red"), s.game.parameter_values());
  if (vehicle_id >= 0) m.vehicle_id = vehicle_id;
  int sent = 0;
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < until) {
    m.stamp_ns = std::chrono::duration_cast<std::chrono::nanoseconds>(
                     std::chrono::system_clock::now().time_since_epoch())
                     .count();
    m.valid_until_ns = m.stamp_ns + 2'000'000'000;
    ++m.version;
    if (writer->write(m)) ++sent;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  const transport::SecurityStatus st = p->security_status();
  std::printf("sent %d matched %d authorized %d unauthorized %d errors %d\n", sent,
              writer->status().matched, st.authorized, st.unauthorized, st.errors);
  return 0;
}
