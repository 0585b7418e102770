add_subdirectory(solver)
add_subdirectory(game)
