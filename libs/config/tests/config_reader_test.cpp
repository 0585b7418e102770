#include "gpgstack/config/node.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

namespace gpgstack::config {
namespace {

// The message of the ConfigError that `f` throws ("" if it throws none).
template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

Node root(const std::string& yaml) { return Document::parse(yaml, "test.yaml").root(); }

TEST(ConfigMap, UnknownKeyIsReportedWithItsLineAndTheExpectedKeys) {
  const std::string err = error_of([] {
    Map m = root("horizon: 30\nhorzion: 31\n").map();
    m.required("horizon");
    m.optional("steps");
    m.finish();
  });
  EXPECT_EQ(err, "test.yaml:2: horzion: unknown key (expected horizon, steps)");
}

TEST(ConfigMap, NestedKeysAreDotted) {
  const std::string err = error_of([] {
    Map top = root("solver:\n  inner:\n    lbfgs_memroy: 5\n").map();
    Map solver = top.required("solver").map();
    Map inner = solver.required("inner").map();
    inner.optional("lbfgs_memory");
    inner.finish();
  });
  EXPECT_EQ(err, "test.yaml:3: solver.inner.lbfgs_memroy: unknown key (expected lbfgs_memory)");
}

TEST(ConfigMap, DuplicateKeyIsRefused) {
  EXPECT_EQ(error_of([] { root("a: 1\nb: 2\na: 3\n").map(); }),
            "test.yaml:3: a: given twice (first at line 1)");
  // Among many keys too (their check was quadratic: a 1 MB file of distinct keys
  // took 40 s to refuse).
  std::string many;
  for (int i = 0; i < 20000; ++i) many.append("k").append(std::to_string(i)).append(": 1\n");
  EXPECT_EQ(error_of([&] { root(many + "k19998: 2\n").map(); }),
            "test.yaml:20001: k19998: given twice (first at line 19999)");
}

TEST(ConfigMap, MissingKeyNamesThePath) {
  EXPECT_EQ(error_of([] {
              Map m = root("road:\n  lower_edge: 1\n").map();
              m.required("road").map().required("upper_edge");
            }),
            "test.yaml:2: road.upper_edge: missing");
}

TEST(ConfigMap, AMisspeltRequiredKeyIsPointedAt) {
  EXPECT_EQ(
      error_of([] {
        Map m = root("steps: 5\nhorzion: 30\n").map();
        m.required("steps");
        m.required("horizon");
      }),
      "test.yaml:2: horizon: missing ('horzion' on this line looks like a misspelling of it)");
}

TEST(ConfigMap, NullCountsAsAbsent) {
  Map m = root("a: ~\nb: 1\n").map();
  EXPECT_FALSE(m.optional("a").has_value());
  EXPECT_TRUE(m.optional("b").has_value());
  m.finish();
}

TEST(ConfigMap, EntriesMarkEveryKeyRead) {
  Map m = root("lane: 0.05\nsteering: 0.5\n").map();
  const auto entries = m.entries();
  ASSERT_EQ(entries.size(), 2u);
  EXPECT_EQ(entries[1].first, "steering");
  EXPECT_EQ(entries[1].second.key(), "steering");
  m.finish();
}

TEST(ConfigMap, NotAMapping) {
  EXPECT_EQ(error_of([] { root("- 1\n- 2\n").map(); }),
            "test.yaml:1: (top level): expected a mapping of keys to values");
}

TEST(ConfigInteger, IntegersAreNeverTruncatedOrWrapped) {
  auto read = [](const std::string& v) {
    return error_of([&] { root("n: " + v + "\n").map().required("n").int_in(0, 1000000); });
  };
  EXPECT_EQ(read("2.5"), "test.yaml:1: n: 2.5 is not an integer");
  EXPECT_EQ(read("1e12"), "test.yaml:1: n: 1e12 is out of range [0, 1000000]");
  EXPECT_EQ(read("99999999999999999999999"),
            "test.yaml:1: n: 99999999999999999999999 is out of range [0, 1000000]");
  EXPECT_EQ(read("-1"), "test.yaml:1: n: -1 is out of range [0, 1000000]");
  EXPECT_EQ(read("ten"), "test.yaml:1: n: expected an integer, got 'ten'");
  EXPECT_EQ(read("\"5\""), "test.yaml:1: n: expected an integer");
  EXPECT_EQ(read(".nan"), "test.yaml:1: n: expected an integer, got '.nan'");
  EXPECT_EQ(root("n: 1e3").map().required("n").int_in(0, 5000), 1000);
  EXPECT_EQ(root("n: +42").map().required("n").int_in(0, 50), 42);
}

TEST(ConfigNumber, NumbersAreFiniteAndInRange) {
  auto read = [](const std::string& v) {
    return error_of([&] { root("x: " + v + "\n").map().required("x").number_in(0, 10); });
  };
  EXPECT_EQ(read("nan"), "test.yaml:1: x: must be finite");
  EXPECT_EQ(read(".inf"), "test.yaml:1: x: expected a number, got '.inf'");
  EXPECT_EQ(read("1e999"), "test.yaml:1: x: expected a number, got '1e999'");
  EXPECT_EQ(read("11"), "test.yaml:1: x: 11 is out of range [0, 10]");
  EXPECT_EQ(read("'3'"), "test.yaml:1: x: expected a number, got the string \"3\"");
  EXPECT_EQ(read("3 m"), "test.yaml:1: x: expected a number, got '3 m'");
  EXPECT_EQ(read("[1, 2]"), "test.yaml:1: x: expected a number");
  EXPECT_DOUBLE_EQ(root("x: 1.5e-1").map().required("x").number_in(0, 1), 0.15);
}

TEST(ConfigBoolean, OnlyTrueOrFalse) {
  EXPECT_TRUE(root("b: true").map().required("b").boolean());
  EXPECT_FALSE(root("b: False").map().required("b").boolean());
  EXPECT_EQ(error_of([] { root("b: yes").map().required("b").boolean(); }),
            "test.yaml:1: b: expected true or false");
  EXPECT_EQ(error_of([] { root("b: 1").map().required("b").boolean(); }),
            "test.yaml:1: b: expected true or false");
}

enum class Fruit { Apple, Pear };
constexpr names::NameTable kFruitNames{std::pair{Fruit::Apple, std::string_view("apple")},
                                       std::pair{Fruit::Pear, std::string_view("pear")}};

TEST(ConfigChoice, NamesComeFromTheTable) {
  EXPECT_EQ(root("f: pear").map().required("f").choice(kFruitNames), Fruit::Pear);
  EXPECT_EQ(error_of([] { root("f: plum").map().required("f").choice(kFruitNames); }),
            "test.yaml:1: f: 'plum' is not one of apple or pear");
}

TEST(ConfigSequence, ItemsAreIndexedAndCounted) {
  const std::string err =
      error_of([] { root("xs:\n  - 1\n  - oops\n").map().required("xs").numbers(2); });
  EXPECT_EQ(err, "test.yaml:3: xs[1]: expected a number, got 'oops'");
  EXPECT_EQ(error_of([] { root("xs: [1, 2, 3]").map().required("xs").numbers(4); }),
            "test.yaml:1: xs: expected a list of 4 entries, got 3");
  EXPECT_EQ(error_of([] { root("xs: []").map().required("xs").items(1, 8); }),
            "test.yaml:1: xs: expected a list of 1 to 8 entries, got 0");
}

TEST(ConfigDocument, SyntaxErrorsHaveTheirLine) {
  const std::string err = error_of([] { Document::parse("a: 1\nb: [1, 2\n", "bad.yaml"); });
  EXPECT_EQ(err.rfind("bad.yaml:", 0), 0u) << err;
  EXPECT_NE(err.find("(yaml): not valid YAML"), std::string::npos) << err;
}

TEST(ConfigDocument, DeepNestingIsAnErrorNotACrash) {
  const std::string deep(100000, '[');
  const std::string err = error_of([&] { Document::parse("a: " + deep, "deep.yaml"); });
  EXPECT_NE(err.find("deep.yaml:"), std::string::npos) << err;
}

TEST(ConfigDocument, EmptyAndBinaryDocumentsAreRefused) {
  EXPECT_EQ(error_of([] { Document::parse("# only a comment\n", "e.yaml").root(); }),
            "e.yaml:1: (top level): the document is empty");
  EXPECT_EQ(error_of([] { Document::parse(std::string("a: 1\0", 5), "bin.yaml"); }),
            "bin.yaml:0: (file): contains NUL bytes: not a text file");
}

TEST(ConfigFile, SizeLimitStopsEndlessFiles) {
  EXPECT_EQ(error_of([] { Document::load("/dev/zero", 4096); }),
            "/dev/zero:0: (file): longer than the limit of 4096 bytes for a config file");
  const std::string missing = error_of([] { Document::load("/nonexistent/x.yaml"); });
  EXPECT_EQ(missing.rfind("/nonexistent/x.yaml:0: (file): cannot open it", 0), 0u) << missing;
}

TEST(ConfigFile, ReadsAFileWithinTheLimit) {
  const auto path = std::filesystem::temp_directory_path() / "gpgstack_config_test.yaml";
  { std::ofstream(path) << "n: 3\n"; }
  Map m = Document::load(path.string()).root().map();
  EXPECT_EQ(m.required("n").int_in(0, 5), 3);
  m.finish();
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace gpgstack::config
