// Fuzz target: record files (libs/records), read from memory by
// records::RecordReader::from_bytes, every record until the end or the first error,
// and each record turned into the text forms gpgstack-record prints.
//
// Any bytes either open or are refused with records::RecordError naming the file;
// nothing else may escape. What reads obeys the reader's promises: every record
// returned validates (messages::validate), the offset never passes the input's end
// and grows with every record, and reading stops at the first error, which says
// where (the offset and index it had reached) and names the file.
#include "gpgstack/messages/validation.hpp"
#include "gpgstack/records/record_file.hpp"
#include "gpgstack/records/record_text.hpp"

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <variant>

namespace {

using namespace gpgstack;

const std::string kName = "fuzz.gpgrec";

[[noreturn]] void broken(const std::string& what) {
  std::fprintf(stderr, "fuzz_record_reader: %s\n", what.c_str());
  std::abort();
}

// The text forms are gpgstack-record's output: they must take any record read.
void print(const records::RecordEntry& e) {
  std::size_t bytes = records::to_json(e).size() + records::timeline_csv_row(e).size();
  if (const auto* world = std::get_if<messages::WorldState>(&e.message))
    bytes += records::world_state_csv_rows(*world).size();
  if (bytes == 0) broken("a record printed as nothing");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string bytes(reinterpret_cast<const char*>(data), size);
  try {
    records::RecordReader in = records::RecordReader::from_bytes(std::move(bytes), kName);
    std::uint64_t offset = in.offset();
    std::uint64_t count = 0;
    if (offset > size) broken("the header ends past the input");
    while (const std::optional<records::RecordEntry> e = in.next()) {
      if (const std::string why =
              std::visit([](const auto& m) { return messages::validate(m); }, e->message);
          !why.empty())
        broken("the reader returned an invalid " + std::string(records::kind_name(e->message)) +
               ": " + why);
      if (in.offset() <= offset || in.offset() > size)
        broken("offset " + std::to_string(in.offset()) + " after a record that started at " +
               std::to_string(offset) + ", of " + std::to_string(size) + " bytes");
      offset = in.offset();
      ++count;
      print(*e);
    }
    if (const std::optional<records::ReadError>& error = in.error()) {
      if (error->offset != offset || error->record != count)
        broken("the error is at byte " + std::to_string(error->offset) + ", record " +
               std::to_string(error->record) + "; reading stopped at byte " +
               std::to_string(offset) + ", record " + std::to_string(count));
      if (error->message.rfind(kName + ": byte ", 0) != 0)
        broken("an error that does not name the file and byte: " + error->message);
      if (in.next()) broken("a record read after the first error");
    } else if (offset != size) {
      broken("reading ended without an error at byte " + std::to_string(offset) + " of " +
             std::to_string(size));
    }
  } catch (const records::RecordError& e) {
    if (std::string(e.what()).rfind(kName + ": ", 0) != 0)
      broken(std::string("an error that does not name the file: ") + e.what());
  }
  return 0;
}
