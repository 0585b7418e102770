#pragma once
// The ping and pong through Fast DDS's own API, with the generated types and QoS
// the transport uses: DataWriter::write, and a DataReaderListener that takes with
// take_next_sample. The baseline ours is compared with.
#include "echo_waiter.hpp"
#include "ping_pong_sides.hpp"
#include "raw_fastdds_core.hpp"

#include "fastdds/fastdds_conversions.hpp"
#include "fastdds/fastdds_qos.hpp"

#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include <atomic>
#include <cstdint>
#include <stdexcept>

namespace gpgstack::transport::bench {

namespace tf = gpgstack::transport::fastdds;

template <class T>
fd::TypeSupport fast_type() {
  return fd::TypeSupport(new typename tf::FastBinding<T>::PubSubType());
}

template <class T>
class RawFastPing final : public PingSide, private fd::DataReaderListener {
 public:
  using Sample = typename tf::FastBinding<T>::Sample;

  RawFastPing(const Setup& s, EchoWaiter& waiter, const T& message)
      : core_(s, fast_type<T>()), waiter_(waiter) {
    tf::to_fast(message, tx_);  // setup only: the raw ping writes the vendor type
    writer_ = core_.publisher()->create_datawriter(core_.ping_topic(), tf::writer_qos(s.qos));
    reader_ = core_.subscriber()->create_datareader(core_.pong_topic(), tf::reader_qos(s.qos), this,
                                                    fd::StatusMask::data_available());
    if (writer_ == nullptr || reader_ == nullptr)
      throw std::runtime_error("raw Fast DDS: no ping writer/reader");
  }
  ~RawFastPing() override {
    reader_->set_listener(nullptr);
    core_.subscriber()->delete_datareader(reader_);
  }

  bool matched() override {
    fd::PublicationMatchedStatus w;
    fd::SubscriptionMatchedStatus r;
    writer_->get_publication_matched_status(w);
    reader_->get_subscription_matched_status(r);
    return w.current_count >= 1 && r.current_count >= 1;
  }
  bool send(std::uint64_t seq) override {
    tx_.cycle(seq);
    if (!writer_->write(&tx_)) {
      error_ = "raw Fast DDS write failed";
      return false;
    }
    return true;
  }

 private:
  void on_data_available(fd::DataReader* reader) override {
    fd::SampleInfo info;
    while (reader->take_next_sample(&rx_, &info) == FastReturn::RETCODE_OK)
      if (info.valid_data) waiter_.on_echo(rx_.cycle());
  }

  RawFastCore core_;
  EchoWaiter& waiter_;
  Sample tx_;
  Sample rx_;  // only the listener thread touches it
  fd::DataWriter* writer_ = nullptr;
  fd::DataReader* reader_ = nullptr;
};

template <class T>
class RawFastPong final : public PongSide, private fd::DataReaderListener {
 public:
  explicit RawFastPong(const Setup& s) : core_(s, fast_type<T>()) {
    writer_ = core_.publisher()->create_datawriter(core_.pong_topic(), tf::writer_qos(s.qos));
    if (writer_ == nullptr) throw std::runtime_error("raw Fast DDS: no pong writer");
    reader_ = core_.subscriber()->create_datareader(core_.ping_topic(), tf::reader_qos(s.qos), this,
                                                    fd::StatusMask::data_available());
    if (reader_ == nullptr) throw std::runtime_error("raw Fast DDS: no pong reader");
  }
  ~RawFastPong() override {
    reader_->set_listener(nullptr);
    core_.subscriber()->delete_datareader(reader_);
  }
  std::int64_t failed_echoes() const override { return failed_.load(); }

 private:
  void on_data_available(fd::DataReader* reader) override {
    fd::SampleInfo info;
    while (reader->take_next_sample(&sample_, &info) == FastReturn::RETCODE_OK)
      if (info.valid_data && !writer_->write(&sample_)) ++failed_;
  }

  RawFastCore core_;
  typename tf::FastBinding<T>::Sample sample_;
  fd::DataWriter* writer_ = nullptr;
  fd::DataReader* reader_ = nullptr;
  std::atomic<std::int64_t> failed_{0};
};

}  // namespace gpgstack::transport::bench
