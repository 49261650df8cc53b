// A participant whose NetworkPlan says share_memory = false (an external component: a test, `ajar
// eval`'s observer) puts data sharing OFF on every endpoint, whatever its QoS profile says; the
// others keep their profile's. Why: Fast DDS 2.9's data sharing locks a mutex in the peer's
// segment, and a launched component killed while it held one aborted `ajar eval` ("Interprocess
// mutex timeout when locking"), losing the campaign's running trials. Domain kRuntimeDataSharing.
#include <gtest/gtest.h>

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <memory>
#include <string>

#include "../support/domains.hpp"
#include "../support/process.hpp"
#include "ajar/CameraFramePubSubTypes.h"
#include "ajar/runtime/participant.hpp"

namespace {

using namespace std::chrono_literals;
constexpr uint32_t kDomain = ajar::test::domain::kRuntimeDataSharing;

std::unique_ptr<ajar::runtime::Participant> participant(const std::string& name, bool share_memory) {
  ajar::runtime::ParticipantOptions o;
  o.domain_id = kDomain;
  o.qos_file = ajar::test::source_dir() + "/deployments/qos/ajar_qos.xml";
  o.name = name;
  o.network.share_memory = share_memory;
  return std::make_unique<ajar::runtime::Participant>(o);
}

namespace dds = eprosima::fastdds::dds;

TEST(RuntimeDataSharing, AParticipantThatSharesNoMemoryTurnsItOffOnEveryEndpoint) {
  ajar::test::domain::Claim claim(kDomain);
  ASSERT_TRUE(claim.ok()) << claim.error();
  auto component = participant("ds_component", true);
  auto external = participant("ds_external", false);
  // camera_frame asks for AUTOMATIC data sharing, and CameraFrame is a bounded type: it applies.
  auto writer = component->make_writer<ajar::msg::CameraFramePubSubType>("test/ds_frame", "camera_frame");
  std::mutex mutex;
  std::condition_variable cv;
  uint32_t received = 0;
  auto own_reader = external->make_reader<ajar::msg::CameraFramePubSubType>(
      "test/ds_frame", "camera_frame", [&](const ajar::msg::CameraFrame& f) {
        std::lock_guard<std::mutex> lock(mutex);
        received = f.width();
        cv.notify_all();
      });
  auto own_writer = external->make_writer<ajar::msg::CameraFramePubSubType>("test/ds_back", "camera_frame");

  EXPECT_EQ(writer->raw()->get_qos().data_sharing().kind(), dds::AUTO) << "the component keeps its profile's";
  EXPECT_EQ(own_reader->raw()->get_qos().data_sharing().kind(), dds::OFF);
  EXPECT_EQ(own_writer->raw()->get_qos().data_sharing().kind(), dds::OFF);

  // And the two still talk, over the transport.
  ASSERT_TRUE(writer->wait_for_matched(1, 20000ms));
  ASSERT_TRUE(own_reader->wait_for_matched(1, 20000ms));
  ajar::msg::CameraFrame frame;
  frame.width(320);
  std::unique_lock<std::mutex> lock(mutex);
  for (int i = 0; i < 200 && received != 320; ++i) {  // best effort: written again until one arrives
    lock.unlock();
    writer->publish(frame);
    lock.lock();
    cv.wait_for(lock, 100ms, [&] { return received == 320; });
  }
  EXPECT_EQ(received, 320u);
}

}  // namespace
