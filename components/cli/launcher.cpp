#include "launcher.hpp"
#include "launch_bus.hpp"
#include "remote_end.hpp"

#include <fcntl.h>
#include <poll.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstdlib>
#include <chrono>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <vector>

#include "ajar/runtime/data_files.hpp"
#include "ajar/runtime/config.hpp"
#include "ajar/runtime/network.hpp"

extern char** environ;

namespace ajar::cli {
namespace {

using Clock = std::chrono::steady_clock;
std::atomic<bool> g_stop{false};
void on_signal(int) { g_stop = true; }

struct Child {
  ajar::config::Component config;
  std::vector<std::string> argv;
  pid_t pid = -1;
  int out_fd = -1;
  std::string pending;       // partial output line
  uint32_t restarts = 0;
  bool finished = false;     // exited and will not be restarted
  Clock::time_point restart_at{};
  bool restart_pending = false;
  bool stop_last = false;    // the discovery server: stopped after the others (stop_all)
  bool swapped_out = false;  // replaced by `ajar swap`: its end is expected, not restarted
};

namespace K = ajar::msg::LaunchEvent_Constants;

// How long the discovery server outlives the other components at the end [ms]: enough for it to
// pass their departures on (a few datagrams), short enough not to delay the end.
constexpr int kServerLingerMs = 1000;

std::string self_dir() {
  std::error_code ec;
  auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::string(".") : exe.parent_path().string();
}

void emit_lines(Child& c, bool flush) {
  size_t start = 0;
  for (size_t nl; (nl = c.pending.find('\n', start)) != std::string::npos; start = nl + 1) {
    std::cout << '[' << c.config.name() << "] " << c.pending.substr(start, nl - start) << '\n';
  }
  c.pending.erase(0, start);
  if (flush && !c.pending.empty()) {
    std::cout << '[' << c.config.name() << "] " << c.pending << '\n';
    c.pending.clear();
  }
  std::cout.flush();
}

bool spawn(Child& c) {
  int fds[2];
  if (pipe2(fds, O_CLOEXEC) != 0) return false;
  // Built before fork: the launch may have DDS threads (remote_end.hpp), and a child of a
  // threaded process must not allocate between fork and exec.
  std::vector<char*> args;
  for (auto& a : c.argv) args.push_back(a.data());
  args.push_back(nullptr);
  // The environment, with AJAR_RESTARTS when this is a restart (NodeContext::restarts()): a
  // restarted component knows that what its previous process knew is lost.
  std::vector<std::string> env_text;
  for (char** e = environ; *e != nullptr; ++e) {
    if (std::strncmp(*e, "AJAR_RESTARTS=", 14) != 0) env_text.emplace_back(*e);
  }
  if (c.restarts > 0) env_text.push_back("AJAR_RESTARTS=" + std::to_string(c.restarts));
  std::vector<char*> env;
  for (auto& e : env_text) env.push_back(e.data());
  env.push_back(nullptr);
  const pid_t pid = fork();
  if (pid < 0) return false;
  if (pid == 0) {
    // A child must not outlive its launcher, even when the launcher is killed with SIGKILL.
    prctl(PR_SET_PDEATHSIG, SIGTERM);
    dup2(fds[1], STDOUT_FILENO);
    dup2(fds[1], STDERR_FILENO);
    execve(args[0], args.data(), env.data());
    std::fprintf(stderr, "cannot execute %s: %s\n", args[0], std::strerror(errno));
    _exit(127);
  }
  close(fds[1]);
  fcntl(fds[0], F_SETFL, O_NONBLOCK);
  c.pid = pid;
  c.out_fd = fds[0];
  return true;
}

void drain(Child& c) {
  if (c.out_fd < 0) return;
  char buf[4096];
  for (;;) {
    const ssize_t n = read(c.out_fd, buf, sizeof buf);
    if (n > 0) { c.pending.append(buf, static_cast<size_t>(n)); continue; }
    if (n == 0) { close(c.out_fd); c.out_fd = -1; }
    break;
  }
  emit_lines(c, c.out_fd < 0);
}

void stop_group(std::vector<Child>& children, double grace_s, bool last);

// The discovery server goes last, a moment after the others: it must still relay their
// departures to the other hosts, whose launches end on them (remote_end.hpp).
void stop_all(std::vector<Child>& children, double grace_s) {
  stop_group(children, grace_s, false);
  bool any_last = false;
  for (const auto& c : children) any_last |= c.stop_last && c.pid > 0;
  if (!any_last) return;
  const auto until = Clock::now() + std::chrono::milliseconds(kServerLingerMs);
  while (Clock::now() < until) {
    for (auto& c : children) drain(c);
    poll(nullptr, 0, 20);
  }
  stop_group(children, grace_s, true);
}

void stop_group(std::vector<Child>& children, double grace_s, bool last) {
  for (auto& c : children) {
    if (c.pid > 0 && c.stop_last == last) kill(c.pid, SIGTERM);
  }
  const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(grace_s));
  for (;;) {
    bool any = false;
    for (auto& c : children) {
      drain(c);
      if (c.pid <= 0 || c.stop_last != last) continue;
      int status = 0;
      if (waitpid(c.pid, &status, WNOHANG) == c.pid) {
        drain(c);
        c.pid = -1;
      } else {
        any = true;
      }
    }
    if (!any) return;
    if (Clock::now() > deadline) {
      for (auto& c : children) {
        if (c.pid > 0 && c.stop_last == last) {
          std::cout << "[launch] " << c.config.name() << " did not stop within " << grace_s << " s: SIGKILL\n";
          kill(c.pid, SIGKILL);
          waitpid(c.pid, nullptr, 0);
          drain(c);
          c.pid = -1;
        }
      }
      return;
    }
    poll(nullptr, 0, 20);
  }
}

// An executable on PATH, or "" (the discovery server comes from Debian's fastdds-tools).
std::string find_on_path(const std::string& name) {
  const char* path = std::getenv("PATH");
  std::string dirs = path ? path : "/usr/local/bin:/usr/bin:/bin";
  for (size_t start = 0; start <= dirs.size();) {
    const size_t end = std::min(dirs.find(':', start), dirs.size());
    const std::string candidate = dirs.substr(start, end - start) + "/" + name;
    if (end > start && access(candidate.c_str(), X_OK) == 0) return candidate;
    start = end + 1;
  }
  return "";
}

std::string host_names(const ajar::config::Deployment& d) {
  std::string s;
  for (const auto& h : d.hosts()) s += (s.empty() ? "" : ", ") + h.name();
  return s;
}

std::string describe(int status) {
  if (WIFEXITED(status)) return "exited with code " + std::to_string(WEXITSTATUS(status));
  if (WIFSIGNALED(status)) return std::string("killed by signal ") + strsignal(WTERMSIG(status));
  return "stopped";
}

}  // namespace

int launch(const LaunchOptions& given) {
  // A deployment named as shipped ("deployments/sim.pbtxt") is found under an installed
  // <prefix>/share/ajar when it is not in the working directory (ajar/runtime/data_files.hpp).
  LaunchOptions options = given;
  options.deployment = ajar::runtime::find_data_file(given.deployment);
  ajar::config::Deployment deployment;
  try {
    deployment = ajar::runtime::load_deployment(options.deployment);
  } catch (const ajar::runtime::ConfigError& e) {
    std::cerr << e.what() << (std::string(e.what()).back() == '\n' ? "" : "\n");
    return 2;
  }
  const std::string deployment_path = std::filesystem::absolute(options.deployment).string();
  const std::string bin = self_dir();
  if (!options.host.empty()) {
    bool known = false;
    for (const auto& h : deployment.hosts()) known |= h.name() == options.host;
    if (!known) {
      std::cerr << options.deployment << ": host '" << options.host << "' is not in the deployment's hosts ("
                << (deployment.hosts_size() ? host_names(deployment) : "it lists none") << ")\n";
      return 2;
    }
  } else if (ajar::runtime::is_multi_host(deployment)) {
    std::cerr << options.deployment << ": the deployment spreads over " << deployment.hosts_size() << " hosts ("
              << host_names(deployment) << "): run `ajar launch " << options.deployment
              << " --host NAME` on each, naming the host it runs on\n";
    return 2;
  }

  std::vector<Child> children;
  // The Fast DDS Discovery Server, on the host the deployment names (or on the only host), first:
  // clients started before it keep asking until it answers, but then discovery starts at once.
  const auto server = ajar::runtime::discovery_server_to_start(deployment, options.deployment);
  if (!server.ip.empty() && (options.host.empty() || options.host == deployment.discovery().server_host())) {
    const std::string exe = find_on_path("fast-discovery-server");
    if (exe.empty()) {
      std::cerr << options.deployment << ": discovery { mode: SERVER server_host: \"" << deployment.discovery().server_host()
                << "\" } needs fast-discovery-server on PATH (Debian's fastdds-tools; deployments/install-deps.sh installs it)\n";
      return 2;
    }
    Child ds;
    ds.config.set_name("discovery_server");
    ds.config.set_kind("fast-discovery-server");
    ds.config.mutable_restart()->set_mode(ajar::config::RestartPolicy::ON_FAILURE);
    ds.config.mutable_restart()->set_backoff_seconds(0.5);
    ds.stop_last = true;
    ds.argv = {exe, "-i", std::to_string(server.id), "-l", server.ip, "-p", std::to_string(server.port)};
    children.push_back(std::move(ds));
  }
  for (const auto& comp : deployment.components()) {
    // A component without a host runs on the only host (check_network refuses it on several).
    if (!options.host.empty() && !comp.host().empty() && comp.host() != options.host) continue;
    if (comp.external()) {
      std::cout << "[launch] " << comp.name() << " is external (started by a test or a tool, not here)\n";
      continue;
    }
    if (comp.spare()) {
      std::cout << "[launch] " << comp.name() << " is a spare (started by `ajar swap NAME --with " << comp.name() << "`)\n";
      continue;
    }
    Child c;
    c.config = comp;
    const std::string exe = bin + "/ajar_" + comp.kind();
    if (access(exe.c_str(), X_OK) != 0) {
      std::cerr << options.deployment << ": component '" << comp.name() << "' has kind '" << comp.kind()
                << "' but there is no executable " << exe << " (is the kind spelled right, and built?)\n";
      return 2;
    }
    c.argv = {exe, "--deployment", deployment_path, "--component", comp.name()};
    if (options.domain >= 0) {
      c.argv.push_back("--domain");
      c.argv.push_back(std::to_string(options.domain));
    }
    for (const auto& a : comp.args()) c.argv.push_back(a);
    const auto domain_args = std::vector<std::string>(c.argv.begin() + 5, c.argv.end() - comp.args_size());
    children.push_back(std::move(c));
    if (comp.source() == ajar::config::SOURCE_REPLAY) {
      // Replay emulator: plays the recorded hw/* topics of this driver from its `trace` in place
      // of the device (components/trace, `ajar_play --component <driver>`), then ends.
      Child replay;
      replay.config = comp;
      replay.config.set_name(comp.name() + "/replay");
      replay.config.set_kind("play");
      replay.config.clear_restart();
      replay.config.set_optional(true);
      const std::string play = bin + "/ajar_play";
      if (access(play.c_str(), X_OK) != 0) {
        std::cerr << options.deployment << ": component '" << comp.name() << "' has source SOURCE_REPLAY but there is no "
                  << play << " (build components/trace)\n";
        return 2;
      }
      if (comp.trace().empty()) {
        std::cerr << options.deployment << ": component '" << comp.name() << "' has source SOURCE_REPLAY but no trace: \"FILE\"\n";
        return 2;
      }
      replay.argv = {play, "--deployment", deployment_path, "--component", comp.name()};
      replay.argv.insert(replay.argv.end(), domain_args.begin(), domain_args.end());
      children.push_back(std::move(replay));
    }
  }
  if (children.empty()) {
    std::cerr << options.deployment << ": no component to run" << (options.host.empty() ? "" : " on host " + options.host) << '\n';
    return 2;
  }

  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);

  for (auto& c : children) {
    if (!spawn(c)) {
      std::cerr << "[launch] cannot start " << c.config.name() << ": " << std::strerror(errno) << '\n';
      stop_all(children, options.grace_s);
      return 1;
    }
    std::cout << "[launch] started " << c.config.name() << " (" << c.config.kind() << ", pid " << c.pid << ")\n";
  }

  RemoteEnd remote_end(deployment, options);  // after the first spawns: see spawn()
  std::unique_ptr<LaunchBus> bus;
  try {
    bus = std::make_unique<LaunchBus>(deployment, options);
  } catch (const std::exception& e) {
    std::cout << "[launch] cannot announce on launch/events (" << e.what()
              << "): no standby takes over, `ajar swap` is not served\n";
  }
  auto announce = [&](uint8_t kind, const std::string& component, const std::string& other, const std::string& detail,
                      uint64_t request_id = 0, bool wait_acked = false) {
    if (bus) bus->announce(kind, component, other, detail, request_id, wait_acked);
  };
  for (const auto& c : children) announce(K::STARTED, c.config.name(), "", "pid " + std::to_string(c.pid));
  // A component whose standby runs here (deployment standby_for): its end is not the launch's.
  auto has_running_standby = [&](const std::string& name) {
    for (const auto& c : children) {
      if (c.config.standby_for() == name && c.pid > 0) return true;
    }
    return false;
  };
  const double duration = options.duration_s > 0 ? options.duration_s : deployment.duration_seconds();
  const auto end_at = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(duration));
  auto is_terminal = [&](const std::string& name) {
    for (const auto& u : deployment.until_exit_of()) if (u == name) return true;
    return false;
  };

  // `ajar swap FROM --with TO` (launch/control): TO, a deployment entry not running (a spare),
  // starts in FROM's place. SWAP is announced first and acknowledged by every reader, so the
  // lockstep world waits for TO from then on (and no longer for FROM), the monitor takes the
  // change of writers as planned; then TO starts and FROM is stopped (SIGTERM).
  auto handle_swap = [&](const ajar::msg::LaunchEvent& request) {
    const std::string from = request.name().to_string(), to = request.other().to_string();
    const uint64_t id = request.request_id();
    auto refuse = [&](const std::string& why) {
      std::cout << "[launch] swap " << from << " --with " << to << " refused: " << why << '\n';
      announce(K::SWAP_REFUSED, from, to, why, id);
    };
    const ajar::config::Component* from_c = nullptr;
    const ajar::config::Component* to_c = nullptr;
    for (const auto& comp : deployment.components()) {
      if (comp.name() == from) from_c = &comp;
      if (comp.name() == to) to_c = &comp;
    }
    if (from_c == nullptr) return refuse("no component '" + from + "' in " + options.deployment);
    if (!options.host.empty() && !from_c->host().empty() && from_c->host() != options.host) return;  // its host answers
    if (to_c == nullptr) return refuse("no component '" + to + "' in " + options.deployment + " (add it, spare: true)");
    if (to_c->host() != from_c->host()) return refuse("'" + to + "' is on host '" + to_c->host() + "', '" + from + "' on '" + from_c->host() + "'");
    if (is_terminal(from)) return refuse("'" + from + "' ends the run (until_exit_of): it cannot be swapped");
    if (to_c->external()) return refuse("'" + to + "' is external (started by a tool, not by the launch)");
    Child* running = nullptr;
    for (auto& c : children) {
      if (c.config.name() == to && c.pid > 0) return refuse("'" + to + "' is already running");
      if (c.config.name() == from && c.pid > 0 && !c.swapped_out) running = &c;
    }
    if (running == nullptr) return refuse("'" + from + "' is not running here");
    Child next;
    next.config = *to_c;
    const std::string exe = bin + "/ajar_" + to_c->kind();
    if (access(exe.c_str(), X_OK) != 0) return refuse("no executable " + exe + " for kind '" + to_c->kind() + "'");
    next.argv = {exe, "--deployment", deployment_path, "--component", to};
    if (options.domain >= 0) {
      next.argv.push_back("--domain");
      next.argv.push_back(std::to_string(options.domain));
    }
    for (const auto& a : to_c->args()) next.argv.push_back(a);
    announce(K::SWAP, from, to, "starting " + to + ", stopping " + from, id, true);
    running->swapped_out = true;
    kill(running->pid, SIGTERM);
    std::cout << "[launch] swap: stopping " << from << " (pid " << running->pid << ")\n";
    if (!spawn(next)) {
      std::cout << "[launch] swap: cannot start " << to << ": " << std::strerror(errno) << '\n';
      return;
    }
    std::cout << "[launch] swap: started " << to << " (" << to_c->kind() << ", pid " << next.pid << ") in place of " << from << '\n';
    announce(K::STARTED, to, from, "pid " + std::to_string(next.pid) + ", in place of " + from);
    children.push_back(std::move(next));
  };

  int result = 0;
  for (;;) {
    std::vector<pollfd> fds;
    for (auto& c : children) if (c.out_fd >= 0) fds.push_back({c.out_fd, POLLIN, 0});
    poll(fds.data(), fds.size(), 50);
    for (auto& c : children) drain(c);

    if (g_stop) { std::cout << "[launch] stopping (signal)\n"; break; }
    if (duration > 0 && Clock::now() >= end_at) { std::cout << "[launch] stopping (duration " << duration << " s)\n"; break; }
    if (const std::string who = remote_end.ended(); !who.empty()) {
      std::cout << "[launch] " << who << " has ended (until_exit_of): stopping\n";
      break;
    }

    bool failed = false, ended = false;
    for (auto& c : children) {
      if (c.restart_pending && Clock::now() >= c.restart_at) {
        c.restart_pending = false;
        if (spawn(c)) {
          std::cout << "[launch] restarted " << c.config.name() << " (pid " << c.pid << ", restart " << c.restarts << ")\n";
          announce(K::STARTED, c.config.name(), "", "pid " + std::to_string(c.pid) + ", restart " + std::to_string(c.restarts));
        }
      }
      if (c.pid <= 0) continue;
      int status = 0;
      if (waitpid(c.pid, &status, WNOHANG) != c.pid) continue;
      drain(c);
      c.pid = -1;
      const bool ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
      std::cout << "[launch] " << c.config.name() << " " << describe(status) << '\n';
      // First of all: a standby takes over on this (standby.hpp), the world may go on.
      announce(K::EXITED, c.config.name(), "", c.swapped_out ? "swapped out, " + describe(status) : describe(status));
      if (c.swapped_out) {
        c.finished = true;
        continue;
      }
      const auto& policy = c.config.restart();
      const bool wants_restart = policy.mode() == ajar::config::RestartPolicy::ALWAYS ||
                                 (policy.mode() == ajar::config::RestartPolicy::ON_FAILURE && !ok);
      const bool may_restart = policy.max_restarts() == 0 || c.restarts < policy.max_restarts();
      // An until_exit_of component that exits (any code) ends the run with its code; one that
      // dies from a signal (a crash, kill -9) did not end the run, so its restart policy applies.
      const bool crashed = WIFSIGNALED(status);
      if (wants_restart && !may_restart) {
        std::cout << "[launch] " << c.config.name() << ": its " << policy.max_restarts()
                  << " restart(s) are used up (restart policy): not restarted\n";
      }
      if (is_terminal(c.config.name()) && !(crashed && wants_restart && may_restart)) {
        result = WIFEXITED(status) ? WEXITSTATUS(status) : 1;
        ended = true;
        break;
      }
      if (wants_restart && may_restart) {
        ++c.restarts;
        c.restart_pending = true;
        c.restart_at = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(policy.backoff_seconds()));
        std::cout << "[launch] " << c.config.name() << ": restart " << c.restarts;
        if (policy.max_restarts() > 0) std::cout << " of " << policy.max_restarts();
        std::cout << " in " << policy.backoff_seconds() << " s (restart policy)\n";
        continue;
      }
      c.finished = true;
      if (!ok && has_running_standby(c.config.name())) {
        std::cout << "[launch] " << c.config.name() << " failed; its standby takes over (standby_for)\n";
        continue;
      }
      if (!ok && !c.config.optional()) {
        std::cout << "[launch] required component " << c.config.name() << " failed: stopping all\n";
        result = 1;
        failed = true;
        break;
      }
    }
    if (failed || ended) break;
    for (ajar::msg::LaunchEvent request; bus && bus->next_request(request);) handle_swap(request);
    bool all_done = true;
    for (auto& c : children) all_done &= c.finished;
    if (all_done) { std::cout << "[launch] every component has ended\n"; break; }
  }
  stop_all(children, options.grace_s);
  return result;
}

}  // namespace ajar::cli
