// The bounds on the wire, without DDS traffic: every sequence and string of the
// IDL is bounded (by the constants idl_bounds_check.cpp ties to limits.hpp), every
// type's largest sample fits the vendors' sample-size limit, and the Fast DDS
// bounds walk (check_cdr) accepts what the generated serializer writes, up to the
// bounds, and names the field of a length beyond one.
#include "fastdds/fastdds_bounded_type.hpp"
#include "fastdds/fastdds_conversions.hpp"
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

using namespace gpgstack;
using namespace gpgstack::transport;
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
    bounded += static_cast<int>(std::distance(
        std::sregex_iterator(idl.begin(), idl.end(), bound), std::sregex_iterator()));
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
  EXPECT_EQ(check<messages::ParameterEstimates>(serialized(messages::samples::parameter_estimates())), "");
  EXPECT_EQ(check<messages::VehicleParameters>(serialized(messages::samples::vehicle_parameters())), "");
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
  EXPECT_EQ(check<messages::Plan>(serialized(p)), "predictions has 17 entries, more than the bound 16");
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
  EXPECT_EQ(check<messages::WorldState>(w), "vehicles has 10000000 entries, more than the bound 64");
  auto truncated = serialized(messages::samples::world_state());
  truncated.resize(truncated.size() - 5);
  EXPECT_EQ(check<messages::WorldState>(truncated),
            "a malformed CDR stream: it ends inside vehicles[3]");
}

}  // namespace
