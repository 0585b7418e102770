# gpgstack-perception-replay: the world state every cycle.
source: simulation                   # simulation (closed loop) or record (open-loop replay)
scenario: ../scenarios/merging.yaml  # relative to this file
human: courteous                     # the human drivers' true behaviour
clock: lockstep                      # lockstep (reproducible) or realtime (fixed Ts tick)
limits: deterministic                # the human drivers' solvers
steps: 0                             # 0: the scenario's
lockstep_timeout_ms: 10000           # lockstep: wait this long for every planner's answer
repeat_ms: 50                        # lockstep: resend the state this often until answered
startup_timeout_ms: 30000            # the first cycle waits this long for every planner
record_in: ""                        # record source: the file to replay
rate: 1.0                            # record source: replay speed factor
belief: courteous                    # for the result file: the planners' initial belief
learning: false                      # for the result file: whether the planners learn
