// Writes the record files the gpgstack-record tests read, into DIR:
//   good.gpgrec        10 world states (cycles 0-9), a plan, a telemetry message;
//   cut.gpgrec         the same, cut in the middle of record 6;
//   flipped.gpgrec     the same, one byte of record 3 flipped;
//   every-kind.gpgrec  one record of each kind (a seed of tests/fuzz's record reader).
#include "gpgstack/messages/sample_messages.hpp"
#include "gpgstack/records/record_file.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <vector>

using namespace gpgstack;

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: record_fixture DIR\n");
    return 2;
  }
  try {
    const std::filesystem::path dir = argv[1];
    std::filesystem::create_directories(dir);
    const std::string good = (dir / "good.gpgrec").string();
    std::vector<std::uint64_t> starts;
    {
      records::RecordWriter out(good, {.scenario = "merging", .writer = "record_fixture"});
      for (int cycle = 0; cycle < 10; ++cycle) {
        messages::WorldState w = messages::samples::world_state(1);
        w.cycle = static_cast<std::uint64_t>(cycle);
        w.stamp_ns = 200'000'000LL * cycle;
        out.flush();
        starts.push_back(std::filesystem::file_size(good));
        out.write({w.stamp_ns + 1000, "gpgstack/world_state", w});
      }
      out.write({2'000'000'000LL, "gpgstack/plan", messages::samples::plan(1)});
      out.write({2'100'000'000LL, "gpgstack/telemetry", messages::samples::telemetry(1)});
    }
    const std::string cut = (dir / "cut.gpgrec").string();
    std::filesystem::copy_file(good, cut, std::filesystem::copy_options::overwrite_existing);
    std::filesystem::resize_file(cut, starts[6] + 10);
    const std::string flipped = (dir / "flipped.gpgrec").string();
    std::filesystem::copy_file(good, flipped, std::filesystem::copy_options::overwrite_existing);
    std::fstream f(flipped, std::ios::in | std::ios::out | std::ios::binary);
    const auto at = static_cast<std::streamoff>(starts[3] + 60);
    f.seekg(at);
    char c = 0;
    f.get(c);
    f.seekp(at);
    f.put(static_cast<char>(c ^ 0x01));
    if (!f) return 1;
    records::RecordWriter every((dir / "every-kind.gpgrec").string(),
                                {.scenario = "merging", .writer = "record_fixture"});
    every.write({1, "gpgstack/world_state", messages::samples::world_state(1)});
    every.write({2, "gpgstack/plan", messages::samples::plan(1)});
    every.write({3, "gpgstack/parameter_estimates", messages::samples::parameter_estimates(1)});
    every.write({4, "gpgstack/vehicle_parameters", messages::samples::vehicle_parameters(1)});
    every.write({5, "gpgstack/telemetry", messages::samples::telemetry(1)});
    every.flush();
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
}
