# gpgstack-telemetry: latency, deadline outcomes, metrics, records and reports.
scenario: ../scenarios/merging.yaml  # names the vehicles; relative to this file
http_bind: 127.0.0.1     # /metrics endpoint; to expose it, this interface's own address
http_port: 9464          # 0: any free port (logged); -1: no endpoint
deadline_ms: 200         # plans received later than this after their state are late
summary_period_ms: 5000  # the live one-line summary
record_flush_ms: 200     # the record reaches the file this often: a kill -9 loses at most this
max_samples: 20000       # newest latency samples kept per series (67 min at 5 Hz), preallocated
metrics_window_samples: 3000  # live quantiles (/metrics, summary line): the newest samples
processing_nice: 10      # the recording/measuring thread; arrival stamps are taken before it
arrival_priority: 0      # SCHED_FIFO of the DDS threads that stamp arrivals (0: normal scheduling)
record: ""               # record file of every message; "" for none (launch.sh sets one)
report_dir: ""           # end-of-run report folder; "" for none (launch.sh sets one)
