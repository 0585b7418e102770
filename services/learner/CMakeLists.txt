# gpgstack-learner: the online learner of one autonomous car.
add_library(gpgstack_learner_node learner_config.cpp learner_node.cpp)
target_include_directories(gpgstack_learner_node PUBLIC .)
target_link_libraries(gpgstack_learner_node
  PUBLIC gpgstack_service gpgstack_simulation gpgstack_conversions gpgstack_config
  PRIVATE gpgstack_warnings)

add_executable(gpgstack-learner main.cpp)
target_link_libraries(gpgstack-learner PRIVATE gpgstack_learner_node gpgstack_warnings)
gpgstack_install_program(gpgstack-learner)
