// The experiment tool's tables: potential, progress, safety and solve times.
#include "experiment_helpers.hpp"

namespace gpgstack::experiment {

using namespace detail;

namespace {

// Column width of the behaviour names (at least the paper's 9).
int name_width(const ExperimentOptions& o) {
  std::size_t w = 9;
  for (const auto* list : {&o.humans, &o.beliefs})
    for (const std::string& n : *list) w = std::max(w, n.size());
  return static_cast<int>(w);
}

std::string mode_text(const ExperimentOptions& o) {
  return "[" + std::string(solver::to_string(o.limits)) + " limits]";
}

void print_potential_table(const ExperimentOptions& o, const Inputs& in,
                           const scenario::Scenario& s, const Outcomes& outcomes) {
  const int w = name_width(o);
  const bool paper = in.paper.has_value();
  std::printf(
      "\nClosed-loop potential (Σ_t of every player's stage costs, shared terms in each) and max "
      "violation (the paper's measure), %d steps %s\n",
      s.steps, mode_text(o).c_str());
  std::printf("%-*s %-*s | %9s%s | %9s%s | %9s%s | %9s%s\n", w, "human", w, "belief", "P fixed",
              paper ? "     paper  ratio" : "", "P learn", paper ? "     paper  ratio" : "",
              "viol fix", paper ? "     paper" : "", "viol lrn", paper ? "     paper" : "");
  for (const std::string& h : o.humans)
    for (const std::string& b : o.beliefs) {
      const PaperCase* pc = paper ? in.paper->find(h, b) : nullptr;
      std::printf("%-*s %-*s |", w, h.c_str(), w, b.c_str());
      for (const bool learning : {false, true}) {
        const Outcome* r = find(outcomes, h, b, learning);
        const double ref = pc ? (learning ? pc->potential_learning : pc->potential_fixed) : 0;
        if (r) {
          std::printf(" %9.4f", r->result.potential_shared_per_player);
          if (pc)
            std::printf(" %9.4f %6.3f", ref, ratio(r->result.potential_shared_per_player, ref));
        } else {
          std::printf(" %9s", "-");
          if (pc) std::printf(" %9.4f %6s", ref, "-");
        }
        std::printf(" |");
      }
      for (const bool learning : {false, true}) {
        const Outcome* r = find(outcomes, h, b, learning);
        if (r) {
          std::printf(" %9.2e", r->result.max_violation);
        } else {
          std::printf(" %9s", "-");
        }
        if (pc) std::printf(" %9.2e", learning ? pc->violation_learning : pc->violation_fixed);
        std::printf(learning ? "\n" : " |");
      }
    }
  std::printf("(with the shared terms counted once:");
  for (const auto& [key, r] : outcomes)
    std::printf(" %s/%s/%s %.4f", std::get<0>(key).c_str(), std::get<1>(key).c_str(),
                run_name(std::get<2>(key)), r.result.potential_shared_once);
  std::printf(")\n");
}

void print_progress_table(const ExperimentOptions& o, const scenario::Scenario& s,
                          const Outcomes& outcomes) {
  const int w = name_width(o);
  std::printf(
      "\nProgress: did each autonomous car do what it is in the scene for (its goal), at which "
      "step, how far it drove and how long it stood (below %.1f m/s) %s\n",
      simulation::kSlowSpeed, mode_text(o).c_str());
  for (const auto& [key, out] : outcomes)
    for (const simulation::CarProgress& p : simulation::measure_progress(s, out.result)) {
      std::printf("%-*s %-*s %-8s | %-8s ", w, std::get<0>(key).c_str(), w,
                  std::get<1>(key).c_str(), run_name(std::get<2>(key)),
                  s.game.vehicles[static_cast<std::size_t>(p.vehicle)].name.c_str());
      std::printf("%-13s ",
                  simulation::goal_verdict(p.has_goal, p.completed, p.completed_step).c_str());
      std::printf("| %6.1f m driven, %4.1f s standing | ends at x %6.1f y %5.2f v %5.2f\n",
                  p.distance, p.slow_seconds, p.final_state[0], p.final_state[1], p.final_state[3]);
    }
}

void print_safety_table(const ExperimentOptions& o, const scenario::Scenario& s,
                        const Outcomes& outcomes) {
  const int w = name_width(o);
  std::printf(
      "\nSafety: the smallest exact distance between two vehicles over the run, at the steps and "
      "between them [m] (margin of the plan check: %.2f m; collision model: %s), and the "
      "autonomous cars' plans: applied / shifted / safe stop (refused by status, by check) %s\n",
      car::plan_check_margin(s.game),
      std::string(game::kCollisionModelNames.name(s.game.collision.model)).c_str(),
      mode_text(o).c_str());
  const auto name = [&](int v) {
    return v >= 0 ? s.game.vehicles[static_cast<std::size_t>(v)].name : std::string("-");
  };
  for (const auto& [key, out] : outcomes) {
    const simulation::RunResult& r = out.result;
    car::CarCounts c;
    for (const car::CarCounts& g : r.gate_counts) c += g;
    std::printf("%-*s %-*s %-8s | min %7.3f (%s-%s, step %d) | ", w, std::get<0>(key).c_str(), w,
                std::get<1>(key).c_str(), run_name(std::get<2>(key)), r.min_distance,
                name(r.closest_pair[0]).c_str(), name(r.closest_pair[1]).c_str(), r.closest_step);
    if (c.applied + c.shifted + c.safe_stops > 0) {
      std::printf("%d / %d / %d (%d, %d)\n", c.applied, c.shifted, c.safe_stops, c.failed_status,
                  c.failed_check);
    } else {
      std::printf("all applied (plan acceptance: always)\n");
    }
  }
}

void print_timing_table(const ExperimentOptions& o, const scenario::Scenario& s,
                        const Outcomes& outcomes) {
  const int w = name_width(o);
  std::printf(
      "\nSolve times and work per step of every player's GPG and every autonomous car's "
      "learning update: wall time [ms] and evaluations of the objective (the same on every "
      "machine); limit: stopped on time or evaluations %s\n",
      mode_text(o).c_str());
  std::printf("%-*s %-*s %-8s | %-12s %-10s %-8s | %8s %8s %8s | %8s %8s %5s\n", w, "human", w,
              "belief", "run", "vehicle", "role", "solve", "mean", "p99", "max", "ev mean",
              "ev max", "limit");
  const auto row = [&](const auto& key, const std::string& vehicle, const std::string& role,
                       const char* what, const SolveWork& work) {
    std::printf("%-*s %-*s %-8s | %-12s %-10s %-8s | %8.3f %8.3f %8.3f | %8.1f %8.0f %5d\n", w,
                std::get<0>(key).c_str(), w, std::get<1>(key).c_str(), run_name(std::get<2>(key)),
                vehicle.c_str(), role.c_str(), what, work.seconds.mean * 1e3,
                work.seconds.p99 * 1e3, work.seconds.max * 1e3, work.evaluations.mean,
                work.evaluations.max, work.limit_hits);
  };
  for (const auto& [key, out] : outcomes) {
    // The autonomous cars first (the planners a vehicle runs), then the simulated humans.
    for (const bool autonomous : {true, false})
      for (std::size_t p = 0; p < out.gpg.size(); ++p) {
        const game::Vehicle& v = s.game.vehicles[static_cast<std::size_t>(s.game.players[p])];
        if ((v.role == game::VehicleRole::Autonomous) != autonomous) continue;
        row(key, v.name, role_name(v.role), "gpg", out.gpg[p]);
      }
    for (std::size_t a = 0; a < out.learning.size(); ++a) {
      const int p = out.result.autonomous_players[a];
      const game::Vehicle& v = s.game.vehicles[static_cast<std::size_t>(s.game.players[p])];
      row(key, v.name, role_name(v.role), "learning", out.learning[a]);
    }
  }
}

// The paper's timing table of the learning runs, beside the first autonomous car's.
void print_paper_timing(const ExperimentOptions& o, const Inputs& in, const Outcomes& outcomes) {
  if (!in.paper) return;
  const int w = name_width(o);
  std::printf(
      "\nThe learning runs beside the paper's timing [ms] (paper: %s): the first autonomous "
      "car's GPG per step and its learning update %s\n",
      "Ryzen 7 PRO 4750U, Python + panocpy", mode_text(o).c_str());
  std::printf("%-*s %-*s | %8s %8s | %8s %8s | %8s %8s | %8s %8s\n", w, "human", w, "belief",
              "GPG max", "mean", "paper mx", "paper mn", "learn mx", "mean", "paper mx",
              "paper mn");
  for (const std::string& h : o.humans)
    for (const std::string& b : o.beliefs) {
      const Outcome* l = find(outcomes, h, b, true);
      const PaperCase* pc = in.paper->find(h, b);
      if (!l || !pc || l->result.autonomous_players.empty() || l->learning.empty()) continue;
      const SolveWork& gpg = l->gpg[static_cast<std::size_t>(l->result.autonomous_players[0])];
      const SolveWork& learn = l->learning[0];
      std::printf("%-*s %-*s | %8.3f %8.3f | %8.3f %8.3f | %8.3f %8.3f | %8.3f %8.3f\n", w,
                  h.c_str(), w, b.c_str(), gpg.seconds.max * 1e3, gpg.seconds.mean * 1e3,
                  pc->gpg_max * 1e3, pc->gpg_mean * 1e3, learn.seconds.max * 1e3,
                  learn.seconds.mean * 1e3, pc->update_max * 1e3, pc->update_mean * 1e3);
    }
}

}  // namespace

void print_tables(const ExperimentOptions& o, const Inputs& in, const scenario::Scenario& scenario,
                  const Outcomes& outcomes) {
  std::printf("\nScenario %s: %zu vehicles, %zu of them deciding; limits: %s. GPG: %s",
              scenario.name.c_str(), scenario.game.vehicles.size(), scenario.game.players.size(),
              std::string(solver::to_string(o.limits)).c_str(),
              describe_limits(scenario.solver).c_str());
  if (scenario.learning)
    std::printf("; learner: %s", describe_limits(scenario.learning->solver).c_str());
  std::printf("\n");
  print_progress_table(o, scenario, outcomes);
  print_potential_table(o, in, scenario, outcomes);
  print_safety_table(o, scenario, outcomes);
  print_timing_table(o, scenario, outcomes);
  print_paper_timing(o, in, outcomes);
}

}  // namespace gpgstack::experiment
