// Hosts made as network namespaces on this machine, for the distributed tests (issue 15): a thin
// RAII wrapper of tests/integration/netns_hosts.sh (which says how they are wired). The
// namespaces are deleted when the object goes, also when an assertion failed; a crash leaves them
// to the next run, which deletes every namespace of its prefix before making its own.
#pragma once

#include <fcntl.h>
#include <sched.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

#include "../support/process.hpp"

namespace ajar::test {

class NetnsHosts {
 public:
  /// Hosts `hosts` (host i at `subnet`.i) in namespaces `prefix`<host>. ok() false with error()
  /// saying why when they cannot be made (not root, no iproute2, no namespaces in a container).
  NetnsHosts(std::string prefix, std::string subnet, std::vector<std::string> hosts, bool multicast)
      : prefix_(std::move(prefix)), hosts_(std::move(hosts)) {
    std::string cmd = script() + " up " + prefix_ + " " + subnet + (multicast ? "" : " --no-multicast");
    for (const auto& h : hosts_) cmd += " " + h;
    const CommandResult r = run_command(cmd, 60);
    ok_ = r.exit_code == 0;
    if (!ok_) error_ = "cannot make the hosts as network namespaces (" + cmd + "): " + r.output;
  }
  ~NetnsHosts() { run_command(script() + " down " + prefix_, 60); }
  NetnsHosts(const NetnsHosts&) = delete;
  NetnsHosts& operator=(const NetnsHosts&) = delete;

  bool ok() const { return ok_; }
  const std::string& error() const { return error_; }
  std::string ns(const std::string& host) const { return prefix_ + host; }

  /// Moves the calling thread (and every thread it starts later, e.g. Fast DDS's) into `host`'s
  /// namespace. Call before this process makes any DDS participant. Empty string on success.
  std::string enter(const std::string& host) const {
    const std::string path = "/run/netns/" + ns(host);
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) return "cannot open " + path + ": " + std::strerror(errno);
    const int r = ::setns(fd, CLONE_NEWNET);
    const int err = errno;
    ::close(fd);
    return r == 0 ? "" : "setns(" + path + ") failed: " + std::strerror(err);
  }

  /// argv that runs `command` on `host`, its output to `log` (sh execs ip, which execs the
  /// command: the child's pid is the command's, so SIGTERM reaches it).
  std::vector<std::string> exec_on(const std::string& host, const std::vector<std::string>& command,
                                   const std::string& log) const {
    std::string line = "exec ip netns exec " + ns(host);
    for (const auto& a : command) line += " '" + a + "'";
    line += " > '" + log + "' 2>&1";
    return {"/bin/sh", "-c", line};
  }

  /// Pulls `host`'s cable (its bridge port down; netns_hosts.sh cut) or plugs it in again
  /// (restore). Empty string on success, else what the script said.
  std::string cut(const std::string& host) const { return link(host, "cut"); }
  std::string restore(const std::string& host) const { return link(host, "restore"); }

  struct LinkBytes {
    uint64_t rx = 0, tx = 0;
  };
  /// What went through `host`'s eth0 (its veth link to the bridge) since it was made.
  LinkBytes link_bytes(const std::string& host) const {
    const CommandResult r = run_command("ip netns exec " + ns(host) + " cat /proc/net/dev", 10);
    std::istringstream in(r.output);
    std::string line;
    LinkBytes b;
    while (std::getline(in, line)) {
      const auto colon = line.find(':');
      if (colon == std::string::npos || line.substr(0, colon).find("eth0") == std::string::npos) continue;
      std::istringstream fields(line.substr(colon + 1));
      uint64_t v[9] = {};
      for (auto& x : v) fields >> x;
      b.rx = v[0];  // /proc/net/dev: rx bytes packets errs drop fifo frame compressed multicast, tx bytes ...
      b.tx = v[8];
    }
    return b;
  }

  /// IPv4 multicast packets `host` has received (IpExt InMcastPkts of /proc/net/netstat): Fast
  /// DDS's simple discovery sends thousands in a run; without multicast only the host's own few
  /// IGMP reports are counted.
  uint64_t multicast_received(const std::string& host) const {
    const CommandResult r = run_command("ip netns exec " + ns(host) + " cat /proc/net/netstat", 10);
    std::istringstream in(r.output);
    std::string names, values;
    while (std::getline(in, names)) {
      if (names.rfind("IpExt:", 0) != 0 || !std::getline(in, values)) continue;
      std::istringstream n(names), v(values);
      std::string name, value;
      while (n >> name && v >> value) {
        if (name == "InMcastPkts") return std::stoull(value);
      }
    }
    return UINT64_MAX;  // not found: fails any "few" assertion, says so in the printed figure
  }

 private:
  std::string link(const std::string& host, const char* verb) const {
    const CommandResult r = run_command(script() + " " + verb + " " + prefix_ + " " + host, 10);
    return r.exit_code == 0 ? "" : std::string(verb) + " " + host + " failed: " + r.output;
  }
  static std::string script() { return source_dir() + "/tests/integration/netns_hosts.sh"; }
  std::string prefix_;
  std::vector<std::string> hosts_;
  bool ok_ = false;
  std::string error_;
};

}  // namespace ajar::test
