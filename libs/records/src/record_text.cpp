#include "gpgstack/records/record_text.hpp"

#include "proto_conversions.hpp"

#include <google/protobuf/util/json_util.h>

#include <cstdio>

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
