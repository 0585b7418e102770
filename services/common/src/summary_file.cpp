#include "gpgstack/service/summary_file.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace gpgstack::service {

void write_summary(const std::string& path, const std::string& text, spdlog::logger& log) {
  const std::string tmp = path + ".tmp";
  std::FILE* f = std::fopen(tmp.c_str(), "w");
  const bool written = f != nullptr && std::fwrite(text.data(), 1, text.size(), f) == text.size();
  const bool closed = f != nullptr && std::fclose(f) == 0;
  if (!written || !closed || std::rename(tmp.c_str(), path.c_str()) != 0) {
    log.error("cannot write the summary {}: {}", path, std::strerror(errno));
    return;
  }
  log.info("summary written to {}", path);
}

}  // namespace gpgstack::service
