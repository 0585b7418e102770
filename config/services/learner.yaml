# gpgstack-learner: the online learner of one autonomous car's beliefs.
scenario: ../scenarios/merging.yaml  # relative to this file
vehicle: red                         # the autonomous car whose beliefs are learned
belief: courteous                    # its initial belief of the humans
limits: realtime                     # deterministic drops the solvers' wall-clock caps
sharing: true                        # follow the other cars' shared parameters (learn them while missing)
unshared_belief: ""                  # another car's behaviour believed while it shares nothing ("": the scenario's)
parameter_bounds: ../sharing/parameter_bounds.yaml  # physical bounds of received parameters
wait_for_shared: false               # lockstep: wait for the other cars' parameters before the first state
shared_timeout_ms: 10000
max_stamp_skew_ms: 5000              # refuse states stamped further than this from now
