# DDS Security for vehicle-to-vehicle sharing: every participant authenticates
# with its fleet identity (PKI-DH), the fleet's governance protects the
# shared-parameters topics (gpgstack/vehicle_parameters/<car>: authenticated,
# access-controlled, encrypted) and each car's permissions let it write only its
# own topic. Loopback only, as every default. Make the fleet first:
#
#   deploy/make-fleet-pki.sh --out FLEET --vehicles red,yellow --observers perception,telemetry
#   gpgstack-planner --dds-config config/dds/secure-vehicle.yaml --dds-fleet FLEET --vehicle red
#
# Planners and learners take their car's identity; other services name one with
# --dds-identity (an observer of the fleet). See config/dds/README.md for what was
# measured and why the secure domain runs one vendor.
dds:
  vendor: cyclonedds
  domain_id: 0
network:
  interfaces: [127.0.0.1]
  peers: [127.0.0.1]
  multicast: false
  max_participants: 20
security:
  # fleet: the folder deploy/make-fleet-pki.sh made (relative to this file, or
  # absolute); none here: give it with --dds-fleet.
  domain_vendor: cyclonedds   # the one vendor of the secure domain
