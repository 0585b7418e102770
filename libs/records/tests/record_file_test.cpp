#include "gpgstack/records/record_file.hpp"
#include "gpgstack/messages/sample_messages.hpp"
#include "gpgstack/records/record_text.hpp"
#include "malloc_counter.hpp"
#include "proto_conversions.hpp"

#include <google/protobuf/util/delimited_message_util.h>
#include <gtest/gtest.h>
#include <zlib.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

namespace gpgstack::records {
namespace {

namespace samples = messages::samples;

std::string temp_path(const std::string& name) {
  return (std::filesystem::path(::testing::TempDir()) / name).string();
}

// One record of every kind, then more world states: 8 records.
std::vector<RecordEntry> entries() {
  std::vector<RecordEntry> out = {
      {100, "gpgstack/world_state", samples::world_state(1)},
      {200, "gpgstack/plan", samples::plan(1)},
      {300, "gpgstack/parameter_estimates", samples::parameter_estimates(1)},
      {400, "gpgstack/vehicle_parameters", samples::vehicle_parameters(1)},
      {500, "gpgstack/telemetry", samples::telemetry(1)}};
  for (int i = 2; i <= 4; ++i)
    out.push_back({100 + 100 * i * 10, "gpgstack/world_state", samples::world_state(i)});
  return out;
}

// Writes the entries and returns the byte offset where each record starts.
std::vector<std::uint64_t> write_file(const std::string& path) {
  std::vector<std::uint64_t> starts;
  RecordWriter out(path, {.scenario = "merging", .writer = "record_file_test"});
  for (const RecordEntry& e : entries()) {
    out.flush();
    starts.push_back(std::filesystem::file_size(path));
    out.write(e);
  }
  out.flush();
  return starts;
}

std::vector<RecordEntry> read_all(RecordReader& in) {
  std::vector<RecordEntry> got;
  while (std::optional<RecordEntry> e = in.next()) got.push_back(std::move(*e));
  return got;
}

void expect_same(const RecordEntry& a, const RecordEntry& b) {
  EXPECT_EQ(a.receive_ns, b.receive_ns);
  EXPECT_EQ(a.topic, b.topic);
  EXPECT_TRUE(a.message == b.message) << "record of kind " << kind_name(a.message) << " differs";
}

TEST(RecordFile, EveryKindRoundTripsExactly) {
  const std::string path = temp_path("roundtrip.gpgrec");
  write_file(path);
  RecordReader in(path);
  EXPECT_EQ(in.header().schema_version, kSchemaVersion);
  EXPECT_EQ(in.header().scenario, "merging");
  EXPECT_EQ(in.header().writer, "record_file_test");
  EXPECT_GT(in.header().created_ns, 0);
  const std::vector<RecordEntry> got = read_all(in);
  EXPECT_FALSE(in.error().has_value()) << in.error()->message;
  const std::vector<RecordEntry> want = entries();
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t i = 0; i < got.size(); ++i) expect_same(got[i], want[i]);
  EXPECT_EQ(in.offset(), std::filesystem::file_size(path));
}

TEST(RecordFile, ACutFileKeepsEveryRecordBeforeTheCut) {
  const std::string path = temp_path("cut.gpgrec");
  const std::vector<std::uint64_t> starts = write_file(path);
  // Cut in the middle of record 5 (a world state).
  std::filesystem::resize_file(path, starts[5] + 20);
  RecordReader in(path);
  const std::vector<RecordEntry> got = read_all(in);
  ASSERT_EQ(got.size(), 5u);
  for (std::size_t i = 0; i < got.size(); ++i) expect_same(got[i], entries()[i]);
  ASSERT_TRUE(in.error().has_value());
  EXPECT_EQ(in.error()->offset, starts[5]);
  EXPECT_EQ(in.error()->record, 5u);
  EXPECT_EQ(in.error()->message.rfind(path + ": byte " + std::to_string(starts[5]) +
                                          ": record 5: truncated: the record needs ",
                                      0),
            0u)
      << in.error()->message;
  EXPECT_NE(in.error()->message.find("(the 5 records before it are intact)"), std::string::npos);
  // Cut inside the length prefix of record 3: the file ends at its first byte.
  std::filesystem::resize_file(path, starts[3] + 1);
  RecordReader again(path);
  EXPECT_EQ(read_all(again).size(), 3u);
  ASSERT_TRUE(again.error().has_value());
  EXPECT_EQ(again.error()->offset, starts[3]);
}

TEST(RecordFile, AFlippedByteIsFoundByTheChecksum) {
  const std::string path = temp_path("flipped.gpgrec");
  const std::vector<std::uint64_t> starts = write_file(path);
  {
    // A byte deep inside record 1 (the plan's numbers), where the Protobuf wire
    // format alone would still parse.
    std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
    f.seekg(static_cast<std::streamoff>(starts[1] + 200));
    char c = 0;
    f.get(c);
    f.seekp(static_cast<std::streamoff>(starts[1] + 200));
    f.put(static_cast<char>(c ^ 0x10));
  }
  RecordReader in(path);
  EXPECT_EQ(read_all(in).size(), 1u);
  ASSERT_TRUE(in.error().has_value());
  EXPECT_EQ(in.error()->offset, starts[1]);
  EXPECT_NE(in.error()->reason.find("checksum mismatch"), std::string::npos) << in.error()->message;
}

TEST(RecordFile, ALyingLengthIsRefusedBeforeAllocating) {
  const std::string path = temp_path("lying.gpgrec");
  const std::vector<std::uint64_t> starts = write_file(path);
  std::filesystem::resize_file(path, starts[2]);
  {
    std::ofstream f(path, std::ios::app | std::ios::binary);
    const unsigned char huge[] = {0xff, 0xff, 0xff, 0xff, 0x0f};  // varint 2^32 − 1
    f.write(reinterpret_cast<const char*>(huge), sizeof huge);
  }
  RecordReader in(path);
  EXPECT_EQ(read_all(in).size(), 2u);
  ASSERT_TRUE(in.error().has_value());
  EXPECT_NE(in.error()->reason.find("corrupted: a record of 4294967295 bytes"), std::string::npos)
      << in.error()->message;
}

TEST(RecordFile, AHeaderThatClaimsMoreThanTheFileIsRefusedBeforeAllocating) {
  // A 109-byte file: a frame whose record field claims 1 GB. Protobuf's delimited
  // parser reserved 50 MB for it (found by tests/fuzz's fuzz_record_reader,
  // corpus/record_reader/regression-lying-header-length.gpgrec).
  const std::string frame = std::string("\x12\x80\x80\x80\x80\x04", 6) + std::string(100, 'x');
  const std::string bytes = std::string(1, static_cast<char>(frame.size())) + frame;
  gpgstack_reset_largest_allocation();
  EXPECT_THROW(RecordReader::from_bytes(bytes, "lying-header.gpgrec"), RecordError);
  EXPECT_LT(gpgstack_largest_allocation(), std::size_t{1} << 20);
}

TEST(RecordFile, OtherSchemaVersionsAndOtherFilesAreRefused) {
  const std::string path = temp_path("v2.gpgrec");
  {
    RecordWriter out(
        path, {.schema_version = kSchemaVersion + 1, .scenario = "merging", .writer = "test"});
  }
  try {
    RecordReader in(path);
    FAIL() << "accepted schema version " << kSchemaVersion + 1;
  } catch (const RecordError& e) {
    EXPECT_EQ(std::string(e.what()),
              path + ": written with record schema version " + std::to_string(kSchemaVersion + 1) +
                  "; this build reads version " + std::to_string(kSchemaVersion));
  }
  const std::string text = temp_path("text.gpgrec");
  std::ofstream(text) << "scenario: merging\n";
  EXPECT_THROW(RecordReader{text}, RecordError);
  EXPECT_THROW(RecordReader{temp_path("missing.gpgrec")}, RecordError);
  EXPECT_THROW(RecordReader{"/dev/null"}, RecordError);
}

TEST(RecordFile, ACorruptedHeaderIsRefused) {
  const std::string path = temp_path("header.gpgrec");
  write_file(path);
  {
    std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(12);  // inside the header's magic
    f.put('X');
  }
  try {
    RecordReader in(path);
    FAIL() << "accepted a corrupted header";
  } catch (const RecordError& e) {
    EXPECT_EQ(std::string(e.what()),
              path + ": not a gpgstack record file, or its header is corrupted (at byte 0)");
  }
  // A first length prefix that claims 4 GB in a 5-byte file.
  const std::string lying = temp_path("lying-header.gpgrec");
  {
    std::ofstream f(lying, std::ios::binary);
    const unsigned char huge[] = {0xff, 0xff, 0xff, 0xff, 0x0f};
    f.write(reinterpret_cast<const char*>(huge), sizeof huge);
  }
  EXPECT_THROW(RecordReader{lying}, RecordError);
}

TEST(RecordFile, BytesInMemoryReadAsTheFileWouldBe) {
  const std::string path = temp_path("memory.gpgrec");
  const std::vector<std::uint64_t> starts = write_file(path);
  std::ifstream file(path, std::ios::binary);
  const std::string bytes{std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>()};
  RecordReader whole = RecordReader::from_bytes(bytes, "received.gpgrec");
  EXPECT_EQ(whole.header().writer, "record_file_test");
  const std::vector<RecordEntry> got = read_all(whole);
  EXPECT_FALSE(whole.error().has_value());
  const std::vector<RecordEntry> want = entries();
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t i = 0; i < got.size(); ++i) expect_same(got[i], want[i]);
  EXPECT_EQ(whole.offset(), bytes.size());

  RecordReader cut = RecordReader::from_bytes(bytes.substr(0, starts[5] + 20), "received.gpgrec");
  EXPECT_EQ(read_all(cut).size(), 5u);
  ASSERT_TRUE(cut.error().has_value());
  EXPECT_EQ(cut.error()->offset, starts[5]);
  EXPECT_EQ(cut.error()->message.rfind("received.gpgrec: byte " + std::to_string(starts[5]), 0), 0u)
      << cut.error()->message;
  EXPECT_THROW(RecordReader::from_bytes("scenario: merging\n", "text"), RecordError);
}

// A record no RecordWriter writes (it validates), framed and checksummed as it
// would: what another writer, or a bug, could put in a file.
void append_raw(const std::string& path, const proto::Record& record) {
  proto::Frame frame;
  frame.set_record(record.SerializeAsString());
  frame.set_crc32(
      static_cast<std::uint32_t>(::crc32(0L, reinterpret_cast<const Bytef*>(frame.record().data()),
                                         static_cast<uInt>(frame.record().size()))));
  std::ofstream out(path, std::ios::binary | std::ios::app);
  ASSERT_TRUE(google::protobuf::util::SerializeDelimitedToOstream(frame, &out));
}

std::string reason_for(const Message& message, void (*edit)(proto::Record&)) {
  const std::string path = temp_path("raw.gpgrec");
  { RecordWriter out(path, {.scenario = "merging", .writer = "test"}); }
  proto::Record record;
  to_proto(message, record);
  edit(record);
  append_raw(path, record);
  RecordReader in(path);
  if (in.next()) return "read";
  return in.error() ? in.error()->reason : "no error";
}

TEST(RecordFile, AnEnumNumberPastItsTypeIsRefusedNotWrapped) {
  // The enums are uint8 in the domain, uint32 in the file: 257 wrapped to 1 (a
  // human read as autonomous) before it was refused.
  EXPECT_EQ(reason_for(samples::world_state(1),
                       [](proto::Record& r) {
                         r.mutable_world_state()->mutable_vehicles(2)->set_role(257);
                       }),
            "vehicles[2].role = 257 is not a VehicleRole");
  EXPECT_EQ(reason_for(samples::world_state(1),
                       [](proto::Record& r) {
                         r.mutable_world_state()->mutable_vehicles(2)->set_role(7);
                       }),
            "invalid world_state: vehicles[2].role = 7 is not a VehicleRole");
  EXPECT_EQ(
      reason_for(samples::plan(1), [](proto::Record& r) { r.mutable_plan()->set_status(256); }),
      "status = 256 is not a PlanStatus");
  EXPECT_EQ(reason_for(samples::plan(1),
                       [](proto::Record& r) {
                         r.mutable_plan()->mutable_predictions(1)->set_parameter_source(1u << 20);
                       }),
            "predictions[1].parameter_source = 1048576 is not a ParameterSource");
  EXPECT_EQ(reason_for(samples::plan(1), [](proto::Record&) {}), "read");
}

TEST(RecordFile, TheWriterRefusesInvalidMessages) {
  RecordWriter out(temp_path("invalid.gpgrec"), {.scenario = "merging", .writer = "test"});
  messages::WorldState w = samples::world_state(1);
  w.vehicles[1].px = std::nan("");
  try {
    out.write({1, "gpgstack/world_state", w});
    FAIL() << "wrote a NaN state";
  } catch (const RecordError& e) {
    EXPECT_NE(
        std::string(e.what()).find("refusing to record an invalid world_state: vehicles[1].px"),
        std::string::npos)
        << e.what();
  }
  // A name that is no UTF-8 would be written, but not read back (Protobuf's
  // strings are UTF-8): the reader would stop there and lose what follows.
  messages::Telemetry t = samples::telemetry(1);
  t.service = "plan\xffner";
  try {
    out.write({2, "gpgstack/telemetry", t});
    FAIL() << "wrote a service name that is not UTF-8";
  } catch (const RecordError& e) {
    EXPECT_NE(std::string(e.what()).find("invalid telemetry: service is not UTF-8 text"),
              std::string::npos)
        << e.what();
  }
  EXPECT_EQ(out.records_written(), 0u);
}

TEST(RecordText, WorldStatesAsCsvRows) {
  EXPECT_EQ(world_state_csv_header(),
            "cycle,stamp_ns,vehicle_id,role,px,py,heading,speed,last_input_0,last_input_1");
  const messages::WorldState w = samples::world_state(1);
  const std::string rows = world_state_csv_rows(w);
  EXPECT_EQ(static_cast<std::size_t>(std::count(rows.begin(), rows.end(), '\n')),
            w.vehicles.size());
  const std::string first = rows.substr(0, rows.find('\n'));
  EXPECT_EQ(
      first.rfind(std::to_string(w.cycle) + "," + std::to_string(w.stamp_ns) + "," +
                      std::to_string(w.vehicles[0].id) + "," + to_string(w.vehicles[0].role) + ",",
                  0),
      0u)
      << first;
  EXPECT_EQ(std::count(first.begin(), first.end(), ','), 9);
  const std::string json = to_json({7, "gpgstack/plan", samples::plan(1)});
  EXPECT_NE(json.find("\"topic\":\"gpgstack/plan\""), std::string::npos) << json;
  EXPECT_NE(json.find("\"plan\":{"), std::string::npos) << json;
}

TEST(RecordText, ATimelineRowPerRecordOfEveryKind) {
  EXPECT_EQ(timeline_csv_header(),
            "receive_ns,kind,source,sequence,status,stamp_ns,world_stamp_ns");
  messages::Plan p = samples::plan(3);
  p.status = messages::PlanStatus::FallbackShifted;
  EXPECT_EQ(timeline_csv_row({9, "gpgstack/plan", p}),
            "9,plan," + std::to_string(p.vehicle_id) + "," + std::to_string(p.cycle) +
                ",fallback-shifted," + std::to_string(p.stamp_ns) + "," +
                std::to_string(p.world_stamp_ns) + "\n");
  const messages::WorldState w = samples::world_state(2);
  EXPECT_EQ(timeline_csv_row({5, "gpgstack/world_state", w}),
            "5,world_state,perception," + std::to_string(w.cycle) + ",-," +
                std::to_string(w.stamp_ns) + ",0\n");
  messages::Telemetry t;
  t.service = "planner/red";
  t.sequence_number = 12;
  t.stamp_ns = 44;
  EXPECT_EQ(timeline_csv_row({6, "gpgstack/telemetry", t}), "6,telemetry,planner/red,12,-,44,0\n");
}

TEST(RecordText, AFiguresRowPerFigureOfATelemetryAndNoneForOtherKinds) {
  EXPECT_EQ(figures_csv_header(), "receive_ns,service,sequence,name,value");
  messages::Telemetry t;
  t.service = "planner/red";
  t.sequence_number = 12;
  t.figures = {{"rejected/gpgstack/world_state", 3.0}, {"solve_ms", 0.25}};
  EXPECT_EQ(figures_csv_rows({6, "gpgstack/telemetry", t}),
            "6,planner/red,12,rejected/gpgstack/world_state,3\n6,planner/red,12,solve_ms,0.25\n");
  EXPECT_EQ(figures_csv_rows({5, "gpgstack/world_state", samples::world_state(2)}), "");
}

}  // namespace
}  // namespace gpgstack::records
