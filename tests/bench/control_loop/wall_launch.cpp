#include "wall_launch.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <climits>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <vector>

extern char** environ;

namespace ajar::bench::control_loop {
namespace {

std::string directory_of(const std::string& path) {
  char buf[PATH_MAX];
  const std::string abs = realpath(path.c_str(), buf) != nullptr ? std::string(buf) : path;
  return abs.substr(0, abs.find_last_of('/'));
}

void replace_once(std::string& text, const std::string& from, const std::string& to, const std::string& file) {
  const auto at = text.find(from);
  if (at == std::string::npos) throw std::runtime_error(file + ": no `" + from + "` to change into `" + to + "`");
  text.replace(at, from.size(), to);
}

}  // namespace

std::string wall_time_variant(const std::string& deployment, bool kinect_off) {
  std::ifstream in(deployment);
  if (!in) throw std::runtime_error("cannot read " + deployment + " (run from the source root, or pass --source-root)");
  std::stringstream buf;
  buf << in.rdbuf();
  std::string text = buf.str();
  replace_once(text, "clock: CLOCK_SIM", "clock: CLOCK_WALL", deployment);
  replace_once(text, "lockstep: true", kinect_off ? "lockstep: false overrides { kinect_rate_hz: -1 }" : "lockstep: false",
               deployment);
  // Every quoted file name (world, robot, QoS file) is relative to the deployment's directory.
  const std::string dir = directory_of(deployment);
  std::string out;
  size_t pos = 0;
  while (true) {
    const size_t open = text.find('"', pos);
    if (open == std::string::npos) break;
    const size_t close = text.find('"', open + 1);
    if (close == std::string::npos) break;
    std::string value = text.substr(open + 1, close - open - 1);
    const bool is_file = value.size() > 4 && value[0] != '/' &&
                         (value.rfind(".pbtxt") == value.size() - 6 || value.rfind(".xml") == value.size() - 4) &&
                         ::access((dir + "/" + value).c_str(), R_OK) == 0;
    out += text.substr(pos, open + 1 - pos);
    out += is_file ? dir + "/" + value : value;
    out += '"';
    pos = close + 1;
  }
  out += text.substr(pos);
  return out;
}

Launch::Launch(const std::string& ajar, const std::string& file, int domain, const std::string& log, int rt_priority) {
  std::vector<std::string> args;
  if (rt_priority > 0) args = {"/usr/bin/chrt", "-f", std::to_string(rt_priority)};
  for (const std::string& a : {ajar, std::string("launch"), file, std::string("--domain"), std::to_string(domain)}) {
    args.push_back(a);
  }
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t files;
  posix_spawn_file_actions_init(&files);
  posix_spawn_file_actions_addopen(&files, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  posix_spawn_file_actions_adddup2(&files, STDOUT_FILENO, STDERR_FILENO);
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETPGROUP);
  posix_spawnattr_setpgroup(&attr, 0);
  const int rc = posix_spawn(&pid_, argv[0], &files, &attr, argv.data(), environ);
  posix_spawnattr_destroy(&attr);
  posix_spawn_file_actions_destroy(&files);
  if (rc != 0) throw std::runtime_error("cannot start " + args[0] + " (build ajar: cmake --build build --target ajar)");
}

bool Launch::running() {
  if (exited_ || pid_ <= 0) return false;
  int status = 0;
  if (waitpid(pid_, &status, WNOHANG) == pid_) {
    exited_ = true;
    status_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  }
  return !exited_;
}

void Launch::stop() {
  if (!running()) return;
  kill(pid_, SIGINT);
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (running() && std::chrono::steady_clock::now() < until) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));  // polling a child's exit
  }
  if (running()) {
    kill(-pid_, SIGKILL);  // its process group: the launch and the components it started
    int status = 0;
    waitpid(pid_, &status, 0);
    exited_ = true;
    status_ = 128 + SIGKILL;
  }
}

}  // namespace ajar::bench::control_loop
