#pragma once
namespace gpgstack::transport::detail {
/// Name of a QoS policy by its DDS-spec id (1 … 22, the ids both vendors share);
/// nullptr for others, which the vendor backends name themselves.
const char* standard_policy_name(int id);
}  // namespace gpgstack::transport::detail
