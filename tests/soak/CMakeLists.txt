# Short soaks (deploy/soak.sh --check), one per vendor choice: the whole stack in
# realtime for four episodes of the scene (44 s: --duration 43s, since perception
# ends the episode running when the time is up), checked against #13's thresholds
# (no deadline miss, end-to-end p99 at most the solve p99 + 2 ms, memory growth under
# 1 MB after the warm-up, nothing lost on the reliable topics). The planner runs at
# SCHED_FIFO 50 as deployed (tests/netns keeps root's privilege; without it the
# planner logs that it runs with normal scheduling). Run alone: their
# latency figures are the machine's, not the neighbouring tests'. Long soaks run the
# same script by hand (docs/soak/).
foreach(dds cyclonedds fastdds mixed)
  add_test(NAME soak_short_${dds}
    COMMAND ${PROJECT_SOURCE_DIR}/deploy/soak.sh --duration 43s --warmup-s 15 --dds ${dds}
            --scenario ${PROJECT_SOURCE_DIR}/config/scenarios/merging.exact.yaml
            --realtime-priority 50 --build-dir ${PROJECT_BINARY_DIR}
            --out ${CMAKE_CURRENT_BINARY_DIR}/short-${dds} --check)
  set_tests_properties(soak_short_${dds} PROPERTIES LABELS soak TIMEOUT 240 RUN_SERIAL TRUE)
endforeach()
