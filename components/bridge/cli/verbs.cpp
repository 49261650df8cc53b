// `ajar bridge`: serves the bus over the Foxglove WebSocket protocol until Ctrl-C (bridge.hpp).
// Registered on the `ajar` command by add_cli_verbs().
#include <signal.h>

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <thread>

#include <CLI/CLI.hpp>

#include "ajar/bridge/bridge.hpp"

namespace ajar::bridge {
namespace {

std::atomic<bool> g_stop{false};
void on_stop_signal(int) { g_stop.store(true); }  // internal linkage: trace has an extern "C" one

struct BridgeArgs {
  BridgeOptions options;
  int domain = -1;
  double duration_s = 0;
  bool no_publish = false;
  bool no_views = false;
};

int serve(BridgeArgs& a) {
  if (a.domain < 0) {
    const char* d = std::getenv("AJAR_DOMAIN");
    a.domain = d ? std::atoi(d) : 0;
  }
  a.options.domain_id = static_cast<uint32_t>(a.domain);
  if (a.no_publish) a.options.publish.clear();
  a.options.views = !a.no_views;
  a.options.log = [](const std::string& line) { std::cerr << "bridge: " << line << "\n"; };
  g_stop = false;
  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
  std::unique_ptr<Bridge> bridge;
  try {
    bridge = std::make_unique<Bridge>(a.options);
  } catch (const std::invalid_argument& e) {
    std::cerr << "ajar bridge: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "ajar bridge: " << e.what() << "\n";
    return 1;
  }
  std::thread timer;
  if (a.duration_s > 0) {
    timer = std::thread([d = a.duration_s] {
      const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(d);
      while (!g_stop.load() && std::chrono::steady_clock::now() < end) std::this_thread::sleep_for(std::chrono::milliseconds(50));
      g_stop = true;
    });
  }
  bridge->run(g_stop);
  if (timer.joinable()) timer.join();
  const BridgeStats s = bridge->stats();
  std::cerr << "bridge: stopped; " << s.forwarded << " frames forwarded, " << s.dropped << " dropped, " << s.published
            << " client samples published, " << s.refused << " refused, " << s.bad_input << " bad inputs\n";
  return 0;
}

}  // namespace

void add_cli_verbs(CLI::App& app) {
  auto args = std::make_shared<BridgeArgs>();
  auto* b = app.add_subcommand("bridge", "serve the bus to Foxglove (WebSocket, foxglove.websocket.v1) until Ctrl-C");
  b->add_option("--port", args->options.port, "TCP port (0 = any free one)")->capture_default_str();
  b->add_option("--address", args->options.address, "address to listen on (0.0.0.0: every interface)")->capture_default_str();
  b->add_option("--topics", args->options.topics, "forward only these topics (default: every topic)");
  b->add_option("--publish", args->options.publish,
                "topics a client may publish (never arm/*, gripper/*, hw/*, sim/*, clock)")
      ->capture_default_str();
  b->add_flag("--no-publish", args->no_publish, "clients may publish nothing");
  b->add_flag("--no-views", args->no_views, "no /camera/image, /camera/cloud, /door/markers");
  b->add_option("--domain", args->domain, "DDS domain (default $AJAR_DOMAIN or 0)");
  b->add_option("--qos-file", args->options.qos_file, "Fast DDS XML profiles to load (e.g. deployments/qos/ajar_qos.xml)");
  b->add_option("--duration", args->duration_s, "stop after this many seconds");
  b->callback([args] {
    if (int c = serve(*args)) throw CLI::RuntimeError(c);
  });
}

}  // namespace ajar::bridge
