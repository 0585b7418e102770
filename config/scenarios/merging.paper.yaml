# The paper's reference values for config/scenarios/merging.yaml: Evens,
# Schuurmans & Patrinos, ECC 2022 (the merging scenario of its experiments). The
# numbers are those of the tables in the paper's LaTeX source (its filecontents);
# see the reference note on the merging scenario, section 8:
#   potential, violation: the table of closed-loop potential and constraint violation
#     (experiments/merging_scenario_ECC/potential_violation.csv), fixed belief
#     ("simple") and online learning;
#   learning_timing: the timing table of the learning runs
#     (experiments/merging_scenario_ECC/timing_learning_reduced.csv), the GPG solve
#     and the update of theta per step, max and mean, in seconds, on an AMD Ryzen 7
#     PRO 4750U with Python + panocpy.
# Read by gpgstack-experiment (--paper); every key below is required, others are refused.
source: Evens, Schuurmans, Patrinos, ECC 2022 (potential_violation.csv, timing_learning_reduced.csv)
cases:
  - human: courteous
    belief: courteous
    potential: {fixed: 36.1757919623, learning: 36.1734551045}
    violation: {fixed: 0, learning: 0}
    learning_timing: {gpg_max: 0.012943, gpg_mean: 0.0025610, update_max: 0.005521, update_mean: 0.0017260}
  - human: courteous
    belief: stubborn
    potential: {fixed: 74.5530504414, learning: 35.9573532389}
    violation: {fixed: 0, learning: 0}
    learning_timing: {gpg_max: 0.093539, gpg_mean: 0.0127627, update_max: 0.103011, update_mean: 0.0255025}
  - human: stubborn
    belief: courteous
    potential: {fixed: 125.4973078423, learning: 44.4726490458}
    violation: {fixed: 3.6669081268, learning: 0.0086314009}
    learning_timing: {gpg_max: 0.036776, gpg_mean: 0.0117786, update_max: 0.102345, update_mean: 0.0427574}
  - human: stubborn
    belief: stubborn
    potential: {fixed: 44.1246099017, learning: 44.1251950346}
    violation: {fixed: 0.0095409141, learning: 0.0097823581}
    learning_timing: {gpg_max: 0.059985, gpg_mean: 0.0130962, update_max: 0.101903, update_mean: 0.0306740}
