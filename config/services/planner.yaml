# gpgstack-planner: the GPG planner of one autonomous car. Every key can be
# overridden on the command line (--deadline-ms 150 for deadline_ms).
scenario: ../scenarios/merging.yaml  # relative to this file
vehicle: red                         # the autonomous vehicle to plan for: name or id
belief: courteous                    # believed human behaviour until the first estimate
deadline_ms: 200                     # a plan is published within this of its state's stamp
publish_margin_ms: 10                # kept back for conversion and publishing (measured: larger wins)
limits: realtime                     # realtime: wall-clock caps and fallback; deterministic: neither
wait_for_estimates: false            # true: wait for each cycle's estimate (lockstep learning runs)
estimate_timeout_ms: 10000
state_timeout_ms: 500                # no valid world state for this long: publish a safe stop (2.5 cycles: one lost state is covered by the shifted plan)
max_stamp_skew_ms: 5000              # refuse states stamped further than this from now
max_estimate_age_ms: 2000            # refuse estimates stamped longer ago than this
telemetry_every: 5                   # cycles between telemetry reports
inject_solve_delay_ms: 0             # test option: delay every inject_every-th solve
inject_every: 0
sharing: true                        # vehicle-to-vehicle: share this car's parameters, use the others'
sharing_validity_ms: 2000            # how long receivers may use what this car sends
sharing_period_ms: 500               # sent again this often, each time with a new validity
parameter_bounds: ../sharing/parameter_bounds.yaml  # physical bounds of received parameters
unshared_belief: ""                  # another car's behaviour believed while it shares nothing ("": the scenario's)
wait_for_shared: false               # lockstep: wait for the other cars' parameters before cycle 0
shared_timeout_ms: 10000
lock_memory: false                   # mlockall (needs CAP_IPC_LOCK or a large RLIMIT_MEMLOCK)
realtime_priority: 0                 # SCHED_FIFO priority 1-99 (needs CAP_SYS_NICE); 0: normal
cpu: -1                              # pin to this CPU; -1: any
