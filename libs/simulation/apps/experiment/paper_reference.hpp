#pragma once
// The paper's reference values of the merging experiment, read from a small YAML
// data file next to the scenario (config/scenarios/merging.paper.yaml). Strict:
// every key is required, unknown keys are refused, errors read
// "file:line: key: reason".
#include <map>
#include <string>
#include <utility>

namespace gpgstack::experiment {

/// One human behaviour × initial belief of the paper's tables.
struct PaperCase {
  double potential_fixed = 0, potential_learning = 0;
  double violation_fixed = 0, violation_learning = 0;
  /// Timing of the learning runs [s]: the GPG solve and the update of θ per step.
  double gpg_max = 0, gpg_mean = 0, update_max = 0, update_mean = 0;
};

struct PaperReference {
  std::string source;
  std::map<std::pair<std::string, std::string>, PaperCase> cases;  ///< by (human, belief)

  /// The case, or nullptr if the file has none for (human, belief).
  const PaperCase* find(const std::string& human, const std::string& belief) const;
};

/// Throws config::ConfigError for a missing or malformed file.
PaperReference load_paper_reference(const std::string& path);

}  // namespace gpgstack::experiment
