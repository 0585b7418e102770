#pragma once
// An endpoint's delivery counters as telemetry figures, named by topic, so that a
// soak (gpgstack-soak-report) can say what each reliable topic delivered:
//
//   written/<topic>        writer: samples handed to DDS
//   refused/<topic>        writer: samples refused before DDS (invalid)
//   received/<topic>       reader: samples delivered to the service
//   rejected/<topic>       reader: samples dropped at the edge (conversion, validation)
//   samples_lost/<topic>   reader: samples DDS reports lost
//   overflowed/<topic>     reader: queued samples dropped because the service fell behind
//   foreign/<topic>        reader: valid samples of a writer the reader does not accept
//                          (transport::WriterTrust: a second source, a forger)
#include "gpgstack/service/telemetry_figures.hpp"
#include "gpgstack/transport/events.hpp"

#include <string>

namespace gpgstack::service {

void set_writer_figures(TelemetryFigures& figures, const std::string& topic,
                        const transport::EndpointStatus& status);
void set_reader_figures(TelemetryFigures& figures, const std::string& topic,
                        const transport::EndpointStatus& status);

/// For a transport::Publisher<T> or Subscriber<T>.
template <class Writer>
void report_writer(TelemetryFigures& figures, const Writer& writer) {
  set_writer_figures(figures, writer.topic(), writer.status());
}
template <class Reader>
void report_reader(TelemetryFigures& figures, const Reader& reader) {
  set_reader_figures(figures, reader.topic(), reader.status());
}

}  // namespace gpgstack::service
