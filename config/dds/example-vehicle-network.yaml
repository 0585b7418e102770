# An example of widening the network: a vehicle whose DDS processes talk to a
# second computer at 192.168.50.2 over the interface 192.168.50.1, unicast only.
# Never used by default, by any script or by any test: a process uses it only
# when started with --dds-config config/dds/example-vehicle-network.yaml.
dds:
  vendor: fastdds
  domain_id: 7
network:
  interfaces: [192.168.50.1]
  peers: [192.168.50.1, 192.168.50.2]
  multicast: false
  max_participants: 20
