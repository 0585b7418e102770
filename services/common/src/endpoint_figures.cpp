#include "gpgstack/service/endpoint_figures.hpp"

namespace gpgstack::service {

void set_writer_figures(TelemetryFigures& figures, const std::string& topic,
                        const transport::EndpointStatus& status) {
  figures.set("written/" + topic, static_cast<double>(status.written));
  figures.set("refused/" + topic, static_cast<double>(status.refused));
}

void set_reader_figures(TelemetryFigures& figures, const std::string& topic,
                        const transport::EndpointStatus& status) {
  figures.set("received/" + topic, static_cast<double>(status.received));
  figures.set("rejected/" + topic, static_cast<double>(status.rejected));
  figures.set("samples_lost/" + topic, static_cast<double>(status.samples_lost));
  figures.set("overflowed/" + topic, static_cast<double>(status.overflowed));
  figures.set("foreign/" + topic, static_cast<double>(status.foreign));
}

}  // namespace gpgstack::service
