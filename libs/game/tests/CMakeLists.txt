foreach(name collision_test cost_terms_test dynamics_test gpg_problem_test scenario_test)
  gpgstack_add_gtest(${name} LABEL game LIBS gpgstack_game)
endforeach()
