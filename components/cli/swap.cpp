#include "swap.hpp"

#include <unistd.h>

#include <chrono>
#include <condition_variable>
#include <iostream>
#include <mutex>
#include <random>

#include "ajar/LaunchEventPubSubTypes.h"
#include "ajar/runtime/config.hpp"
#include "ajar/runtime/data_files.hpp"
#include "ajar/runtime/network.hpp"
#include "ajar/runtime/participant.hpp"
#include "ajar/runtime/standby.hpp"

namespace ajar::cli {
namespace K = ajar::msg::LaunchEvent_Constants;

int swap(const SwapOptions& o) {
  const std::string path = ajar::runtime::find_data_file(o.deployment);
  ajar::config::Deployment d;
  try {
    d = ajar::runtime::load_deployment(path);
  } catch (const ajar::runtime::ConfigError& e) {
    std::cerr << e.what() << (std::string(e.what()).back() == '\n' ? "" : "\n");
    return 2;
  }
  bool known_with = false, known_name = false;
  for (const auto& c : d.components()) {
    known_name |= c.name() == o.name;
    known_with |= c.name() == o.with;
  }
  if (!known_name || !known_with) {
    std::cerr << path << ": no component '" << (known_name ? o.with : o.name) << "' (ajar swap NAME --with NAME2 takes "
              << "two components of the deployment; NAME2 is usually listed with spare: true)\n";
    return 2;
  }
  ajar::runtime::ParticipantOptions po;
  po.domain_id = o.domain >= 0 ? static_cast<uint32_t>(o.domain) : d.domain_id();
  po.qos_file = d.qos_file().empty() ? "" : ajar::runtime::resolve_relative_to(path, d.qos_file());
  po.name = "ajar_swap";
  try {
    po.network = ajar::runtime::network_plan(d, o.host, path);
  } catch (const ajar::runtime::ConfigError& e) {
    std::cerr << e.what() << '\n';
    return 2;
  }
  po.network.share_memory = false;
  std::mutex mutex;
  std::condition_variable cv;
  bool answered = false;
  ajar::msg::LaunchEvent answer;
  // An id of its own: a launch answers every request, this one waits for the answer to its own.
  const uint64_t id = (static_cast<uint64_t>(getpid()) << 32) ^ std::random_device{}();
  ajar::runtime::Participant participant(po);
  auto events = participant.make_reader<ajar::msg::LaunchEventPubSubType>(
      ajar::runtime::kLaunchEventsTopic, "event", [&](const ajar::msg::LaunchEvent& e) {
        if (e.request_id() != id || (e.kind() != K::SWAP && e.kind() != K::SWAP_REFUSED)) return;
        std::lock_guard<std::mutex> lock(mutex);
        answer = e;
        answered = true;
        cv.notify_all();
      });
  auto control = participant.make_writer<ajar::msg::LaunchEventPubSubType>(ajar::runtime::kLaunchControlTopic, "trigger");
  const auto timeout = std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::duration<double>(o.timeout_s));
  const auto until = std::chrono::steady_clock::now() + timeout;
  // Both ends matched: the launch's reader of requests, and its writer of answers.
  if (!control->wait_for_matched(1, timeout) ||
      !events->wait_for_matched(1, std::chrono::duration_cast<std::chrono::milliseconds>(until - std::chrono::steady_clock::now()))) {
    std::cerr << "ajar swap: no `ajar launch " << o.deployment << "` on domain " << po.domain_id << " within " << o.timeout_s
              << " s (is it running, with the same --domain?)\n";
    return 1;
  }
  ajar::msg::LaunchEvent request;
  request.header().frame_id("ajar swap");
  request.kind(K::SWAP_REQUEST);
  request.name(o.name);
  request.other(o.with);
  request.host(o.host);
  request.request_id(id);
  control->publish(request);
  std::unique_lock<std::mutex> lock(mutex);
  if (!cv.wait_until(lock, until, [&] { return answered; })) {
    std::cerr << "ajar swap: the launch did not answer within " << o.timeout_s << " s (does it run '" << o.name << "'?)\n";
    return 1;
  }
  if (answer.kind() == K::SWAP_REFUSED) {
    std::cerr << "ajar swap: refused: " << answer.detail() << '\n';
    return 1;
  }
  std::cout << "ajar swap: " << o.name << " replaced by " << o.with << " (" << answer.detail() << ")\n";
  return 0;
}

}  // namespace ajar::cli
