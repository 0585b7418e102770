add_subdirectory(solver)
add_subdirectory(game)
add_subdirectory(planning)
add_subdirectory(simulation)
