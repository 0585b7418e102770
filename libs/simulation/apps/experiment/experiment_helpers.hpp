#pragma once
// Small helpers the experiment tool's steps share (options, runs, tables, files).
#include "experiment.hpp"

#include "gpgstack/names/name_table.hpp"
#include "gpgstack/solver/alm_solver.hpp"

#include "gpgstack/config/config_error.hpp"

#include "gpgstack/car/car.hpp"
#include "gpgstack/simulation/online_belief_learner.hpp"
#include "gpgstack/simulation/progress.hpp"
#include "gpgstack/simulation/svg_figures.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <numeric>
#include <set>
#include <sstream>

namespace gpgstack::experiment::detail {

// The names of a table's entries, for CLI::IsMember; `except` are left out.
template <class Enum, std::size_t N>
std::vector<std::string> names_of(const names::NameTable<Enum, N>& table,
                                  std::initializer_list<Enum> except = {}) {
  std::vector<std::string> out;
  for (const auto& [value, name] : table.entries)
    if (std::find(except.begin(), except.end(), value) == except.end()) out.emplace_back(name);
  return out;
}

inline bool stopped_on_limit(solver::SolverStatus s) {
  return s == solver::SolverStatus::TimeLimit || s == solver::SolverStatus::EvaluationLimit;
}

inline double ratio(double ours, double paper) { return paper != 0 ? ours / paper : 0.0; }

inline std::string limit_text(int limit) {
  return limit == std::numeric_limits<int>::max() ? "unlimited" : std::to_string(limit);
}

inline std::string seconds_text(solver::Seconds t) {
  if (std::isinf(t.count())) return "none";
  std::ostringstream o;
  o << t.count() << " s";
  return o.str();
}

// "time cap 0.1 s (inner 0.1 s), evaluations 6000 (inner unlimited), iterations 25 x 500"
inline std::string describe_limits(const solver::AlmSolver::Options& o) {
  return "time cap " + seconds_text(o.max_time) + " (inner " + seconds_text(o.inner.max_time) +
         "), evaluations " + limit_text(o.max_evaluations) + " (inner " +
         limit_text(o.inner.max_evaluations) + "), iterations " + std::to_string(o.max_iterations) +
         " x " + std::to_string(o.inner.max_iterations);
}

inline const Outcome* find(const Outcomes& outcomes, const std::string& h, const std::string& b,
                           bool learning) {
  const auto it = outcomes.find({h, b, learning});
  return it == outcomes.end() ? nullptr : &it->second;
}

// The RunCase name of a behaviour choice ("-": the file's parameters).
inline std::string behaviour_of(const std::string& choice) {
  return choice == kNoBehaviour ? std::string() : choice;
}

inline const char* run_name(bool learning) { return learning ? "learning" : "fixed"; }

inline std::string role_name(game::VehicleRole role) {
  return std::string(game::kVehicleRoleNames.name(role));
}

// Fails with a clear message unless `dir` exists (or can be made) and is writable.
inline void require_writable_directory(const std::string& dir, const std::string& option) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir))
    throw UsageError(option + " " + dir + ": cannot create the directory" +
                     (ec ? ": " + ec.message() : std::string()));
  const fs::path probe = fs::path(dir) / ".gpgstack-experiment-write-test";
  const bool writable = static_cast<bool>(std::ofstream(probe) << "");
  fs::remove(probe, ec);
  if (!writable) throw UsageError(option + " " + dir + ": the directory is not writable");
}

inline void write_file(const std::string& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + path);
  std::fprintf(stderr, "wrote %s\n", path.c_str());
}

// Without --scenario: the repository's file from a checkout's top folder, else the
// one installed beside the tool (<prefix>/bin/../share/gpgstack/config/...).
inline std::string default_scenario_path(const std::string& in_checkout) {
  namespace fs = std::filesystem;
  if (fs::exists(in_checkout)) return in_checkout;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return in_checkout;
  const fs::path installed =
      exe.parent_path().parent_path() / "share/gpgstack/config/scenarios/merging.yaml";
  return fs::exists(installed) ? installed.string() : in_checkout;
}

}  // namespace gpgstack::experiment::detail
