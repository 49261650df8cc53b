// `ajar record`, `ajar play`, `ajar trace ...`: registered on the `ajar` command by
// add_cli_verbs(). Ctrl-C (SIGINT) or SIGTERM stops record and play cleanly: the recorder then
// writes the summary and footer, so an interrupted recording is a complete trace.
#include <signal.h>

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <sstream>
#include <thread>

#include "ajar/runtime/config.hpp"
#include "ajar/runtime/graph.hpp"
#include "ajar/runtime/network.hpp"
#include "ajar/runtime/participant.hpp"
#include "ajar/runtime/security.hpp"
#include "ajar/trace/cli.hpp"
#include "ajar/trace/mcap_reader.hpp"
#include "ajar/trace/player.hpp"
#include "ajar/trace/recorder.hpp"

namespace ajar::trace {
namespace {

// Set by SIGINT/SIGTERM while a verb runs; a signal handler can only reach static storage.
std::atomic<bool> g_stop{false};
extern "C" void on_stop_signal(int) { g_stop.store(true); }

class StopSignals {
 public:
  StopSignals() {
    g_stop = false;
    struct sigaction sa {};
    sa.sa_handler = on_stop_signal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, &old_int_);
    sigaction(SIGTERM, &sa, &old_term_);
  }
  ~StopSignals() {
    sigaction(SIGINT, &old_int_, nullptr);
    sigaction(SIGTERM, &old_term_, nullptr);
  }

 private:
  struct sigaction old_int_ {};
  struct sigaction old_term_ {};
};

int default_domain() {
  const char* d = std::getenv("AJAR_DOMAIN");
  return d ? std::atoi(d) : 0;
}

struct BusArgs {
  int domain = default_domain();
  bool domain_given = false;
  std::string qos_file;
  // --deployment: join that deployment as its components do (domain, QoS file, hosts' transports,
  // DDS-Security with the keys of `identity`; README "Security (DDS-Security)").
  std::string deployment;
  std::string host;
  std::string identity;
};

void add_bus_options(CLI::App* app, BusArgs& bus) {
  app->add_option("--domain", bus.domain, "DDS domain (default $AJAR_DOMAIN or 0, or the deployment's)")
      ->each([&bus](const std::string&) { bus.domain_given = true; });
  app->add_option("--qos-file", bus.qos_file, "Fast DDS XML profiles to load (e.g. deployments/qos/ajar_qos.xml)");
  app->add_option("--deployment", bus.deployment,
                  "join this deployment: its domain, QoS file, transports and (secure) keys");
  app->add_option("--host", bus.host, "with --deployment: the host of a multi-host deployment this runs on");
}

// The participant's network plan from --deployment (nothing without it); fills in the domain and
// the QoS file the deployment names unless given. Throws runtime::ConfigError.
runtime::NetworkPlan join_deployment(BusArgs& bus, const std::string& default_identity) {
  runtime::NetworkPlan plan;
  if (bus.deployment.empty()) return plan;
  const auto d = runtime::load_deployment(bus.deployment);
  if (runtime::is_multi_host(d) && bus.host.empty()) {
    throw runtime::ConfigError(bus.deployment + ": a multi-host deployment: name the host this runs on (--host NAME)");
  }
  plan = runtime::network_plan(d, bus.host, bus.deployment);
  plan.security = runtime::security_plan(d, bus.identity.empty() ? default_identity : bus.identity, bus.deployment);
  if (!bus.domain_given) bus.domain = static_cast<int>(d.domain_id());
  if (bus.qos_file.empty() && !d.qos_file().empty()) bus.qos_file = runtime::resolve_relative_to(bus.deployment, d.qos_file());
  // A tool sees the whole graph over a Discovery Server, as `ajar topics` does.
  if (plan.discovery == runtime::NetworkPlan::Discovery::kClient) plan.discovery = runtime::NetworkPlan::Discovery::kSuperClient;
  return plan;
}

[[noreturn]] void exit_with(int code) { throw CLI::RuntimeError(code); }

int guarded(const std::function<int()>& body) {
  try {
    return body();
  } catch (const TraceError& e) {
    std::cerr << "ajar: " << e.what() << "\n";
    return 2;
  } catch (const runtime::ConfigError& e) {
    std::cerr << e.what() << (std::string(e.what()).empty() || std::string(e.what()).back() != '\n' ? "\n" : "");
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "ajar: " << e.what() << "\n";
    return 1;
  }
}

struct RecordArgs {
  std::string output;
  std::vector<std::string> topics;
  std::vector<std::string> exclude;
  bool all = false;
  double duration_s = 0;
  std::string compression = "zstd";
  uint64_t chunk_size = 4u << 20;
  BusArgs bus;
};

int record(RecordArgs a) {
  if (!a.all && a.topics.empty()) {
    std::cerr << "ajar record: give topics to record, or --all\n";
    return 2;
  }
  RecordOptions o;
  o.output = a.output;
  o.all = a.all;
  o.topics = a.topics;
  o.exclude = a.exclude;
  o.writer.compression = compression_from_name(a.compression == "none" ? "" : a.compression);
  o.writer.chunk_size = a.chunk_size;
  // On a secure deployment the recorder reads as the read-only tools' identity.
  const runtime::NetworkPlan plan = join_deployment(a.bus, runtime::kToolsIdentity);
  StopSignals signals;
  runtime::ParticipantOptions po;
  po.domain_id = static_cast<uint32_t>(a.bus.domain);
  po.qos_file = a.bus.qos_file;
  po.name = "ajar_record";
  po.network = plan;
  runtime::Participant participant(po);
  runtime::GraphMonitor graph(static_cast<uint32_t>(a.bus.domain), "ajar_record_graph", plan);
  Recorder recorder(participant, graph, o);
  const auto start = std::chrono::steady_clock::now();
  std::cerr << "recording to " << a.output << " (domain " << a.bus.domain << "); Ctrl-C to stop\n";
  while (!g_stop.load()) {
    for (size_t n = recorder.poll(); n > 0; n = 0) {
      for (const auto& t : recorder.subscribed()) std::cerr << "  subscribed " << t << "\n";
    }
    if (a.duration_s > 0 && std::chrono::steady_clock::now() - start >= std::chrono::duration<double>(a.duration_s)) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));  // discovery polling period
  }
  recorder.close();
  RecordStats s = recorder.stats();
  std::cerr << "recorded " << s.messages << " messages on " << s.channels << " topics, " << s.file_bytes
            << " bytes, to " << a.output << "\n";
  return 0;
}

struct PlayArgs {
  std::string file;
  double rate = 1.0;
  bool loop = false;
  double start_s = 0;
  std::vector<std::string> topics;
  std::vector<std::string> exclude;
  bool clock = false;
  double clock_rate = 1000;
  double wait_s = 0;
  bool realtime = false;
  bool verify_crc = false;
  BusArgs bus;
};

int play(PlayArgs a) {
  if (a.rate < 0) {
    std::cerr << "ajar play: --rate must be >= 0 (0 = as fast as readers take it)\n";
    return 2;
  }
  ReaderOptions ro;
  ro.verify_crc = a.verify_crc;  // replay trusts the file unless asked: CRCs cost a pass over every byte
  McapReader trace(a.file, ro);
  if (trace.summary().recovered) std::cerr << "warning: " << trace.summary().recovery_note << "\n";
  PlayOptions o;
  o.rate = a.rate;
  o.loop = a.loop;
  o.start_s = a.start_s;
  o.topics.insert(a.topics.begin(), a.topics.end());
  o.exclude.insert(a.exclude.begin(), a.exclude.end());
  o.clock = a.clock;
  o.clock_rate_hz = a.clock_rate;
  StopSignals signals;
  if (a.realtime && !try_realtime_priority()) {
    std::cerr << "warning: --realtime: cannot use SCHED_FIFO (needs root or CAP_SYS_NICE); timing may jitter\n";
  }
  // On a secure deployment the player writes as --identity: one whose permissions allow the
  // trace's topics (the tools' identity publishes nothing).
  const runtime::NetworkPlan plan = join_deployment(a.bus, runtime::kToolsIdentity);
  runtime::ParticipantOptions po;
  po.domain_id = static_cast<uint32_t>(a.bus.domain);
  po.qos_file = a.bus.qos_file;
  po.name = "ajar_play";
  po.network = plan;
  runtime::Participant participant(po);
  Player player(participant, trace, o);
  if (a.wait_s > 0 && !player.wait_for_readers(std::chrono::milliseconds(static_cast<int64_t>(a.wait_s * 1000)))) {
    std::cerr << "warning: not every topic has a reader after " << a.wait_s << " s; playing anyway\n";
  }
  PlayStats s = player.run(g_stop);
  std::cerr << "played " << s.messages << " messages (" << s.bytes << " bytes) in " << s.seconds << " s (CPU "
            << s.cpu_seconds << " s: trace " << s.read_seconds << " s, DDS write " << s.write_seconds << " s)";
  if (s.passes > 1) std::cerr << ", " << s.passes << " passes";
  std::cerr << "\n";
  return 0;
}

}  // namespace

void add_cli_verbs(CLI::App& app) {
  auto rec = std::make_shared<RecordArgs>();
  auto* r = app.add_subcommand("record", "record topics of the bus to an MCAP trace");
  r->add_option("-o,--output", rec->output, "trace file to write (.mcap)")->required();
  r->add_option("topics", rec->topics, "topics to record, e.g. hw/ft/raw");
  r->add_flag("--all", rec->all, "record every topic that has a writer");
  r->add_option("--exclude", rec->exclude, "topics not to record")->delimiter(',');
  r->add_option("--duration", rec->duration_s, "stop after this many seconds (default: at Ctrl-C)");
  r->add_option("--compression", rec->compression, "chunk compression: zstd, lz4 or none")
      ->check(CLI::IsMember({"zstd", "lz4", "none"}));
  r->add_option("--chunk-size", rec->chunk_size, "uncompressed bytes per chunk");
  add_bus_options(r, rec->bus);
  r->callback([rec] { if (int c = guarded([&] { return record(*rec); })) exit_with(c); });

  auto pl = std::make_shared<PlayArgs>();
  auto* p = app.add_subcommand("play", "publish a trace on the bus with its recorded timing and QoS");
  p->add_option("file", pl->file, "trace (.mcap)")->required()->check(CLI::ExistingFile);
  p->add_option("--rate", pl->rate, "speed factor; 0 = as fast as (reliable) readers take it");
  p->add_flag("--loop", pl->loop, "start again at the end");
  p->add_option("--start", pl->start_s, "seconds into the trace to start at");
  p->add_option("--topics", pl->topics, "only these topics")->delimiter(',');
  p->add_option("--exclude", pl->exclude, "not these topics")->delimiter(',');
  p->add_flag("--clock", pl->clock, "publish the trace's time as rosgraph_msgs/Clock on `clock`");
  p->add_option("--clock-rate", pl->clock_rate, "clock messages per second of trace time (default 1000)");
  p->add_option("--wait-for-readers", pl->wait_s, "wait up to this many seconds for a reader on every topic");
  p->add_flag("--verify-crc", pl->verify_crc, "check chunk CRCs while replaying (`ajar trace check` checks a whole file)");
  p->add_flag("--realtime", pl->realtime, "publish from SCHED_FIFO threads (root): sub-ms timing on a busy machine");
  add_bus_options(p, pl->bus);
  p->add_option("--identity", pl->bus.identity,
                "with a secure --deployment: the identity (keys) to publish as, e.g. sim for hw/* topics");
  p->callback([pl] { if (int c = guarded([&] { return play(*pl); })) exit_with(c); });

  auto* t = app.add_subcommand("trace", "look into MCAP traces: info, cat, check");
  t->require_subcommand(1);
  auto info_file = std::make_shared<std::string>();
  auto* info = t->add_subcommand("info", "duration, topics, types, counts, rates, compression");
  info->add_option("file", *info_file, "trace (.mcap)")->required()->check(CLI::ExistingFile);
  info->callback([info_file] { if (int c = guarded([&] { return trace_info(*info_file, std::cout); })) exit_with(c); });

  auto cat_file = std::make_shared<std::string>();
  auto cat_opts = std::make_shared<CatOptions>();
  auto* cat = t->add_subcommand("cat", "print the samples decoded from their IDL schema, one JSON line each");
  cat->add_option("file", *cat_file, "trace (.mcap)")->required()->check(CLI::ExistingFile);
  cat->add_option("--topics", cat_opts->topics, "only these topics")->delimiter(',');
  cat->add_option("--start", cat_opts->start_s, "seconds into the trace to start at");
  cat->add_option("--limit", cat_opts->limit, "print at most N samples");
  cat->add_option("--max-array", cat_opts->max_array, "array elements printed before eliding");
  cat->callback([cat_file, cat_opts] {
    if (int c = guarded([&] { return trace_cat(*cat_file, *cat_opts, std::cout); })) exit_with(c);
  });

  auto check_file = std::make_shared<std::string>();
  auto* check = t->add_subcommand("check", "verify CRCs and indexes; say what a damaged trace still holds");
  check->add_option("file", *check_file, "trace (.mcap)")->required()->check(CLI::ExistingFile);
  check->callback([check_file] { if (int c = guarded([&] { return trace_check(*check_file, std::cout); })) exit_with(c); });
}

}  // namespace ajar::trace
