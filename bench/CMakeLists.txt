# Benchmarks that measure a library on the scenes of the project: they use what
# is above that library (the scenario reader, the planner), so they live here, not
# in the library's folder (a library's own bench/ uses only what is below it).
gpgstack_add_benchmark(gpg_evaluation_benchmark SOURCE game/gpg_evaluation_benchmark.cpp
  LIBS gpgstack_game gpgstack_scenario LABEL game)
# The exact model on the queue family with every pair listed: cost per evaluation
# against the interacting pairs.
gpgstack_add_benchmark(exact_queue_evaluation_benchmark
  SOURCE game/exact_queue_evaluation_benchmark.cpp LIBS gpgstack_game gpgstack_scenario LABEL game)
gpgstack_add_benchmark(learning_update_benchmark SOURCE learning/learning_update_benchmark.cpp
  LIBS gpgstack_learning gpgstack_planning gpgstack_scenario LABEL learning)
