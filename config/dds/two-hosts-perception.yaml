# Two hosts joined by one link, as tests/faults/network-impairment.sh builds them:
# this is the perception host, 10.77.0.1; the other is the planner host, 10.77.0.2. These
# addresses exist only inside the test's own network namespaces, which have no
# route out; no default config uses this file.
dds:
  vendor: cyclonedds
  domain_id: 0
network:
  interfaces: [10.77.0.1]
  peers: [10.77.0.1, 10.77.0.2]
  multicast: false
  max_participants: 20
