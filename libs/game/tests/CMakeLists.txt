foreach(name collision_test cost_terms_test dynamics_test separating_hyperplane_test
    separation_test)
  gpgstack_add_gtest(${name} LABEL game LIBS gpgstack_game)
endforeach()
# The GPG on the merging scenario: the scenario library reads it.
gpgstack_add_gtest(gpg_problem_test LABEL game LIBS gpgstack_game gpgstack_scenario_test_support)
# Which pairs can interact: random rollouts against the boxes, and the merging scene.
gpgstack_add_gtest(reach_bounds_test LABEL game LIBS gpgstack_game gpgstack_scenario)
