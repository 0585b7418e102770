#include "gpgstack/records/record_file.hpp"

#include "gpgstack/messages/validation.hpp"
#include "proto_conversions.hpp"

#include <google/protobuf/io/coded_stream.h>
#include <google/protobuf/io/zero_copy_stream_impl.h>
#include <google/protobuf/util/delimited_message_util.h>
#include <zlib.h>

#include <chrono>
#include <filesystem>
#include <sstream>

namespace gpgstack::records {
namespace {

constexpr const char* kMagic = "gpgstack-record";
/// The largest frame a reader accepts: far above the largest valid message (a Plan
/// of 53 kB, see libs/messages/limits.hpp), far below what a lying length can ask.
constexpr std::uint32_t kMaxFrameBytes = 4u << 20;

std::uint32_t crc32_of(const std::string& bytes) {
  return static_cast<std::uint32_t>(
      ::crc32(0L, reinterpret_cast<const Bytef*>(bytes.data()), static_cast<uInt>(bytes.size())));
}

std::string validate_message(const Message& m) {
  return std::visit([](const auto& msg) { return messages::validate(msg); }, m);
}

// One length-delimited frame, read by hand rather than with
// ParseDelimitedFromZeroCopyStream: to tell a cut file from a corrupted one, and to
// refuse a lying length before allocating (Protobuf reserves up to 50 MB for a
// string whose length a prefix claims, so a 100-byte file could make a reader
// allocate 50 MB). `left`: the bytes the input has from here. Empty when the
// frame's bytes are in `bytes`, else why not.
std::string read_frame(google::protobuf::io::ZeroCopyInputStream& raw, std::uint64_t left,
                       std::string& bytes) {
  google::protobuf::io::CodedInputStream in(&raw);
  std::uint32_t length = 0;
  if (!in.ReadVarint32(&length)) return "truncated: the file ends inside a length prefix";
  // The prefix was read from those bytes, so it is no longer than they are.
  left -= google::protobuf::io::CodedOutputStream::VarintSize32(length);
  if (length > kMaxFrameBytes)
    return "corrupted: a record of " + std::to_string(length) + " bytes (at most " +
           std::to_string(kMaxFrameBytes) + ")";
  if (length > left)
    return "truncated: the record needs " + std::to_string(length) + " bytes, the file has " +
           std::to_string(left) + " left";
  if (!in.ReadString(&bytes, static_cast<int>(length))) return "read error";
  return {};
}

}  // namespace

const char* kind_name(const Message& message) {
  static constexpr const char* kNames[] = {"world_state", "plan", "parameter_estimates",
                                           "vehicle_parameters", "telemetry"};
  return kNames[message.index()];
}

// --- writing -------------------------------------------------------------------

RecordWriter::RecordWriter(const std::string& path, RecordHeader header)
    : path_(path), out_(path, std::ios::binary | std::ios::trunc) {
  if (!out_) throw RecordError(path + ": cannot create the record file");
  proto::Header h;
  h.set_magic(kMagic);
  h.set_schema_version(header.schema_version);
  h.set_scenario(header.scenario);
  h.set_created_ns(header.created_ns != 0 ? header.created_ns
                                          : std::chrono::duration_cast<std::chrono::nanoseconds>(
                                                std::chrono::system_clock::now().time_since_epoch())
                                                .count());
  h.set_writer(header.writer);
  // The header is framed and checked like every record: a flipped byte in the
  // scenario name is as wrong as one in a state.
  proto::Frame frame;
  frame.set_record(h.SerializeAsString());
  frame.set_crc32(crc32_of(frame.record()));
  if (!google::protobuf::util::SerializeDelimitedToOstream(frame, &out_))
    throw RecordError(path + ": cannot write the header");
}

RecordWriter::~RecordWriter() { out_.flush(); }

void RecordWriter::write(const RecordEntry& entry) {
  if (const std::string why = validate_message(entry.message); !why.empty())
    throw RecordError(path_ + ": refusing to record an invalid " + kind_name(entry.message) + ": " +
                      why);
  proto::Record record;
  record.set_receive_ns(entry.receive_ns);
  record.set_topic(entry.topic);
  to_proto(entry.message, record);
  proto::Frame frame;
  frame.set_record(record.SerializeAsString());
  frame.set_crc32(crc32_of(frame.record()));
  if (!google::protobuf::util::SerializeDelimitedToOstream(frame, &out_))
    throw RecordError(path_ + ": write error after " + std::to_string(count_) + " records");
  ++count_;
}

void RecordWriter::flush() {
  out_.flush();
  if (!out_)
    throw RecordError(path_ + ": write error after " + std::to_string(count_) + " records");
}

// --- reading -------------------------------------------------------------------

struct RecordReader::Stream {
  explicit Stream(std::unique_ptr<std::istream> bytes) : in(std::move(bytes)), raw(in.get()) {}
  std::unique_ptr<std::istream> in;
  google::protobuf::io::IstreamInputStream raw;
};

RecordReader::~RecordReader() = default;

namespace {

std::unique_ptr<std::istream> open_record_file(const std::string& path) {
  auto file = std::make_unique<std::ifstream>(path, std::ios::binary);
  if (!*file) throw RecordError(path + ": cannot open the record file");
  return file;
}

std::uint64_t record_file_size(const std::string& path) {
  std::error_code ec;
  const std::uint64_t size = std::filesystem::file_size(path, ec);
  if (ec) throw RecordError(path + ": cannot open the record file");
  return size;
}

}  // namespace

RecordReader::RecordReader(const std::string& path)
    : RecordReader(path, open_record_file(path), record_file_size(path)) {}

RecordReader RecordReader::from_bytes(std::string bytes, std::string name) {
  const std::uint64_t size = bytes.size();
  return RecordReader(std::move(name),
                      std::make_unique<std::istringstream>(std::move(bytes), std::ios::binary),
                      size);
}

RecordReader::RecordReader(std::string name, std::unique_ptr<std::istream> in, std::uint64_t size)
    : path_(std::move(name)), stream_(std::make_unique<Stream>(std::move(in))), file_size_(size) {
  const std::string& path = path_;
  std::string bytes;
  proto::Frame frame;
  proto::Header h;
  const bool parsed = read_frame(stream_->raw, file_size_, bytes).empty() &&
                      frame.ParseFromString(bytes) && crc32_of(frame.record()) == frame.crc32() &&
                      h.ParseFromString(frame.record());
  if (!parsed || h.magic() != kMagic)
    throw RecordError(path +
                      ": not a gpgstack record file, or its header is corrupted (at byte 0)");
  if (h.schema_version() != kSchemaVersion)
    throw RecordError(path + ": written with record schema version " +
                      std::to_string(h.schema_version()) + "; this build reads version " +
                      std::to_string(kSchemaVersion));
  header_ = {h.schema_version(), h.scenario(), h.created_ns(), h.writer()};
  offset_ = static_cast<std::uint64_t>(stream_->raw.ByteCount());
}

std::optional<RecordEntry> RecordReader::fail(std::string reason) {
  ReadError e;
  e.offset = offset_;
  e.record = index_;
  e.reason = std::move(reason);
  e.message = path_ + ": byte " + std::to_string(e.offset) + ": record " +
              std::to_string(e.record) + ": " + e.reason + " (the " + std::to_string(e.record) +
              " records before it are intact)";
  error_ = std::move(e);
  return std::nullopt;
}

std::optional<RecordEntry> RecordReader::next() {
  if (error_ || offset_ >= file_size_) return std::nullopt;
  std::string bytes;
  if (std::string why = read_frame(stream_->raw, file_size_ - offset_, bytes); !why.empty())
    return fail(std::move(why));
  proto::Frame frame;
  if (!frame.ParseFromString(bytes)) return fail("corrupted: the frame does not parse");
  if (crc32_of(frame.record()) != frame.crc32())
    return fail("corrupted: checksum mismatch (the record's bytes changed after it was written)");
  proto::Record record;
  if (!record.ParseFromString(frame.record())) return fail("corrupted: the record does not parse");
  RecordEntry entry;
  entry.receive_ns = record.receive_ns();
  entry.topic = record.topic();
  if (std::string why = from_proto(record, entry.message); !why.empty()) return fail(why);
  if (const std::string why = validate_message(entry.message); !why.empty())
    return fail(std::string("invalid ") + kind_name(entry.message) + ": " + why);
  offset_ = static_cast<std::uint64_t>(stream_->raw.ByteCount());
  ++index_;
  return entry;
}

}  // namespace gpgstack::records
