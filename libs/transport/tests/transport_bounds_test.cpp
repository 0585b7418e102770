// The bounds on the wire, without DDS traffic: every sequence and string of the
// IDL is bounded (by the constants idl_bounds_check.cpp ties to limits.hpp), every
// type's largest sample fits the vendors' sample-size limit, and the Fast DDS
// bounds walk (check_cdr) accepts what the generated serializer writes, up to the
// bounds, and names the field of a length beyond one; and the largest valid message
// of each type passes both vendors' size limits on all four vendor pairs.
#include "fastdds/fastdds_bounded_type.hpp"
#include "fastdds/fastdds_conversions.hpp"
#include "transport_test_support.hpp"
#include "wire_limits.hpp"

#include "gpgstack/messages/limits.hpp"
#include "gpgstack/messages/sample_messages.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <regex>
#include <sstream>
#include <thread>

using namespace gpgstack;
using namespace gpgstack::transport;
using namespace gpgstack::transport::testing;
namespace l = messages::limits;

namespace {

std::string read_file(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string without_comments(const std::string& idl) {
  return std::regex_replace(idl, std::regex("//[^\n]*"), "");
}

TEST(IdlBounds, EverySequenceAndStringIsBounded) {
  int files = 0, bounded = 0;
  for (const auto& entry : std::filesystem::directory_iterator(GPGSTACK_IDL_DIR)) {
    if (entry.path().extension() != ".idl") continue;
    ++files;
    const std::string idl = without_comments(read_file(entry.path()));
    std::smatch m;
    const std::regex unbounded_seq(R"(sequence\s*<\s*[\w:]+\s*>)");
    EXPECT_FALSE(std::regex_search(idl, m, unbounded_seq))
        << entry.path().filename() << ": unbounded " << m.str();
    const std::regex unbounded_string(R"(\b(w?string)\b(?!\s*<))");
    EXPECT_FALSE(std::regex_search(idl, m, unbounded_string))
        << entry.path().filename() << ": unbounded " << m.str();
    const std::regex bound(R"((sequence\s*<\s*[\w:]+\s*,\s*[A-Z_]+\s*>)|(string\s*<\s*\d+\s*>))");
    bounded += static_cast<int>(
        std::distance(std::sregex_iterator(idl.begin(), idl.end(), bound), std::sregex_iterator()));
    // A sequence bound must be an IDL constant (checked against limits.hpp at build time).
    EXPECT_FALSE(std::regex_search(idl, m, std::regex(R"(sequence\s*<\s*[\w:]+\s*,\s*\d+\s*>)")))
        << entry.path().filename() << ": literal bound " << m.str() << " (use a constant)";
  }
  EXPECT_EQ(files, 5);
  EXPECT_EQ(bounded, 11);  // the 9 sequences and 2 strings of the five messages
}

template <class T>
std::uint32_t max_size() {
  return fastdds::BoundedPubSubType<T>().max_serialized_size();
}

TEST(IdlBounds, LargestSamplesFitTheSampleSizeLimit) {
  const std::pair<const char*, std::uint32_t> sizes[] = {
      {"WorldState", max_size<messages::WorldState>()},
      {"Plan", max_size<messages::Plan>()},
      {"ParameterEstimates", max_size<messages::ParameterEstimates>()},
      {"VehicleParameters", max_size<messages::VehicleParameters>()},
      {"Telemetry", max_size<messages::Telemetry>()}};
  std::uint32_t largest = 0;
  for (const auto& [name, size] : sizes) {
    std::cout << "  largest " << name << ": " << size << " bytes\n";
    largest = std::max(largest, size);
    EXPECT_LE(size, kMaxSampleSize) << name;
  }
  EXPECT_EQ(largest, max_size<messages::Plan>());
  EXPECT_GE(kMaxSampleSize, largest + largest / 10) << "less than 10 % margin";
  EXPECT_LT(largest, 65500u) << "a Plan must fit in one Fast DDS datagram";
}

/// The generated serializer's bytes of a domain message.
template <class T>
std::vector<unsigned char> serialized(const T& m) {
  typename fastdds::FastBinding<T>::Sample sample;
  fastdds::to_fast(m, sample);
  typename fastdds::FastBinding<T>::PubSubType type;
  // Room beyond the maximum: the generated serializer writes past the bounds.
  eprosima::fastrtps::rtps::SerializedPayload_t payload(2 * type.m_typeSize + 4096);
  EXPECT_TRUE(type.serialize(&sample, &payload));
  return {payload.data, payload.data + payload.length};
}

template <class T>
std::string check(const std::vector<unsigned char>& b) {
  return fastdds::check_cdr<T>(b.data(), static_cast<std::uint32_t>(b.size()));
}

messages::Plan largest_plan() {
  messages::Plan p = messages::samples::plan(1, l::kMaxHorizon);
  while (p.predictions.size() < l::kMaxPlayers) {
    p.predictions.push_back(p.predictions[0]);
    p.predictions.back().vehicle_id = 200 + static_cast<int>(p.predictions.size());
  }
  return p;
}

TEST(FastDdsBoundsWalk, AcceptsWhatTheGeneratedSerializerWritesUpToTheBounds) {
  EXPECT_EQ(check<messages::WorldState>(serialized(messages::samples::world_state())), "");
  EXPECT_EQ(check<messages::Plan>(serialized(messages::samples::plan())), "");
  EXPECT_EQ(
      check<messages::ParameterEstimates>(serialized(messages::samples::parameter_estimates())),
      "");
  EXPECT_EQ(check<messages::VehicleParameters>(serialized(messages::samples::vehicle_parameters())),
            "");
  EXPECT_EQ(check<messages::Telemetry>(serialized(messages::samples::telemetry())), "");
  const auto plan = serialized(largest_plan());
  EXPECT_EQ(check<messages::Plan>(plan), "");
  EXPECT_LE(plan.size(), max_size<messages::Plan>());
  messages::Telemetry t = messages::samples::telemetry();
  t.service = std::string(l::kMaxServiceName, 's');
  t.figures.assign(l::kMaxFigures, {std::string(l::kMaxFigureName, 'f'), 1.0});
  EXPECT_EQ(check<messages::Telemetry>(serialized(t)), "");
}

TEST(FastDdsBoundsWalk, NamesTheFieldBeyondItsBound) {
  // One prediction more than the bound (the generated serializer does not check).
  messages::Plan p = messages::samples::plan();
  while (p.predictions.size() <= l::kMaxPlayers) p.predictions.push_back(p.predictions[0]);
  EXPECT_EQ(check<messages::Plan>(serialized(p)),
            "predictions has 17 entries, more than the bound 16");
  p = messages::samples::plan();
  p.predictions[2].states.resize(l::kMaxPredictedStates + 1);
  EXPECT_EQ(check<messages::Plan>(serialized(p)),
            "predictions[2].states has 405 entries, more than the bound 404");
  messages::ParameterEstimates e = messages::samples::parameter_estimates();
  e.estimates[1].learned.resize(l::kMaxParameters + 1);
  EXPECT_EQ(check<messages::ParameterEstimates>(serialized(e)),
            "estimates[1].learned has 33 entries, more than the bound 32");
  messages::VehicleParameters v = messages::samples::vehicle_parameters();
  v.cost_weights.resize(l::kMaxParameters + 5);
  EXPECT_EQ(check<messages::VehicleParameters>(serialized(v)),
            "cost_weights has 37 entries, more than the bound 32");
  // A length that claims more than the payload holds, and a truncated stream.
  auto w = serialized(messages::samples::world_state());
  const std::uint32_t claim = 10'000'000;
  std::memcpy(w.data() + 4 + 16, &claim, 4);  // after the encapsulation, cycle, stamp
  EXPECT_EQ(check<messages::WorldState>(w),
            "vehicles has 10000000 entries, more than the bound 64");
  auto truncated = serialized(messages::samples::world_state());
  truncated.resize(truncated.size() - 5);
  EXPECT_EQ(check<messages::WorldState>(truncated),
            "a malformed CDR stream: it ends inside vehicles[3]");
}

// --- the largest valid messages on the wire -----------------------------------

template <class T>
T largest();
template <>
messages::WorldState largest() {
  messages::WorldState m = messages::samples::world_state(1);
  for (std::size_t i = m.vehicles.size(); i < l::kMaxVehicles; ++i) {
    m.vehicles.push_back(m.vehicles[i % 4]);
    m.vehicles.back().id = static_cast<int>(100 + i);
  }
  return m;
}
template <>
messages::Plan largest() {
  messages::Plan m = messages::samples::plan(1, l::kMaxHorizon);
  while (m.predictions.size() < l::kMaxPlayers) {
    m.predictions.push_back(m.predictions[0]);
    m.predictions.back().vehicle_id = 200 + static_cast<int>(m.predictions.size());
  }
  return m;
}
template <>
messages::ParameterEstimates largest() {
  messages::ParameterEstimates m = messages::samples::parameter_estimates(1);
  m.estimates.resize(l::kMaxPlayers, m.estimates[0]);
  for (std::size_t i = 0; i < m.estimates.size(); ++i) {
    m.estimates[i].vehicle_id = static_cast<int>(i);
    m.estimates[i].parameters.assign(l::kMaxParameters, 0.5 + static_cast<double>(i));
    m.estimates[i].learned.resize(l::kMaxParameters);
    for (std::size_t j = 0; j < l::kMaxParameters; ++j)
      m.estimates[i].learned[j] = static_cast<int>(j);
  }
  return m;
}
template <>
messages::VehicleParameters largest() {
  messages::VehicleParameters m = messages::samples::vehicle_parameters(1);
  m.cost_weights.assign(l::kMaxParameters, 0.25);
  return m;
}
template <>
messages::Telemetry largest() {
  messages::Telemetry m = messages::samples::telemetry(1);
  m.service = std::string(l::kMaxServiceName, 's');
  m.figures.resize(l::kMaxFigures);
  for (std::size_t i = 0; i < m.figures.size(); ++i)
    m.figures[i] = {std::string(l::kMaxFigureName - 2, 'f') + std::to_string(10 + i), 1.0 * i};
  return m;
}

template <class T>
class LargestMessage : public DdsTest {};
using MessageTypes =
    ::testing::Types<messages::WorldState, messages::Plan, messages::ParameterEstimates,
                     messages::VehicleParameters, messages::Telemetry>;
TYPED_TEST_SUITE(LargestMessage, MessageTypes);

// Each pair's writer sends small valid samples until one arrives (a cross-vendor
// pair's first samples can trail the match, see config/dds/README.md), then the
// largest valid message, which must arrive unchanged and unrejected.
TYPED_TEST(LargestMessage, PassesOnEveryVendorPair) {
  using T = TypeParam;
  const Qos qos = qos_profile("telemetry");
  auto pairs = this->template every_vendor_pair<T>("largest", qos);
  const T big = largest<T>();
  ASSERT_EQ(messages::validate(big), "");
  for (auto& p : pairs) {
    SCOPED_TRACE(std::string(to_string(p.writer)) + " -> " + to_string(p.reader));
    ASSERT_TRUE(p.pub->wait_for_matched(1, kMatchTimeout));
    ASSERT_TRUE(p.sub->wait_for_matched(1, kMatchTimeout));
    const auto end = std::chrono::steady_clock::now() + kMatchTimeout;
    bool probed = false;
    while (!probed && std::chrono::steady_clock::now() < end) {
      ASSERT_TRUE(p.pub->write(sample<T>(1)).ok);
      probed = p.sub->take(200ms).has_value();
    }
    ASSERT_TRUE(probed) << "no probe arrived";
    while (p.sub->take(300ms).has_value()) {
    }
    const WriteResult written = p.pub->write(big);
    ASSERT_TRUE(written.ok) << written.error;
    const std::optional<T> got = p.sub->take(kDataTimeout);
    ASSERT_TRUE(got.has_value()) << "the largest valid message did not arrive ("
                                 << p.sub->status().last_rejection << ")";
    EXPECT_TRUE(*got == big) << "a field differs after the round trip";
    EXPECT_EQ(p.sub->status().rejected, 0) << p.sub->status().last_rejection;
  }
}

}  // namespace
