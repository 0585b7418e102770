#pragma once
// Domain messages (libs/messages) <-> their record-file Protobuf types, field by
// field, the same fields as the IDL conversions of libs/transport.
#include "gpgstack/records/record_file.hpp"

#include "gpgstack_record.pb.h"

#include <string>

namespace gpgstack::records {

void to_proto(const Message& message, proto::Record& out);
/// The domain message of a record. Empty on success, else why the record holds
/// none: an unset oneof (a kind this build does not know), or fields of the wrong
/// shape. The caller validates the message it gets (messages::validate).
std::string from_proto(const proto::Record& record, Message& out);

}  // namespace gpgstack::records
