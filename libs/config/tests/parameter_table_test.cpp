// One declaration per parameter: the file and the command line read a value by
// the same rules (range, integer, boolean, choice), errors name the key or the
// option, and the table prints what users read (README's table, the file's text).
#include "gpgstack/config/parameter_table.hpp"

#include <gtest/gtest.h>

#include <chrono>

namespace gpgstack::config {
namespace {

enum class Mode { Fast, Exact };
inline constexpr names::NameTable kModeNames{std::pair{Mode::Fast, std::string_view("fast")},
                                             std::pair{Mode::Exact, std::string_view("exact")}};

struct Settings {
  int count = 3;
  std::size_t samples = 100;
  std::chrono::milliseconds deadline{200};
  double rate = 1.5;
  bool on = false;
  std::string path = "a/b.yaml";
  Mode mode = Mode::Fast;
};

const ParameterTable<Settings>& table() {
  static const ParameterTable<Settings> t =
      ParameterTable<Settings>()
          .integer("count", &Settings::count, -1, 10, "how many")
          .integer("max_samples", &Settings::samples, 10, 1000000, "kept samples")
          .milliseconds("deadline_ms", &Settings::deadline, 10, 10000, "the deadline")
          .number("rate", &Settings::rate, 0.01, 100.0, "replay speed")
          .boolean("on", &Settings::on, "switch")
          .text("path", &Settings::path, "a file")
          .choice("mode", &Settings::mode, kModeNames, "which mode");
  return t;
}

Settings from_file(const std::string& text) {
  const Document doc = Document::parse(text, "s.yaml");
  Map m = doc.root().map();
  Settings s;
  table().read(m, s);
  m.finish();
  return s;
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(ParameterTable, TheFileIsReadThroughTheDeclarations) {
  const Settings s = from_file(
      "count: -1\nmax_samples: 1e3\ndeadline_ms: 150\nrate: 2\non: true\npath: \"x: y\"\nmode: "
      "exact\n");
  EXPECT_EQ(s.count, -1);
  EXPECT_EQ(s.samples, 1000u);
  EXPECT_EQ(s.deadline, std::chrono::milliseconds(150));
  EXPECT_EQ(s.rate, 2.0);
  EXPECT_TRUE(s.on);
  EXPECT_EQ(s.mode, Mode::Exact);
  EXPECT_EQ(from_file("on: false\n").count, 3);  // absent keys keep their defaults
  EXPECT_NE(error_of([] {
              from_file("deadline_ms: 5\n");
            }).find("s.yaml:1: deadline_ms: 5 is out of range [10, 10000]"),
            std::string::npos);
  EXPECT_NE(error_of([] { from_file("dedline_ms: 50\n"); }).find("unknown key"), std::string::npos);
}

TEST(ParameterTable, TheCommandLineTakesWhatTheFileTakesAndNamesTheOption) {
  const ParameterTable<Settings>& t = table();
  Settings s;
  t.read_text(*t.find("deadline_ms"), "1e3", s, "--deadline-ms");
  EXPECT_EQ(s.deadline, std::chrono::milliseconds(1000));
  t.read_text(*t.find("path"), "dir: with colon/f.yaml", s, "--path");
  EXPECT_EQ(s.path, "dir: with colon/f.yaml");  // text is taken as given
  t.read_text(*t.find("path"), "", s, "--path");
  EXPECT_EQ(s.path, "");
  t.read_text(*t.find("mode"), "exact", s, "--mode");
  EXPECT_EQ(s.mode, Mode::Exact);
  EXPECT_EQ(error_of([&] { t.read_text(*t.find("deadline_ms"), "5", s, "--deadline-ms"); }),
            "--deadline-ms 5: 5 is out of range [10, 10000]");
  EXPECT_EQ(error_of([&] { t.read_text(*t.find("count"), "2.5", s, "--count"); }),
            "--count 2.5: 2.5 is not an integer");
  EXPECT_EQ(error_of([&] { t.read_text(*t.find("on"), "yes", s, "--on"); }),
            "--on yes: expected true or false");
  EXPECT_NE(error_of([&] {
              t.read_text(*t.find("mode"), "slow", s, "--mode");
            }).find("--mode slow: 'slow' is not one of"),
            std::string::npos);
  EXPECT_EQ(error_of([&] { t.read_text(*t.find("rate"), "", s, "--rate"); }),
            "--rate : a value is needed");
  EXPECT_EQ(error_of([&] { t.read_text(*t.find("rate"), "nan", s, "--rate"); }),
            "--rate nan: must be finite");
}

TEST(ParameterTable, ItPrintsWhatUsersRead) {
  const ParameterTable<Settings>& t = table();
  EXPECT_EQ(t.find("deadline_ms")->option(), "--deadline-ms");
  EXPECT_EQ(t.find("nope"), nullptr);
  const std::string md = t.markdown(Settings{});
  EXPECT_NE(md.find("| `deadline_ms` | `--deadline-ms` | ms 10 … 10000 | `200` | the deadline |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| `rate` | `--rate` | number 0.01 … 100 | `1.5` | replay speed |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| `path` | `--path` | text | `\"a/b.yaml\"` | a file |"), std::string::npos);
  EXPECT_NE(md.find("| `mode` | `--mode` | fast or exact | `fast` | which mode |"),
            std::string::npos)
      << md;
  // The value text reads back as the value: a file made of them is the defaults.
  std::string file;
  for (const Parameter<Settings>& p : t.parameters()) file += p.key + ": " + p.value({}) + "\n";
  const Settings back = from_file(file);
  EXPECT_EQ(back.samples, 100u);
  EXPECT_EQ(back.path, "a/b.yaml");
  EXPECT_EQ(back.rate, 1.5);
}

}  // namespace
}  // namespace gpgstack::config
