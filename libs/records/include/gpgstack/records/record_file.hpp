#pragma once
// Record files: what a run's processes said on their topics, for replay, analysis
// and reports. A file is a header (schema version, scenario, writer) and then one
// length-delimited, CRC-checked frame per message (proto/gpgstack_record.proto).
//
//   RecordWriter out("run.gpgrec", {.scenario = "merging", .writer = "telemetry"});
//   out.write({.receive_ns = t, .topic = "gpgstack/world_state", .message = world});
//
//   RecordReader in("run.gpgrec");          // throws RecordError: not a record
//   while (auto e = in.next()) use(*e);     // file, other schema version, ...
//   if (in.error()) report(*in.error());    // a cut or corrupted record: where, and
//                                           // everything before it was read
#include "gpgstack/messages/parameter_estimates.hpp"
#include "gpgstack/messages/plan.hpp"
#include "gpgstack/messages/telemetry.hpp"
#include "gpgstack/messages/vehicle_parameters.hpp"
#include "gpgstack/messages/world_state.hpp"

#include <cstdint>
#include <fstream>
#include <istream>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <variant>

namespace gpgstack::records {

/// The schema version this build writes and reads. Raised by every change of
/// proto/gpgstack_record.proto that an older reader would misread.
inline constexpr std::uint32_t kSchemaVersion = 1;

/// A file that cannot be read as a record file at all (cannot be opened, no valid
/// header, another schema version): the message names the file and why.
class RecordError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct RecordHeader {
  std::uint32_t schema_version = kSchemaVersion;
  std::string scenario;         ///< the scenario the run used
  std::int64_t created_ns = 0;  ///< set by the writer when 0: wall-clock time it opened the file
  std::string writer;           ///< the program that wrote it
};

using Message = std::variant<messages::WorldState, messages::Plan, messages::ParameterEstimates,
                             messages::VehicleParameters, messages::Telemetry>;

/// The record's kind, as `gpgstack-record` names it: world_state, plan,
/// parameter_estimates, vehicle_parameters or telemetry.
const char* kind_name(const Message& message);

struct RecordEntry {
  std::int64_t receive_ns = 0;  ///< when the recorder received it (its stamp clock)
  std::string topic;            ///< the topic it came on
  Message message;
};

/// Writes a record file. Messages are validated (messages::validate) before they
/// are written: a record file holds only what a reader would have accepted.
class RecordWriter {
 public:
  /// Creates (or truncates) `path` and writes the header; throws RecordError.
  RecordWriter(const std::string& path, RecordHeader header);
  ~RecordWriter();
  RecordWriter(const RecordWriter&) = delete;
  RecordWriter& operator=(const RecordWriter&) = delete;

  /// Appends one record; throws RecordError for an invalid message or a write error.
  void write(const RecordEntry& entry);
  /// Pushes what is buffered to the file (the telemetry service does this on stop).
  void flush();
  std::uint64_t records_written() const { return count_; }

 private:
  std::string path_;
  std::ofstream out_;
  std::uint64_t count_ = 0;
};

/// Where and why reading stopped before the end of the file.
struct ReadError {
  std::uint64_t offset = 0;  ///< byte offset of the first bad record
  std::uint64_t record = 0;  ///< its index (0-based): every record before it was read
  std::string reason;
  /// "<file>: byte <offset>: record <index>: <reason> (<index> records before it are intact)"
  std::string message;
};

/// Reads a record file front to back.
class RecordReader {
 public:
  /// Opens `path` and reads its header; throws RecordError if it is no record file
  /// of this schema version.
  explicit RecordReader(const std::string& path);
  /// The same over a file's bytes held in memory (received whole, or a fuzzer's
  /// input); `name` stands for the file in errors.
  static RecordReader from_bytes(std::string bytes, std::string name);
  ~RecordReader();
  RecordReader(const RecordReader&) = delete;
  RecordReader& operator=(const RecordReader&) = delete;

  const RecordHeader& header() const { return header_; }
  /// The next record; nothing at the end of the file or at the first bad record
  /// (then error() says where and why, and reading stops there).
  std::optional<RecordEntry> next();
  const std::optional<ReadError>& error() const { return error_; }
  /// Bytes of the file read so far (header and complete records).
  std::uint64_t offset() const { return offset_; }

 private:
  struct Stream;
  RecordReader(std::string name, std::unique_ptr<std::istream> in, std::uint64_t size);
  std::optional<RecordEntry> fail(std::string reason);

  std::string path_;
  std::unique_ptr<Stream> stream_;
  RecordHeader header_;
  std::uint64_t offset_ = 0, file_size_ = 0, index_ = 0;
  std::optional<ReadError> error_;
};

}  // namespace gpgstack::records
