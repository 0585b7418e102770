// Uses the installed gpgstack: solves a tiny problem, parses names, loads the
// installed merging scenario, and (with DDS) links the whole transport.
// Usage: consumer [scenario.yaml] (default: the installed config's merging scenario).
// Exit code 0 only when everything checks out.
#include "gpgstack/conversions/game_messages.hpp"
#include "gpgstack/game/dynamics.hpp"
#include "gpgstack/messages/validation.hpp"
#include "gpgstack/names/name_table.hpp"
#include "gpgstack/scenario/scenario.hpp"
#include "gpgstack/simulation/metrics.hpp"
#include "gpgstack/solver/alm_solver.hpp"
#include "gpgstack/solver/problem.hpp"
#ifdef CONSUMER_WITH_DDS
#include "gpgstack/transport/config_file.hpp"
#include "gpgstack/transport/participant.hpp"
#include "gpgstack/transport/vendor.hpp"
#endif

#include <cmath>
#include <cstdio>
#include <exception>
#include <string>
#include <utility>
#include <vector>

namespace {

namespace solver = gpgstack::solver;

// minimize (x0 − 2)² + (x1 + 1)² over [−1, 1]²: the solution is (1, −1).
class TinyProblem : public solver::Problem {
 public:
  solver::ProblemDimensions dimensions() const override { return {2, 0, 0}; }
  const solver::Box& variable_bounds() const override { return box_; }
  double eval_f(solver::crvec x) override {
    return (x[0] - 2) * (x[0] - 2) + (x[1] + 1) * (x[1] + 1);
  }
  void eval_grad_f(solver::crvec x, solver::rvec grad) override {
    grad[0] = 2 * (x[0] - 2);
    grad[1] = 2 * (x[1] + 1);
  }

 private:
  solver::Box box_ = solver::Box::uniform(2, -1.0, 1.0);
};

int failures = 0;

void check(bool ok, const std::string& what) {
  std::printf("%s: %s\n", ok ? "ok" : "FAILED", what.c_str());
  if (!ok) ++failures;
}

enum class Colour { Red, Yellow };
constexpr gpgstack::names::NameTable kColours{
    std::pair{Colour::Red, std::string_view("red")},
    std::pair{Colour::Yellow, std::string_view("yellow")}};

}  // namespace

int main(int argc, char** argv) {
  if (argc > 2) {
    std::fprintf(stderr, "usage: consumer [scenario.yaml]\n");
    return 2;
  }
  const std::string scenario_path = argc == 2 ? argv[1] : CONSUMER_SCENARIO;
  try {
    TinyProblem problem;
    solver::AlmSolver alm;
    solver::AlmIterate it{.x = solver::Vec::Zero(2)};
    const solver::AlmStats stats = alm.solve(problem, it);
    check(stats.status == solver::SolverStatus::Converged && std::abs(it.x[0] - 1) < 1e-6 &&
              std::abs(it.x[1] + 1) < 1e-6,
          "solver: " + std::string(solver::to_string(stats.status)) + " at (" +
              std::to_string(it.x[0]) + ", " + std::to_string(it.x[1]) + ")");

    namespace game = gpgstack::game;
    check(game::parse_dynamics_model("kinematic_bicycle") == game::DynamicsModel::KinematicBicycle,
          "game: parse_dynamics_model(\"kinematic_bicycle\")");
    const gpgstack::scenario::Scenario scenario = gpgstack::scenario::load_scenario(scenario_path);
    check(scenario.steps > 0, "scenario: load_scenario(" + scenario_path + "): " + scenario.name +
                                  ", " + std::to_string(scenario.steps) + " steps");
    const gpgstack::messages::WorldState world = gpgstack::conversions::to_world_state(
        scenario.game,
        {scenario.initial_states,
         std::vector<Eigen::Vector2d>(scenario.game.vehicles.size(), Eigen::Vector2d::Zero())},
        0, 0);
    check(gpgstack::messages::validate(world).empty(),
          "conversions: the scenario's world state is a valid message");

    check(kColours.parse("yellow") == Colour::Yellow, "names: NameTable::parse");
    check(!gpgstack::messages::validate(gpgstack::messages::Plan{}).empty(),
          "messages: an empty plan is rejected");

#ifdef CONSUMER_WITH_DDS
    namespace transport = gpgstack::transport;
    check(transport::parse_vendor("cyclonedds") == transport::Vendor::CycloneDds,
          "transport: parse_vendor(\"cyclonedds\")");
    // gpgstack::transport_config, which the transport links.
    check(
        transport::parse_participant_config("dds:\n  domain_id: 3\n", "inline.yaml").domain_id == 3,
        "transport: parse_participant_config");
    // Not called (no participant, no network): referencing it links the vendors.
    auto* volatile create = &transport::Participant::create;
    check(create != nullptr, "transport: Participant::create linked");
#endif
  } catch (const std::exception& e) {
    std::printf("FAILED: exception: %s\n", e.what());
    return 1;
  }
  std::printf("%s\n", failures == 0 ? "consumer: all checks passed" : "consumer: checks failed");
  return failures == 0 ? 0 : 1;
}
