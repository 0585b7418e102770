#pragma once
// Which API a case goes through: ours (gpgstack's transport) or the vendor's raw
// API. The ping passes it to its pong on the command line (--pong <vendor> <api>).
#include <string>

namespace gpgstack::transport::bench {

enum class Api { Ours, Raw };

/// "ours" or "raw", the names the command line, the topics and the report use.
const char* to_string(Api api);
/// Parses those names; throws std::invalid_argument naming the bad value.
Api parse_api(const std::string& s);

}  // namespace gpgstack::transport::bench
