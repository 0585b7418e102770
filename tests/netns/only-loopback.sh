# Sourced (POSIX sh): only_loopback succeeds when this network namespace has no
# interface but lo, the one test a private namespace made by
# run-in-private-netns.sh passes (as gpgstack::transport::in_private_network_namespace
# checks in C++). GPGSTACK_PRIVATE_NETNS=1 says a namespace was made; this says
# that the one we are in is it: a variable set by hand in a normal shell must not
# start DDS in the host's namespace. `other_interfaces` prints the others. (Asked
# of the kernel by netlink: /sys/class/net shows the namespace sysfs was mounted
# in, which is the host's after `unshare --net`.)
other_interfaces() {
  ip -o link show 2>/dev/null | awk -F': ' '{ sub(/@.*/, "", $2); if ($2 != "lo") printf "%s ", $2 }'
}
only_loopback() {
  command -v ip >/dev/null 2>&1 || return 1
  [ -z "$(other_interfaces)" ]
}
