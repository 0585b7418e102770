#include "gpgstack/records/record_text.hpp"

#include "proto_conversions.hpp"

#include <google/protobuf/util/json_util.h>

#include <cstdio>
#include <variant>

namespace gpgstack::records {

std::string world_state_csv_header() {
  return "cycle,stamp_ns,vehicle_id,role,px,py,heading,speed,last_input_0,last_input_1";
}

std::string world_state_csv_rows(const messages::WorldState& w) {
  std::string out;
  char line[512];
  for (const messages::VehicleState& v : w.vehicles) {
    std::snprintf(line, sizeof line, "%llu,%lld,%d,%s,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n",
                  static_cast<unsigned long long>(w.cycle), static_cast<long long>(w.stamp_ns),
                  v.id, to_string(v.role), v.px, v.py, v.heading, v.speed, v.last_input[0],
                  v.last_input[1]);
    out += line;
  }
  return out;
}

std::string timeline_csv_header() {
  return "receive_ns,kind,source,sequence,status,stamp_ns,world_stamp_ns";
}

namespace {
struct TimelineFields {
  std::string source;
  std::uint64_t sequence = 0;
  std::string status = "-";
  std::int64_t stamp_ns = 0, world_stamp_ns = 0;
};
TimelineFields timeline_fields(const messages::WorldState& m) {
  return {.source = "perception", .sequence = m.cycle, .stamp_ns = m.stamp_ns};
}
TimelineFields timeline_fields(const messages::Plan& m) {
  return {.source = std::to_string(m.vehicle_id),
          .sequence = m.cycle,
          .status = to_string(m.status),
          .stamp_ns = m.stamp_ns,
          .world_stamp_ns = m.world_stamp_ns};
}
TimelineFields timeline_fields(const messages::ParameterEstimates& m) {
  return {.source = std::to_string(m.estimator_id),
          .sequence = m.cycle,
          .stamp_ns = m.stamp_ns,
          .world_stamp_ns = m.world_stamp_ns};
}
TimelineFields timeline_fields(const messages::VehicleParameters& m) {
  return {.source = std::to_string(m.vehicle_id), .sequence = m.version, .stamp_ns = m.stamp_ns};
}
TimelineFields timeline_fields(const messages::Telemetry& m) {
  return {.source = m.service, .sequence = m.sequence_number, .stamp_ns = m.stamp_ns};
}
}  // namespace

std::string timeline_csv_row(const RecordEntry& entry) {
  const TimelineFields f =
      std::visit([](const auto& m) { return timeline_fields(m); }, entry.message);
  return std::to_string(entry.receive_ns) + "," + kind_name(entry.message) + "," + f.source + "," +
         std::to_string(f.sequence) + "," + f.status + "," + std::to_string(f.stamp_ns) + "," +
         std::to_string(f.world_stamp_ns) + "\n";
}

std::string figures_csv_header() { return "receive_ns,service,sequence,name,value"; }

std::string figures_csv_rows(const RecordEntry& entry) {
  const auto* t = std::get_if<messages::Telemetry>(&entry.message);
  if (t == nullptr) return {};
  std::string out;
  char value[32];
  const std::string prefix = std::to_string(entry.receive_ns) + "," + t->service + "," +
                             std::to_string(t->sequence_number) + ",";
  for (const messages::Figure& f : t->figures) {
    std::snprintf(value, sizeof value, "%.17g", f.value);
    out += prefix + f.name + "," + value + "\n";
  }
  return out;
}

std::string to_json(const RecordEntry& entry) {
  proto::Record record;
  record.set_receive_ns(entry.receive_ns);
  record.set_topic(entry.topic);
  to_proto(entry.message, record);
  google::protobuf::util::JsonPrintOptions options;
  options.preserve_proto_field_names = true;
  std::string json;
  if (!google::protobuf::util::MessageToJsonString(record, &json, options).ok())
    throw RecordError("cannot print a " + std::string(kind_name(entry.message)) + " as JSON");
  return json;
}

}  // namespace gpgstack::records
