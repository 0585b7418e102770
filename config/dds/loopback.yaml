# The DDS settings every gpgstack process uses unless told otherwise: loopback
# only. These are also the built-in defaults (gpgstack::transport::NetworkConfig),
# so this file changes nothing; copy it to make a config for a real network.
dds:
  vendor: cyclonedds     # or fastdds; a process's --dds overrides it
  domain_id: 0
network:
  interfaces: [127.0.0.1]
  peers: [127.0.0.1]
  multicast: false
  max_participants: 20   # DDS processes of one domain on one host, both vendors together
