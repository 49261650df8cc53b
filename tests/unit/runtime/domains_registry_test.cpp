// tests/support/domains.hpp against the tree: every deployment file under tests/integration/data/
// (listed at run time) carries a registered domain_id (the one of the entry naming the file), no
// two share one unless the registry gives them to the same test, the scripts' --domain values are registered; and Claim itself (one
// holder at a time, in this process or another, free again once the holder is gone).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "../../support/domains.hpp"
#include "../../support/process.hpp"

namespace {

namespace fs = std::filesystem;
namespace domain = ajar::test::domain;

std::string read(const fs::path& p) {
  std::ifstream f(p);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

// The domain_id values of a protobuf text file, comments skipped.
std::vector<int> domain_ids(const std::string& text) {
  std::vector<int> ids;
  static const std::regex re(R"(^\s*domain_id\s*:\s*(\d+)\b)");
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    std::smatch m;
    if (std::regex_search(line, m, re)) ids.push_back(std::stoi(m[1]));
  }
  return ids;
}

const domain::Entry* entry_naming(const std::string& file) {
  for (const auto& e : domain::kEntries) {
    if (e.data_file == file) return &e;
  }
  return nullptr;
}

fs::path data_dir() { return fs::path(ajar::test::source_dir()) / "tests/integration/data"; }

TEST(DomainsRegistry, TableHasNoOverlapAndEveryDomainFindsItsEntry) {
  EXPECT_TRUE(domain::all_distinct());
  std::set<std::string_view> names;
  for (const auto& e : domain::kEntries) {
    EXPECT_TRUE(names.insert(e.name).second) << "two entries named " << e.name;
    EXPECT_GE(e.id, 0) << e.name;
    EXPECT_LE(e.id + e.count - 1, domain::kMaxDomain) << e.name;
    for (int id = e.id; id < e.id + e.count; ++id) {
      ASSERT_NE(domain::find(id), nullptr) << id;
      EXPECT_EQ(domain::find(id)->name, e.name) << id;
    }
  }
  EXPECT_EQ(domain::find(domain::kE2eFirst + domain::kE2eCount), nullptr);
}

TEST(DomainsRegistry, EveryDataFileHasARegisteredDomainOfItsOwnTest) {
  ASSERT_TRUE(fs::is_directory(data_dir())) << data_dir();
  std::map<int, std::vector<std::pair<std::string, const domain::Entry*>>> by_domain;
  int files = 0;
  for (const auto& de : fs::directory_iterator(data_dir())) {
    if (de.path().extension() != ".pbtxt") continue;
    ++files;
    const std::string file = de.path().filename().string();
    const std::vector<int> ids = domain_ids(read(de.path()));
    ASSERT_EQ(ids.size(), 1u) << file << ": one domain_id line expected (Fast DDS would use 0 without one)";
    const int id = ids.front();
    const domain::Entry* owner = domain::find(id);
    ASSERT_NE(owner, nullptr) << file << ": domain_id " << id
                              << " is in no entry of tests/support/domains.hpp: add one for its test";
    // A file the registry names must carry that entry's domain, not another's.
    const domain::Entry* named = entry_naming(file);
    // A file no entry names may only sit in a range (a test's own domains, one per case).
    EXPECT_TRUE(named != nullptr || owner->count > 1)
        << file << ": domain_id " << id << " is " << owner->name << "'s (" << owner->test
        << "), and no entry of tests/support/domains.hpp names this file: give its test its own entry";
    if (named != nullptr) {
      EXPECT_TRUE(id >= named->id && id < named->id + named->count)
          << file << ": domain_id " << id << ", but tests/support/domains.hpp gives it " << named->name << " ("
          << named->id << ")";
    }
    by_domain[id].push_back({file, named != nullptr ? named : owner});
  }
  EXPECT_GT(files, 0) << "no .pbtxt under " << data_dir();
  for (const auto& [id, users] : by_domain) {
    for (const auto& [file, e] : users) {
      EXPECT_EQ(e->test, users.front().second->test)
          << "domain " << id << " is in " << users.front().first << " (" << users.front().second->test << ") and "
          << file << " (" << e->test << "): tests running at once would hear each other";
    }
  }
  // And every file the registry names is there (a renamed file is renamed in the registry too).
  for (const auto& e : domain::kEntries) {
    if (!e.data_file.empty()) {
      EXPECT_TRUE(fs::exists(data_dir() / std::string(e.data_file))) << e.name << ": " << e.data_file << " missing";
    }
  }
}

// Scripts cannot include the header either: the --domain they pass is the registry's.
TEST(DomainsRegistry, ScriptDomainsAreTheRegistrys) {
  const std::map<std::string, int> expected = {
      {"hw_emulators/traces/regenerate.sh", domain::kTraceWorldGolden},
      {"tests/bench/bridge_forwarding.sh", domain::kBridgeBench},
      {"tests/bench/bench_deployment_resources.py", domain::kBenchDeploymentResources},
  };
  static const std::regex re(R"(--domain\s+(\d+))");
  for (const auto& [rel, want] : expected) {
    const fs::path p = fs::path(ajar::test::source_dir()) / rel;
    ASSERT_TRUE(fs::exists(p)) << p;
    const std::string text = read(p);
    int found = 0;
    for (std::sregex_iterator it(text.begin(), text.end(), re), end; it != end; ++it) {
      ++found;
      EXPECT_EQ(std::stoi((*it)[1]), want) << rel << " passes --domain " << (*it)[1];
    }
    EXPECT_GT(found, 0) << rel << ": no --domain N found";
  }
}

TEST(DomainsClaim, OneHolderAtATimeEvenInOneProcess) {
  // flock's lock belongs to the open file description: each Claim opens the file anew, so a second
  // Claim in the same process is refused (LOCK_NB) while the first lives.
  {
    domain::Claim first(domain::kRegistryClaim);
    ASSERT_TRUE(first.ok()) << first.error();
    EXPECT_EQ(first.id(), domain::kRegistryClaim);
    domain::Claim second(domain::kRegistryClaim);
    EXPECT_FALSE(second.ok());
    EXPECT_NE(second.error().find("DDS domain " + std::to_string(domain::kRegistryClaim) + " is in use"),
              std::string::npos)
        << second.error();
    // So is another process.
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      domain::Claim child(domain::kRegistryClaim);
      ::_exit(child.ok() ? 0 : 3);
    }
    int status = 0;
    ASSERT_EQ(::waitpid(pid, &status, 0), pid);
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 3) << "another process claimed a held domain";
  }
  // The first is gone: free again.
  domain::Claim again(domain::kRegistryClaim);
  EXPECT_TRUE(again.ok()) << again.error();
}

}  // namespace
