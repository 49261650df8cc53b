// Every DDS domain the tests use, in one place (DDS domains 0-232 on Fast DDS's default ports).
// Tests run in parallel (`ctest -j`): two that share a domain hear each other's samples, which
// once broke CI. So a test takes its domain from here, never a literal, and claims it while it
// runs (claim_domain): a second process that claims the same domain at the same time fails at
// once, naming the domain, instead of failing later in a way that looks like a bug.
// Deployment files under tests/integration/data/ carry their domain_id as a literal: it must be
// the one named here for that test (domains_registry_test checks every file against this table).
#pragma once

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <array>
#include <cstdint>
#include <string>
#include <string_view>

namespace ajar::test::domain {

struct Entry {
  std::string_view name;
  int id;
};

// Named entries. A range (e2e cases) reserves `count` domains from `id`.
inline constexpr int kLockstepQuiet = 88;   // lockstep_determinism_test, first run
inline constexpr int kLockstepLoaded = 89;  // lockstep_determinism_test, run under stress-ng
inline constexpr int kSimDeployment = 90;   // deployments/sim.pbtxt as a CTest case
inline constexpr int kE2eFirst = 100;       // e2e_door_test: one domain per case, 100-139
inline constexpr int kE2eCount = 40;

inline constexpr std::array<Entry, 4> kEntries{{
    {"lockstep_determinism quiet", kLockstepQuiet},
    {"lockstep_determinism loaded", kLockstepLoaded},
    {"sim deployment", kSimDeployment},
    {"e2e (first of 40)", kE2eFirst},
}};

constexpr bool all_distinct() {
  for (size_t i = 0; i < kEntries.size(); ++i) {
    for (size_t j = i + 1; j < kEntries.size(); ++j) {
      if (kEntries[i].id == kEntries[j].id) return false;
    }
    // Nothing may fall inside the e2e range but the range itself.
    if (kEntries[i].id != kE2eFirst && kEntries[i].id >= kE2eFirst && kEntries[i].id < kE2eFirst + kE2eCount) return false;
  }
  return true;
}
static_assert(all_distinct(), "two tests share a DDS domain in tests/support/domains.hpp");

/// Holds domain `id` for this process (an exclusive lock on /tmp/ajar_test_domain_<id>.lock, freed
/// when the process ends, even by a crash). ok() is false when another process holds it.
class Claim {
 public:
  explicit Claim(int id) : id_(id) {
    const std::string path = "/tmp/ajar_test_domain_" + std::to_string(id) + ".lock";
    fd_ = ::open(path.c_str(), O_CREAT | O_RDWR | O_CLOEXEC, 0666);
    ok_ = fd_ >= 0 && ::flock(fd_, LOCK_EX | LOCK_NB) == 0;
  }
  ~Claim() {
    if (fd_ >= 0) ::close(fd_);
  }
  Claim(const Claim&) = delete;
  Claim& operator=(const Claim&) = delete;
  bool ok() const { return ok_; }
  std::string error() const {
    return "DDS domain " + std::to_string(id_) + " is in use by another test running now: give this test " +
           "its own domain in tests/support/domains.hpp";
  }

 private:
  int id_;
  int fd_ = -1;
  bool ok_ = false;
};

}  // namespace ajar::test::domain
