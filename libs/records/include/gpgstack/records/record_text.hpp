#pragma once
// Text forms of records, for gpgstack-record and for people's own tools: world
// states as CSV (one row per vehicle per cycle), a timeline of any records as CSV
// (one row each), telemetry's figures as CSV (one row per figure), and any record as one JSON object
// (the Protobuf JSON mapping of proto/gpgstack_record.proto, field names as there).
#include "gpgstack/records/record_file.hpp"

#include <string>

namespace gpgstack::records {

/// "cycle,stamp_ns,vehicle_id,role,px,py,heading,speed,last_input_0,last_input_1"
std::string world_state_csv_header();
/// One line per vehicle, newline-terminated; numbers with 17 significant digits.
std::string world_state_csv_rows(const messages::WorldState& world);
/// "receive_ns,kind,source,sequence,status,stamp_ns,world_stamp_ns": one row per
/// record of any kind, for following a run in time (fault tests, gaps, restarts).
/// source: the plan's or parameters' vehicle id, the estimator's id, the
/// telemetry's service, "perception" for a world state; sequence: the cycle (the
/// version of vehicle parameters, the sequence number of telemetry); status: the
/// plan's status, else "-"; world_stamp_ns: plans and estimates, else 0.
std::string timeline_csv_header();
/// One line, newline-terminated.
std::string timeline_csv_row(const RecordEntry& entry);
/// "receive_ns,service,sequence,name,value": one row per figure of a telemetry
/// message, for reading a service's counters at any time of a run (the fault and
/// bad-input tests take each service's last value of a figure).
std::string figures_csv_header();
/// One line per figure, newline-terminated (nothing for other kinds); values with
/// 17 significant digits.
std::string figures_csv_rows(const RecordEntry& entry);
/// The record as one line of JSON (no newline).
std::string to_json(const RecordEntry& entry);

}  // namespace gpgstack::records
