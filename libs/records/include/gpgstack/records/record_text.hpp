#pragma once
// Text forms of records, for gpgstack-record and for people's own tools: world
// states as CSV (one row per vehicle per cycle) and any record as one JSON object
// (the Protobuf JSON mapping of proto/gpgstack_record.proto, field names as there).
#include "gpgstack/records/record_file.hpp"

#include <string>

namespace gpgstack::records {

/// "cycle,stamp_ns,vehicle_id,role,px,py,heading,speed,last_input_0,last_input_1"
std::string world_state_csv_header();
/// One line per vehicle, newline-terminated; numbers with 17 significant digits.
std::string world_state_csv_rows(const messages::WorldState& world);
/// The record as one line of JSON (no newline).
std::string to_json(const RecordEntry& entry);

}  // namespace gpgstack::records
