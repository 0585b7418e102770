#include "bench_api.hpp"

#include <stdexcept>

namespace gpgstack::transport::bench {

const char* to_string(Api api) { return api == Api::Ours ? "ours" : "raw"; }

Api parse_api(const std::string& s) {
  if (s == "ours") return Api::Ours;
  if (s == "raw") return Api::Raw;
  throw std::invalid_argument("unknown API '" + s + "': expected ours or raw");
}

}  // namespace gpgstack::transport::bench
