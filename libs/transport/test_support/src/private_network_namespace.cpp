#include "gpgstack/transport/private_network_namespace.hpp"

#include <net/if.h>

#include <string>

namespace gpgstack::transport {

bool in_private_network_namespace() {
  struct if_nameindex* list = if_nameindex();
  if (list == nullptr) return false;
  bool only_lo = true;
  for (struct if_nameindex* i = list; i->if_index != 0; ++i)
    if (std::string(i->if_name) != "lo") only_lo = false;
  if_freenameindex(list);
  return only_lo;
}

}  // namespace gpgstack::transport
