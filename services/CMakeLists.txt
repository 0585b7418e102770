# One folder per service process; each is a thin main over a node class.
add_subdirectory(common)
add_subdirectory(planner)
add_subdirectory(perception_replay)
add_subdirectory(learner)
add_subdirectory(telemetry)
