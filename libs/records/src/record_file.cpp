#include "gpgstack/records/record_file.hpp"

#include "gpgstack/messages/validation.hpp"
#include "proto_conversions.hpp"

#include <google/protobuf/io/coded_stream.h>
#include <google/protobuf/io/zero_copy_stream_impl.h>
#include <google/protobuf/util/delimited_message_util.h>
#include <zlib.h>

#include <chrono>
#include <filesystem>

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
  explicit Stream(const std::string& path) : file(path, std::ios::binary), raw(&file) {}
  std::ifstream file;
  google::protobuf::io::IstreamInputStream raw;
};

RecordReader::~RecordReader() = default;

RecordReader::RecordReader(const std::string& path) : path_(path) {
  std::error_code ec;
  file_size_ = std::filesystem::file_size(path, ec);
  stream_ = std::make_unique<Stream>(path);
  if (ec || !stream_->file) throw RecordError(path + ": cannot open the record file");
  proto::Frame frame;
  proto::Header h;
  bool clean_eof = false;
  // Parsing a stranger's bytes as a Frame is safe: the delimited parser limits
  // itself to the length prefix, and a lying prefix runs into the end of the file.
  const bool parsed =
      google::protobuf::util::ParseDelimitedFromZeroCopyStream(&frame, &stream_->raw, &clean_eof) &&
      crc32_of(frame.record()) == frame.crc32() && h.ParseFromString(frame.record());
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
  // The frame by hand rather than ParseDelimitedFromZeroCopyStream, to tell a cut
  // file from a corrupted one and to refuse a lying length before allocating.
  std::string bytes;
  std::uint32_t length = 0;
  {
    google::protobuf::io::CodedInputStream in(&stream_->raw);
    if (!in.ReadVarint32(&length)) return fail("truncated: the file ends inside a length prefix");
    const std::uint64_t prefix = google::protobuf::io::CodedOutputStream::VarintSize32(length);
    const std::uint64_t left = file_size_ - offset_ - prefix;
    if (length > kMaxFrameBytes)
      return fail("corrupted: a record of " + std::to_string(length) + " bytes (at most " +
                  std::to_string(kMaxFrameBytes) + ")");
    if (length > left)
      return fail("truncated: the record needs " + std::to_string(length) +
                  " bytes, the file has " + std::to_string(left) + " left");
    if (!in.ReadString(&bytes, static_cast<int>(length))) return fail("read error");
  }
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
