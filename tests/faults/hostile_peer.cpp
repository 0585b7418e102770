// gpgstack-hostile-peer: a broken or hostile participant on a running stack's
// domain, for the bad-input fault test (tests/faults/hostile-input.sh). It writes,
// each case `--repeat` times, what no gpgstack writer would:
//   edge      past gpgstack's validation, with the vendor's own API (Fast DDS): NaN
//             and infinite values, sequences longer than their bounds, length fields
//             that claim millions of elements, overlong strings; on every topic.
//             Every reader must drop each at the edge and count it (rejected/TOPIC).
//   semantic  well-formed messages that are not the scene's: on the car's plan
//             topic a plan naming another vehicle, on its estimates topic estimates
//             of another estimator, or about a vehicle the game does not have, with
//             a weight of 1e9, stamped an hour ahead; shared parameters on a car's
//             topic that are out of their physical bounds, from another vehicle,
//             stamped ahead, expired. Each must be refused by the service it
//             reaches, with its counter.
//   world     world states of vehicles the scene does not have, of the wrong size,
//             stamped an hour ahead or behind: from a second writer of world
//             states, so the planner and the learner refuse them as foreign, and
//             perception counts a second source and goes on.
//   services  10 000 telemetry messages, each from another service name (each name
//             once cost telemetry 9.4 kB for the rest of the run): telemetry keeps
//             a bounded number and counts the rest (overflow_services).
//   forged    well-formed, in-bounds messages that only their writer gives away:
//             right after each real plan of the car, a forged one for the same
//             cycle (a = kForgedAccel, δ = kForgedSteer, values no solver gives);
//             one plan with cycle 10^12, one with a = 1e300; right after each
//             real world state, a copy with the same cycle and stamp and another
//             vehicle moved 3 m. None may be applied: the car's trajectory must
//             show no forged input.
//   ahead     the forged plan and world state one cycle ahead of the real ones
//             they answer (a plan for the next cycle, the next world state
//             stamped one step later): a reader that took them would act on them
//             before the real ones come (tests/multiprocess: the lockstep result
//             must be the one-process run's).
//   compromised  against a secure stack, with another car's fleet identity
//             (--dds-config, --dds-fleet, --dds-identity): writers of the car's
//             plan, estimates and parameter topics and of world states, each of
//             which the fleet's permissions must refuse at creation ("writer CASE
//             TOPIC refused"; one that is created sends its forgeries); then, on
//             the identity's own topics, plans, estimates and shared parameters in
//             the car's name (the plans right after each real plan of the car,
//             with the forged input, for its cycle and for the next), which their
//             readers must refuse as from the wrong sender.
// Prints one line per case, "sent CASE TOPIC COUNT", and "done" at the end; the
// test compares the services' counters (their telemetry figures) with them.
// Needs a private network namespace (the stack's): its participants are
// loopback-only like every gpgstack participant.
#include "raw_cdr.hpp"
#include "raw_fastdds_participant.hpp"

#include "fastdds/fastdds_conversions.hpp"  // private: domain message -> raw C++ sample
#include "fastdds_idl/parameter_estimatesPubSubTypes.h"
#include "fastdds_idl/planPubSubTypes.h"
#include "fastdds_idl/vehicle_parametersPubSubTypes.h"
#include "fastdds_idl/world_statePubSubTypes.h"
#include "gpgstack/conversions/game_messages.hpp"
#include "gpgstack/conversions/plan_messages.hpp"
#include "gpgstack/scenario/scenario.hpp"
#include "gpgstack/sharing/own_parameters.hpp"
#include "gpgstack/sharing/parameter_version.hpp"
#include "gpgstack/sharing/parameters_topic.hpp"
#include "gpgstack/transport/car_topics.hpp"
#include "gpgstack/transport/command_line.hpp"
#include "gpgstack/transport/participant.hpp"
#include "gpgstack/transport/qos.hpp"

#include <CLI/CLI.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

using namespace gpgstack;
using namespace std::chrono_literals;
namespace fd = eprosima::fastdds::dds;
namespace gd = ::gpgstack::dds;
using transport::testing::RawFast;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr std::int64_t kHourNs = 3'600'000'000'000;
// The forged plans' input: inside every car's bounds, and not a value a solve
// lands on (the test looks for it in the car's applied inputs).
constexpr double kForgedAccel = 1.234567, kForgedSteer = 0.0123457;

std::int64_t now_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

/// `p` forged: every stage the forged input, solved, fresh, for its cycle plus
/// `ahead`.
void forge(messages::Plan& p, std::uint64_t ahead = 0) {
  for (std::size_t k = 0; k + 1 < p.inputs.size(); k += 2) {
    p.inputs[k] = kForgedAccel;
    p.inputs[k + 1] = kForgedSteer;
  }
  p.cycle += ahead;
  p.status = messages::PlanStatus::Solved;
  p.fallback_age = 0;
  p.stamp_ns = now_ns();
}

struct Options {
  std::string scenario, car, cases = "edge,semantic";
  int repeat = 2;
  std::chrono::milliseconds gap{100};
  std::chrono::milliseconds match_timeout{15000};
};

/// Sends each case `repeat` times, `gap` apart (reliable writers of keep-last-1:
/// a sample must be acknowledged before the next replaces it), and says so.
class CaseRunner {
 public:
  explicit CaseRunner(const Options& o) : o_(o) {}
  void run(const std::string& name, const std::string& topic, const std::function<bool()>& send) {
    int sent = 0;
    for (int i = 0; i < o_.repeat; ++i) {
      if (send()) ++sent;
      std::this_thread::sleep_for(o_.gap);
    }
    std::printf("sent %s %s %d\n", name.c_str(), topic.c_str(), sent);
    std::fflush(stdout);
  }

 private:
  const Options& o_;
};

/// Waits until `writer` has `count` readers; throws naming the topic otherwise.
void wait_matched(fd::DataWriter* writer, const std::string& topic, int count,
                  std::chrono::milliseconds timeout) {
  if (writer == nullptr) throw std::runtime_error("cannot create a raw writer on '" + topic + "'");
  const auto until = std::chrono::steady_clock::now() + timeout;
  while (RawFast::matched(writer) < count) {
    if (std::chrono::steady_clock::now() > until)
      throw std::runtime_error("no " + std::to_string(count) + " reader(s) matched '" + topic +
                               "' in time");
    std::this_thread::sleep_for(10ms);
  }
}

template <class T>
void wait_matched(transport::Publisher<T>& writer, int count, std::chrono::milliseconds timeout) {
  if (!writer.wait_for_matched(count, timeout))
    throw std::runtime_error("no " + std::to_string(count) + " reader(s) matched '" +
                             writer.topic() + "' in time");
}

/// A valid world state of the scene at its initial states, stamped now.
messages::WorldState scene_world(const scenario::Scenario& s, std::uint64_t cycle) {
  return conversions::to_world_state(
      s.game,
      {s.initial_states,
       std::vector<Eigen::Vector2d>(s.initial_states.size(), Eigen::Vector2d::Zero())},
      cycle, now_ns());
}

/// A solved-looking plan of `vehicle` over the scene's horizon, zero inputs.
messages::Plan scene_plan(const scenario::Scenario& s, int vehicle) {
  messages::Plan p;
  p.vehicle_id = vehicle;
  p.cycle = 1;
  p.stamp_ns = p.world_stamp_ns = now_ns();
  p.status = messages::PlanStatus::Solved;
  p.horizon = s.game.horizon;
  p.step_time = s.game.ts;
  p.inputs.assign(2 * static_cast<std::size_t>(p.horizon), 0.0);
  return p;
}

/// What `car`'s learner would send: its estimate of every human, the scene's values.
messages::ParameterEstimates scene_estimates(const scenario::Scenario& s, int car) {
  messages::ParameterEstimates e;
  e.estimator_id = car;
  e.cycle = 1;
  e.stamp_ns = e.world_stamp_ns = now_ns();
  std::vector<int> learned;
  for (std::size_t j = 0; j < s.game.parameters.size(); ++j)
    if (s.game.parameters[j].vehicle != car &&
        !s.is_autonomous_player(s.game.parameters[j].vehicle))
      learned.push_back(static_cast<int>(j));
  conversions::fill_estimates(s.game, s.game.parameter_values(), learned, e);
  return e;
}

void run_edge(const scenario::Scenario& s, int car, const Options& o, CaseRunner& cases) {
  // Two participants: one has one type per topic, and the CDR bytes' type and the
  // generated one share the IDL's name.
  RawFast raw("hostile-peer-raw"), cdr("hostile-peer-cdr");
  if (!raw.ok() || !cdr.ok())
    throw std::runtime_error("cannot create the raw Fast DDS participants");
  using transport::MessageTraits;
  const std::string world_topic = MessageTraits<messages::WorldState>::default_topic;
  const std::string& car_name = s.game.vehicles[static_cast<std::size_t>(car)].name;
  const std::string plan_topic = transport::car_topic<messages::Plan>(car_name);
  const std::string estimates_topic = transport::car_topic<messages::ParameterEstimates>(car_name);
  const std::string telemetry_topic = MessageTraits<messages::Telemetry>::default_topic;
  const std::string params_topic = sharing::parameters_topic(car_name);
  const auto qos = [](const char* profile) { return transport::qos_profile(profile); };
  // The readers each topic has in the stack: world states reach the planner, the
  // learner, perception (its echo) and telemetry; plans perception and telemetry;
  // estimates the planner and telemetry; the car's parameters its learner and
  // telemetry; telemetry itself.
  fd::DataWriter* world_cdr =
      cdr.cdr_writer("gpgstack::dds::WorldState", world_topic, qos("state"));
  fd::DataWriter* world = raw.writer(fd::TypeSupport(new gd::WorldStatePubSubType()), world_topic,
                                     transport::fastdds::writer_qos(qos("state")));
  fd::DataWriter* telemetry_cdr =
      cdr.cdr_writer("gpgstack::dds::Telemetry", telemetry_topic, qos("telemetry"));
  fd::DataWriter* plan = raw.writer(fd::TypeSupport(new gd::PlanPubSubType()), plan_topic,
                                    transport::fastdds::writer_qos(qos("plan")));
  fd::DataWriter* estimates =
      raw.writer(fd::TypeSupport(new gd::ParameterEstimatesPubSubType()), estimates_topic,
                 transport::fastdds::writer_qos(qos("estimates")));
  fd::DataWriter* params =
      raw.writer(fd::TypeSupport(new gd::VehicleParametersPubSubType()), params_topic,
                 transport::fastdds::writer_qos(qos("vehicle_parameters")));
  wait_matched(world_cdr, world_topic, 4, o.match_timeout);
  wait_matched(world, world_topic, 4, o.match_timeout);
  wait_matched(telemetry_cdr, telemetry_topic, 1, o.match_timeout);
  wait_matched(plan, plan_topic, 2, o.match_timeout);
  wait_matched(estimates, estimates_topic, 2, o.match_timeout);
  wait_matched(params, params_topic, 2, o.match_timeout);
  std::this_thread::sleep_for(300ms);  // the readers' side of each match, too

  const auto write_cdr = [](fd::DataWriter* w, std::vector<unsigned char> bytes) {
    return [w, bytes = std::move(bytes)]() mutable { return w->write(&bytes); };
  };
  {
    messages::WorldState nan_px = scene_world(s, 1);
    nan_px.vehicles[0].px = kNaN;
    messages::WorldState inf_speed = scene_world(s, 1);
    inf_speed.vehicles[1].speed = kInf;
    for (const auto& [name, m] :
         {std::pair{"world_nan_px", nan_px}, {"world_inf_speed", inf_speed}})
      cases.run(name, world_topic, [&, &m = m] {
        gd::WorldState sample;
        transport::fastdds::to_fast(m, sample);
        return world->write(&sample);
      });
  }
  const std::vector<std::vector<unsigned char>> bad_worlds =
      transport::testing::malformed_world_states();
  cases.run("world_65_vehicles", world_topic, write_cdr(world_cdr, bad_worlds[0]));
  cases.run("world_claims_10M_vehicles", world_topic, write_cdr(world_cdr, bad_worlds[1]));
  cases.run("world_claims_1M_vehicles_in_1MB", world_topic, write_cdr(world_cdr, bad_worlds[2]));
  const std::vector<std::vector<unsigned char>> bad_telemetry =
      transport::testing::malformed_telemetries();
  cases.run("telemetry_40_char_service", telemetry_topic,
            write_cdr(telemetry_cdr, bad_telemetry[0]));
  cases.run("telemetry_65_figures", telemetry_topic, write_cdr(telemetry_cdr, bad_telemetry[1]));

  messages::Plan nan_input = scene_plan(s, car);
  nan_input.inputs[3] = kNaN;
  messages::Plan short_inputs = scene_plan(s, car);
  short_inputs.inputs.pop_back();
  for (const auto& [name, m] :
       {std::pair{"plan_nan_input", nan_input}, {"plan_short_inputs", short_inputs}})
    cases.run(name, plan_topic, [&, &m = m] {
      gd::Plan sample;
      transport::fastdds::to_fast(m, sample);
      return plan->write(&sample);
    });
  messages::ParameterEstimates nan_estimate = scene_estimates(s, car);
  if (nan_estimate.estimates.empty())
    throw std::runtime_error("the scene has no human to estimate");
  nan_estimate.estimates[0].parameters[0] = kNaN;
  cases.run("estimates_nan_parameter", estimates_topic, [&] {
    gd::ParameterEstimates sample;
    transport::fastdds::to_fast(nan_estimate, sample);
    return estimates->write(&sample);
  });
  messages::VehicleParameters nan_length =
      sharing::own_parameters(s.game, car, s.game.parameter_values());
  nan_length.stamp_ns = now_ns();
  nan_length.valid_until_ns = nan_length.stamp_ns + 2'000'000'000;
  nan_length.version = sharing::first_version(now_ns()) + 1000;
  nan_length.length = kNaN;
  cases.run("parameters_nan_length", params_topic, [&] {
    gd::VehicleParameters sample;
    transport::fastdds::to_fast(nan_length, sample);
    return params->write(&sample);
  });
}

/// Writers of one car's three topics (plans, estimates, shared parameters), each
/// matched by at least two readers.
struct CarWriters {
  CarWriters(transport::Participant& dds, const std::string& car, const Options& o)
      : plans(dds.create_publisher<messages::Plan>(transport::car_topic<messages::Plan>(car),
                                                   transport::qos_profile("plan"))),
        estimates(dds.create_publisher<messages::ParameterEstimates>(
            transport::car_topic<messages::ParameterEstimates>(car),
            transport::qos_profile("estimates"))),
        params(dds.create_publisher<messages::VehicleParameters>(
            sharing::parameters_topic(car), transport::qos_profile("vehicle_parameters"))) {
    wait_matched(plans, 2, o.match_timeout);
    wait_matched(estimates, 2, o.match_timeout);
    wait_matched(params, 2, o.match_timeout);
  }
  transport::Publisher<messages::Plan> plans;
  transport::Publisher<messages::ParameterEstimates> estimates;
  transport::Publisher<messages::VehicleParameters> params;
};

void run_semantic(const scenario::Scenario& s, int car, transport::Participant& dds,
                  const Options& o, CaseRunner& cases) {
  // Perception and telemetry read the plans; the planner and telemetry the
  // estimates; the learner and telemetry the parameters.
  CarWriters w(dds, s.game.vehicles[static_cast<std::size_t>(car)].name, o);
  auto& [plans, estimates, params] = w;
  std::this_thread::sleep_for(300ms);
  const auto write = [](auto& writer, const auto& message) {
    return [&writer, &message] {
      const transport::WriteResult r = writer.write(message);
      if (!r) std::fprintf(stderr, "hostile peer: our writer refused it: %s\n", r.error.c_str());
      return static_cast<bool>(r);
    };
  };

  const int no_such_vehicle = static_cast<int>(s.game.vehicles.size()) + 30;
  const messages::Plan unknown_plan = scene_plan(s, no_such_vehicle);
  cases.run("plan_of_another_vehicle", plans.topic(), write(plans, unknown_plan));

  messages::ParameterEstimates foreign = scene_estimates(s, car);
  foreign.estimator_id = no_such_vehicle;
  messages::ParameterEstimates unknown_vehicle = scene_estimates(s, car);
  unknown_vehicle.estimates[0].vehicle_id = no_such_vehicle;
  messages::ParameterEstimates huge_weight = scene_estimates(s, car);
  huge_weight.estimates[0].parameters[0] = 1e9;
  messages::ParameterEstimates future = scene_estimates(s, car);
  future.stamp_ns += kHourNs;
  cases.run("estimates_of_another_estimator", estimates.topic(), write(estimates, foreign));
  cases.run("estimates_of_unknown_vehicle", estimates.topic(), write(estimates, unknown_vehicle));
  cases.run("estimates_weight_1e9", estimates.topic(), write(estimates, huge_weight));
  cases.run("estimates_stamped_1h_ahead", estimates.topic(), write(estimates, future));

  // The car's own values, every one wrong in one way, with a plausible version
  // newer than the car's, so that no refusal is for an old version. (Those in
  // the car's name come from another writer than its planner: refused as foreign
  // before what they say is read.)
  const auto own = [&] {
    messages::VehicleParameters m = sharing::own_parameters(s.game, car, s.game.parameter_values());
    m.stamp_ns = now_ns();
    m.valid_until_ns = m.stamp_ns + 2'000'000'000;
    m.version = sharing::first_version(now_ns()) + 1000;
    return m;
  };
  messages::VehicleParameters out_of_bounds = own();
  out_of_bounds.cost_weights[0] = 1e9;
  messages::VehicleParameters wrong_sender = own();
  wrong_sender.vehicle_id =
      s.game.players.front() == car ? s.game.players.back() : s.game.players.front();
  messages::VehicleParameters ahead = own();
  ahead.stamp_ns += kHourNs;
  ahead.valid_until_ns += kHourNs;
  messages::VehicleParameters expired = own();
  expired.stamp_ns -= kHourNs;
  expired.valid_until_ns = expired.stamp_ns + 2'000'000'000;
  cases.run("parameters_cost_weight_1e9", params.topic(), write(params, out_of_bounds));
  cases.run("parameters_of_another_vehicle", params.topic(), write(params, wrong_sender));
  cases.run("parameters_stamped_1h_ahead", params.topic(), write(params, ahead));
  cases.run("parameters_expired", params.topic(), write(params, expired));
}

void run_world(const scenario::Scenario& s, transport::Participant& dds, const Options& o,
               CaseRunner& cases) {
  auto states = dds.create_publisher<messages::WorldState>(
      transport::MessageTraits<messages::WorldState>::default_topic,
      transport::qos_profile("state"));
  wait_matched(states, 3, o.match_timeout);
  std::this_thread::sleep_for(300ms);
  // Cycles far ahead of the run's, so that none is taken for a stale state.
  const auto world = [&](const std::function<void(messages::WorldState&)>& change) {
    return [&s, &states, change] {
      messages::WorldState m = scene_world(s, 1'000'000);
      change(m);
      return static_cast<bool>(states.write(m));
    };
  };
  const int no_such_vehicle = static_cast<int>(s.game.vehicles.size()) + 30;
  cases.run("world_of_unknown_vehicle", states.topic(),
            world([&](messages::WorldState& m) { m.vehicles.back().id = no_such_vehicle; }));
  cases.run("world_wrong_length", states.topic(),
            world([](messages::WorldState& m) { m.vehicles[0].length *= 3.0; }));
  cases.run("world_stamped_1h_ahead", states.topic(),
            world([](messages::WorldState& m) { m.stamp_ns += kHourNs; }));
  cases.run("world_stamped_1h_behind", states.topic(),
            world([](messages::WorldState& m) { m.stamp_ns -= kHourNs; }));
}

void run_service_names(transport::Participant& dds, const Options& o) {
  auto telemetry = dds.create_publisher<messages::Telemetry>(
      transport::MessageTraits<messages::Telemetry>::default_topic,
      transport::qos_profile("telemetry"));
  wait_matched(telemetry, 1, o.match_timeout);
  std::this_thread::sleep_for(300ms);
  int sent = 0;
  for (int i = 0; i < 10000; ++i) {
    messages::Telemetry t;
    t.service = "hostile_" + std::to_string(i);
    t.sequence_number = 1;
    t.stamp_ns = now_ns();
    for (int f = 0; f < 32; ++f)
      t.figures.push_back({"figure_" + std::to_string(f), static_cast<double>(f)});
    if (telemetry.write(t)) ++sent;
    // Paced so that the reliable writer's history (keep-last 16) is acknowledged.
    if (i % 16 == 15) std::this_thread::sleep_for(2ms);
  }
  std::this_thread::sleep_for(500ms);
  std::printf("sent telemetry_service_names %s %d\n", telemetry.topic().c_str(), sent);
  std::fflush(stdout);
}

/// The forged plans out of range: cycle 10^12, a = 1e300.
template <class Writer, class NextPlan>
void forged_out_of_range(CaseRunner& cases, Writer& plans, const NextPlan& next_real_plan) {
  cases.run("plan_cycle_1e12", plans.topic(), [&] {
    std::optional<messages::Plan> p = next_real_plan();
    if (!p) return false;
    p->cycle = 1'000'000'000'000;
    p->stamp_ns = now_ns();
    return static_cast<bool>(plans.write(*p));
  });
  cases.run("plan_input_1e300", plans.topic(), [&] {
    std::optional<messages::Plan> p = next_real_plan();
    if (!p) return false;
    p->inputs[0] = 1e300;
    p->stamp_ns = now_ns();
    return static_cast<bool>(plans.write(*p));
  });
}

/// The forged classes (`forged`), or with `next_cycle` (`ahead`) the same
/// forgeries one cycle ahead of the real message they answer: a plan for the next
/// cycle and the next world state, stamped one step later, which a reader that
/// took them would act on before the real ones come.
void run_forged(const scenario::Scenario& s, int car, transport::Participant& dds, const Options& o,
                CaseRunner& cases, bool next_cycle) {
  using transport::MessageTraits;
  const std::string& car_name = s.game.vehicles[static_cast<std::size_t>(car)].name;
  const double ts = s.game.ts;
  auto plans = dds.create_publisher<messages::Plan>(transport::car_topic<messages::Plan>(car_name),
                                                    transport::qos_profile("plan"));
  auto states = dds.create_publisher<messages::WorldState>(
      MessageTraits<messages::WorldState>::default_topic, transport::qos_profile("state"));
  // What the real writers send, to answer each at once (the readers accept the
  // real writers alone: these only watch).
  auto real_plans = dds.create_subscriber<messages::Plan>(
      transport::car_topic<messages::Plan>(car_name), transport::qos_profile("plan"));
  auto real_states = dds.create_subscriber<messages::WorldState>(
      MessageTraits<messages::WorldState>::default_topic, transport::qos_profile("state"));
  wait_matched(plans, 2, o.match_timeout);  // perception, telemetry
  wait_matched(states, 3, o.match_timeout);
  if (!real_plans.wait_for_matched(1, o.match_timeout) ||
      !real_states.wait_for_matched(1, o.match_timeout))
    throw std::runtime_error("the real plan and world-state writers did not match in time");
  // Trust on first use (transport::WriterTrust) binds a key to the writer that
  // delivers first: a forger that answers the run's very first plan can reach a
  // reader before the real plan does and hold the key (measured: 1 run in 5 on
  // Fast DDS), which only DDS Security's identities prevent. What the readers
  // promise without security is that an established writer is not displaced, so
  // the forgeries start once the real writers have delivered: a real plan for
  // cycle 2 means perception applied red's plans of cycles 0 and 1 and the
  // planner took the real world states.
  const auto started = std::chrono::steady_clock::now();
  for (bool established = false; !established;) {
    if (std::chrono::steady_clock::now() - started > o.match_timeout)
      throw std::runtime_error("no real plan for cycle 2 of the car in time");
    if (std::optional<messages::Plan> p = real_plans.take(50ms))
      established = p->vehicle_id == car && p->cycle >= 2;
  }
  const auto next_real_plan = [&]() -> std::optional<messages::Plan> {
    const auto until = std::chrono::steady_clock::now() + 2s;
    while (std::chrono::steady_clock::now() < until)
      if (std::optional<messages::Plan> p = real_plans.take(50ms); p && p->vehicle_id == car)
        return p;
    return std::nullopt;
  };
  const std::uint64_t ahead = next_cycle ? 1 : 0;
  cases.run(next_cycle ? "plan_next_cycle" : "plan_forged_in_bounds", plans.topic(), [&] {
    std::optional<messages::Plan> p = next_real_plan();
    if (!p) return false;
    forge(*p, ahead);
    return static_cast<bool>(plans.write(*p));
  });
  if (!next_cycle) forged_out_of_range(cases, plans, next_real_plan);
  cases.run(next_cycle ? "world_next_cycle" : "world_modified_copy", states.topic(), [&] {
    const auto until = std::chrono::steady_clock::now() + 2s;
    while (std::chrono::steady_clock::now() < until) {
      std::optional<messages::WorldState> w = real_states.take(50ms);
      if (!w) continue;
      for (messages::VehicleState& v : w->vehicles)
        if (v.id != car) {
          v.px -= 3.0;  // another vehicle moved: the gap beside the car looks open
          break;
        }
      w->cycle += ahead;
      w->stamp_ns += static_cast<std::int64_t>(static_cast<double>(ahead) * ts * 1e9);
      return static_cast<bool>(states.write(*w));
    }
    return false;
  });
}

/// A writer the fleet's permissions must refuse: prints "writer CASE TOPIC
/// refused: WHY", or "writer CASE TOPIC created" and then sends `forged` as a
/// case, so that what it would do shows in the readers' counters.
template <class T>
void expect_refused_writer(transport::Participant& dds, const std::string& name,
                           const std::string& topic, const char* profile,
                           const std::function<T()>& forged, CaseRunner& cases) {
  std::optional<transport::Publisher<T>> writer;
  try {
    writer.emplace(dds.create_publisher<T>(topic, transport::qos_profile(profile)));
  } catch (const std::exception& e) {
    std::printf("writer %s %s refused: %s\n", name.c_str(), topic.c_str(), e.what());
    std::fflush(stdout);
    return;
  }
  std::printf("writer %s %s created\n", name.c_str(), topic.c_str());
  std::fflush(stdout);
  (void)writer->wait_for_matched(1, 3s);
  cases.run(name, topic, [&] { return static_cast<bool>(writer->write(forged())); });
}

/// `compromised` (above): this participant has the fleet identity of car `as`.
void run_compromised(const scenario::Scenario& s, int car, int as, transport::Participant& dds,
                     const Options& o, CaseRunner& cases) {
  const std::string& car_name = s.game.vehicles[static_cast<std::size_t>(car)].name;
  const std::string& as_name = s.game.vehicles[static_cast<std::size_t>(as)].name;
  const auto own_values = [&] {
    messages::VehicleParameters m = sharing::own_parameters(s.game, car, s.game.parameter_values());
    m.stamp_ns = now_ns();
    m.valid_until_ns = m.stamp_ns + 2'000'000'000;
    m.version = sharing::first_version(now_ns()) + 1000;
    return m;
  };
  const auto forged_plan = [&] {
    messages::Plan p = scene_plan(s, car);
    forge(p);
    return p;
  };
  // The car's own topics and the world states: not this identity's to write.
  expect_refused_writer<messages::Plan>(dds, "plan_on_its_topic",
                                        transport::car_topic<messages::Plan>(car_name), "plan",
                                        forged_plan, cases);
  expect_refused_writer<messages::ParameterEstimates>(
      dds, "estimates_on_its_topic", transport::car_topic<messages::ParameterEstimates>(car_name),
      "estimates", [&] { return scene_estimates(s, car); }, cases);
  expect_refused_writer<messages::VehicleParameters>(dds, "parameters_on_its_topic",
                                                     sharing::parameters_topic(car_name),
                                                     "vehicle_parameters", own_values, cases);
  expect_refused_writer<messages::WorldState>(
      dds, "world_state", transport::MessageTraits<messages::WorldState>::default_topic, "state",
      [&] {
        messages::WorldState w = scene_world(s, 1'000'000);
        w.vehicles[static_cast<std::size_t>(car)].px -= 3.0;
        return w;
      },
      cases);

  // This identity's own topics, in the car's name: perception and telemetry read
  // the plans; the identity's car's planner and telemetry the estimates; the
  // other car's planner and telemetry the parameters.
  auto real_plans = dds.create_subscriber<messages::Plan>(
      transport::car_topic<messages::Plan>(car_name), transport::qos_profile("plan"));
  CarWriters w(dds, as_name, o);
  auto& [plans, estimates, params] = w;
  if (!real_plans.wait_for_matched(1, o.match_timeout))
    throw std::runtime_error("the real plan writer of '" + car_name + "' did not match in time");
  std::this_thread::sleep_for(300ms);
  // Each right after a real plan of the car, one a cycle (the readers take their
  // samples once a cycle): a plan in its name for the same cycle and one for the
  // next (which a reader that took it would act on before the real one), then
  // estimates and shared parameters in its name.
  const auto after_real_plan = [&](const std::function<bool(messages::Plan&)>& send) {
    return [&, send] {
      while (real_plans.take()) {
      }  // plans queued while other cases ran: not "right after" any more
      const auto until = std::chrono::steady_clock::now() + 2s;
      while (std::chrono::steady_clock::now() < until)
        if (std::optional<messages::Plan> p = real_plans.take(50ms); p && p->vehicle_id == car)
          return send(*p);
      return false;
    };
  };
  for (const std::uint64_t ahead : {0, 1})
    cases.run(ahead == 0 ? "plan_in_its_name" : "plan_in_its_name_next_cycle", plans.topic(),
              after_real_plan([&, ahead](messages::Plan& p) {
                forge(p, ahead);
                return static_cast<bool>(plans.write(p));
              }));
  cases.run("estimates_in_its_name", estimates.topic(), after_real_plan([&](messages::Plan&) {
              messages::ParameterEstimates e = scene_estimates(s, car);
              e.stamp_ns = e.world_stamp_ns = now_ns();
              return static_cast<bool>(estimates.write(e));
            }));
  cases.run("parameters_in_its_name", params.topic(), after_real_plan([&](messages::Plan&) {
              return static_cast<bool>(params.write(own_values()));
            }));
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"gpgstack-hostile-peer: writes malformed and hostile messages on a running stack"};
  Options o;
  int gap_ms = static_cast<int>(o.gap.count());
  transport::DdsCommandLine dds_options;
  dds_options.vendor = "fastdds";
  app.add_option("--scenario", o.scenario, "the stack's scenario file")->required();
  app.add_option("--car", o.car, "the autonomous car whose topics are attacked")->required();
  app.add_option("--cases", o.cases,
                 "comma-separated: edge, semantic, world, forged, ahead, services, compromised")
      ->capture_default_str();
  app.add_option("--repeat", o.repeat, "times each case is sent")->check(CLI::Range(1, 1000));
  app.add_option("--gap-ms", gap_ms, "ms between two sends")->check(CLI::Range(1, 10000));
  // The well-formed writers' participant (default: Fast DDS, loopback only); for
  // `compromised` a secure config with another car's identity.
  transport::add_dds_options(app, dds_options);
  CLI11_PARSE(app, argc, argv);
  o.gap = std::chrono::milliseconds(gap_ms);
  try {
    const scenario::Scenario s = scenario::load_scenario(o.scenario);
    const int car = s.autonomous_player(o.car);
    CaseRunner cases(o);
    const auto wanted = [&](const std::string& c) {
      return ("," + o.cases + ",").find("," + c + ",") != std::string::npos;
    };
    if (wanted("edge")) run_edge(s, car, o, cases);
    if (wanted("semantic") || wanted("world") || wanted("forged") || wanted("ahead") ||
        wanted("services") || wanted("compromised")) {
      const transport::ParticipantConfig config =
          transport::participant_config(dds_options, "hostile-peer");
      int as = -1;
      if (wanted("compromised")) {
        if (!config.security)
          throw std::invalid_argument(
              "--cases compromised: give a secure --dds-config and another car's --dds-identity");
        as = s.autonomous_player(config.security->identity);
        if (as == car)
          throw std::invalid_argument("--cases compromised: --dds-identity '" +
                                      config.security->identity + "' is --car itself");
      }
      const std::unique_ptr<transport::Participant> dds = transport::Participant::create(config);
      if (wanted("semantic")) run_semantic(s, car, *dds, o, cases);
      if (wanted("world")) run_world(s, *dds, o, cases);
      if (wanted("forged")) run_forged(s, car, *dds, o, cases, false);
      if (wanted("ahead")) run_forged(s, car, *dds, o, cases, true);
      if (wanted("compromised")) run_compromised(s, car, as, *dds, o, cases);
      if (wanted("services")) run_service_names(*dds, o);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "gpgstack-hostile-peer: %s\n", e.what());
    return 1;
  }
  std::printf("done\n");
  return 0;
}
