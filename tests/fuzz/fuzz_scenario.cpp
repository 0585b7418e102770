// Fuzz target: scenario files (config/scenarios/*.yaml), read by
// scenario::parse_scenario.
//
// Any text either reads or is refused with config::ConfigError naming the file
// ("<origin>:<line>: <key>: <reason>"); nothing else may escape. A scenario that
// reads is one the rest of the stack can use without a second check: its game
// builds (game::GpgProblem refuses inconsistent definitions with
// std::invalid_argument), takes the scenario's initial states, and evaluates to
// finite cost and constraints at the inputs nearest zero; its learning problem
// builds; its behaviours and autonomous players are what the file names.
#include "gpgstack/config/config_error.hpp"
#include "gpgstack/game/gpg_problem.hpp"
#include "gpgstack/learning/kkt_learning_problem.hpp"
#include "gpgstack/scenario/scenario.hpp"
#include "gpgstack/solver/box.hpp"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <stdexcept>
#include <string>

namespace {

using namespace gpgstack;

const std::string kOrigin = "fuzz/scenario.yaml";

[[noreturn]] void broken(const std::string& what) {
  std::fprintf(stderr, "fuzz_scenario: %s\n", what.c_str());
  std::abort();
}

void check_game(const scenario::Scenario& s) {
  const game::GameDefinition& def = s.game;
  if (s.initial_states.size() != def.vehicles.size())
    broken(std::to_string(s.initial_states.size()) + " initial states for " +
           std::to_string(def.vehicles.size()) + " vehicles");
  try {
    game::GpgProblem problem(def);
    problem.set_initial_states(s.initial_states);
    const solver::ProblemDimensions d = problem.dimensions();
    solver::Vec u(d.n), g(d.m), h(d.p);
    solver::project(problem.variable_bounds(), solver::Vec::Zero(d.n), u);
    const double f = problem.eval_f_g_h(u, g, h);
    if (!std::isfinite(f) || !g.allFinite() || !h.allFinite())
      broken("the game evaluates to a non-finite cost or constraint at u = Π(0): f = " +
             std::to_string(f));
    if (s.learning)
      learning::KktLearningProblem(problem.shared_definition(), problem.shared_layout(),
                                   s.learning->problem);
  } catch (const std::invalid_argument& e) {
    broken(std::string("the game library refuses an accepted scenario: ") + e.what());
  }
}

void check_names(const scenario::Scenario& s) {
  for (const scenario::Behaviour& b : s.behaviours) {
    if (s.behaviour(b.vehicle, b.name).values != b.values)
      broken("behaviour '" + b.name + "' of vehicle " + std::to_string(b.vehicle) +
             " is given twice, with other values");
    if (s.with_behaviour(s.game.parameter_values(), b).size() != s.game.parameters.size())
      broken("a behaviour changes the size of θ");
  }
  for (std::size_t v = 0; v < s.game.vehicles.size(); ++v) {
    if (!s.is_autonomous_player(static_cast<int>(v))) continue;
    if (s.autonomous_player(s.game.vehicles[v].name) != static_cast<int>(v))
      broken("autonomous_player does not find '" + s.game.vehicles[v].name + "'");
    for (const scenario::Behaviour& b : s.behaviours) {
      try {
        if (s.beliefs_of(static_cast<int>(v), b.name, "").size() != s.game.parameters.size())
          broken("beliefs_of changes the size of θ");
      } catch (const std::invalid_argument&) {
        // A behaviour no human defines: documented.
      }
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const scenario::Scenario s = scenario::parse_scenario(text, kOrigin);
    check_game(s);
    check_names(s);
  } catch (const config::ConfigError& e) {
    if (std::string(e.what()).rfind(kOrigin + ":", 0) != 0)
      broken(std::string("an error that does not name the file: ") + e.what());
  }
  return 0;
}
