// gpgstack-record: looks into record files.
//   gpgstack-record info FILE                                   topics, counts, time span
//   gpgstack-record dump FILE --topic world_state --format csv  one row per vehicle per cycle
//   gpgstack-record dump FILE --topic plan --format json        one JSON object per line
//   gpgstack-record agreement FILE [--max-difference D]         do the planners solve one game?
// A cut or corrupted file: everything before the bad record is shown, then the
// error naming its byte offset, and the exit code is 1.
#include "gpgstack/records/plan_agreement.hpp"
#include "gpgstack/records/record_file.hpp"
#include "gpgstack/records/record_text.hpp"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <map>
#include <string>

using namespace gpgstack;
using namespace gpgstack::records;

namespace {

struct TopicSummary {
  std::string kind;
  std::uint64_t count = 0;
  std::int64_t first_ns = 0, last_ns = 0;
};

int finish(const RecordReader& in) {
  if (!in.error()) return 0;
  std::fprintf(stderr, "error: %s\n", in.error()->message.c_str());
  return 1;
}

int info(const std::string& path) {
  RecordReader in(path);
  const RecordHeader& h = in.header();
  std::printf("file:     %s\nschema:   %u\nscenario: %s\nwriter:   %s\ncreated:  %lld ns\n",
              path.c_str(), h.schema_version, h.scenario.c_str(), h.writer.c_str(),
              static_cast<long long>(h.created_ns));
  std::map<std::string, TopicSummary> topics;
  std::uint64_t total = 0;
  std::int64_t first = 0, last = 0;
  while (const std::optional<RecordEntry> e = in.next()) {
    TopicSummary& t = topics[e->topic];
    if (t.count++ == 0) {
      t.kind = kind_name(e->message);
      t.first_ns = e->receive_ns;
    }
    t.last_ns = e->receive_ns;
    if (total++ == 0) first = e->receive_ns;
    last = e->receive_ns;
  }
  std::printf("records:  %llu, %.3f s from the first to the last\n",
              static_cast<unsigned long long>(total), static_cast<double>(last - first) * 1e-9);
  std::printf("%-32s %-20s %8s %12s\n", "topic", "kind", "count", "span [s]");
  for (const auto& [topic, t] : topics)
    std::printf("%-32s %-20s %8llu %12.3f\n", topic.c_str(), t.kind.c_str(),
                static_cast<unsigned long long>(t.count),
                static_cast<double>(t.last_ns - t.first_ns) * 1e-9);
  return finish(in);
}

int dump(const std::string& path, const std::string& topic, const std::string& format) {
  RecordReader in(path);
  if (format == "csv") {
    if (topic != "world_state") {
      std::fprintf(stderr, "error: --format csv is defined for --topic world_state; use json\n");
      return 2;
    }
    std::printf("%s\n", world_state_csv_header().c_str());
  }
  if (format == "timeline") std::printf("%s\n", timeline_csv_header().c_str());
  if (format == "figures") std::printf("%s\n", figures_csv_header().c_str());
  while (const std::optional<RecordEntry> e = in.next()) {
    if (!topic.empty() && topic != kind_name(e->message) && topic != e->topic) continue;
    if (format == "csv")
      std::fputs(world_state_csv_rows(std::get<messages::WorldState>(e->message)).c_str(), stdout);
    else if (format == "timeline")
      std::fputs(timeline_csv_row(*e).c_str(), stdout);
    else if (format == "figures")
      std::fputs(figures_csv_rows(*e).c_str(), stdout);
    else
      std::printf("%s\n", to_json(*e).c_str());
  }
  return finish(in);
}

}  // namespace

// Every planner pair's agreement on every vehicle; exit 1 when a difference
// exceeds `limit` (a negative limit: report only) or no cycle was compared.
int agreement(const std::string& path, double limit) {
  RecordReader in(path);
  std::vector<messages::Plan> plans;
  while (std::optional<RecordEntry> e = in.next())
    if (auto* p = std::get_if<messages::Plan>(&e->message)) plans.push_back(std::move(*p));
  const PlanAgreement a = plan_agreement(plans);
  std::printf("%-8s %-8s %-8s %8s %16s %8s\n", "planner", "planner", "vehicle", "cycles",
              "max |diff|", "at cycle");
  bool ok = !a.entries.empty();
  for (const PlanAgreement::Entry& e : a.entries) {
    std::printf("%-8d %-8d %-8d %8llu %16.3e %8llu\n", e.planner_a, e.planner_b, e.vehicle,
                static_cast<unsigned long long>(e.cycles), e.max_difference,
                static_cast<unsigned long long>(e.worst_cycle));
    if (limit >= 0 && e.max_difference > limit) ok = false;
  }
  if (a.entries.empty()) std::printf("no cycle was answered by two planners with solved plans\n");
  if (const int code = finish(in); code != 0) return code;
  return ok || limit < 0 ? 0 : 1;
}

int main(int argc, char** argv) {
  CLI::App app{"gpgstack-record: summary and contents of gpgstack record files"};
  app.require_subcommand(1);
  std::string path, topic, format = "json";
  CLI::App* info_cmd = app.add_subcommand("info", "header, topics, counts and time span");
  info_cmd->add_option("file", path, "record file")->required();
  CLI::App* dump_cmd = app.add_subcommand("dump", "the records, as CSV or JSON lines");
  dump_cmd->add_option("file", path, "record file")->required();
  dump_cmd->add_option("--topic", topic,
                       "a kind (world_state, plan, parameter_estimates, vehicle_parameters, "
                       "telemetry) or a topic name; default: all");
  dump_cmd
      ->add_option("--format", format,
                   "json; csv (world_state only: one row per vehicle); timeline (any kind: "
                   "receive_ns,kind,source,sequence,status,stamp_ns,world_stamp_ns); figures "
                   "(telemetry: receive_ns,service,sequence,name,value per figure)")
      ->check(CLI::IsMember({"csv", "json", "timeline", "figures"}));
  double max_difference = -1.0;
  CLI::App* agree_cmd = app.add_subcommand(
      "agreement", "per pair of planners and vehicle: the largest difference of their predictions");
  agree_cmd->add_option("file", path, "record file")->required();
  agree_cmd->add_option("--max-difference", max_difference,
                        "exit 1 when a difference is larger (default: report only)");
  CLI11_PARSE(app, argc, argv);
  try {
    if (agree_cmd->parsed()) return agreement(path, max_difference);
    return info_cmd->parsed() ? info(path) : dump(path, topic, format);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  }
}
