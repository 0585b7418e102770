# gpgstack-learner: the online learner of one autonomous car's beliefs.
scenario: ../scenarios/merging.yaml  # relative to this file
vehicle: red                         # the autonomous car whose beliefs are learned
belief: courteous                    # its initial belief of the humans
limits: realtime                     # deterministic drops the solvers' wall-clock caps
