#include "ajar/planner/knowledge_patterns.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>

namespace ajar::planner {

namespace {

// Names of the sides as BuiltinPatterns makes them, for the knob's turning sense.
constexpr const char* kCcw = "ccw";
constexpr const char* kCw = "cw";

std::string side_of(const Variant& v) {
  const auto slash = v.name.find('/');
  return slash == std::string::npos ? "" : v.name.substr(slash + 1);
}

}  // namespace

std::unique_ptr<KnowledgeBasePatterns> KnowledgeBasePatterns::open(const std::string& path, std::string& error) {
  ajar::config::KnowledgeBase kb;
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) {
    kb.set_version(1);
    kb.set_generator("planner (prior knowledge only)");
    return std::unique_ptr<KnowledgeBasePatterns>(new KnowledgeBasePatterns(path, std::move(kb), false));
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    error = "knowledge base '" + path + "' cannot be opened for reading: check its permissions";
    return nullptr;
  }
  if (!kb.ParseFromIstream(&in)) {
    error = "knowledge base '" + path + "' is not a KnowledgeBase protobuf binary (idl/config/knowledge_base.proto): "
            "rebuild it with `ajar kb build`, or point knowledge_base at a new file to start empty";
    return nullptr;
  }
  return std::unique_ptr<KnowledgeBasePatterns>(new KnowledgeBasePatterns(path, std::move(kb), true));
}

KnowledgeBasePatterns::KnowledgeBasePatterns(std::string path, ajar::config::KnowledgeBase kb, bool existed)
    : path_(std::move(path)), kb_(std::move(kb)), existed_(existed) {
  refresh_prior();
}

ajar::config::HandleTypeKnowledge& KnowledgeBasePatterns::entry(HandleType type) {
  const std::string name = to_string(type);
  for (auto& t : *kb_.mutable_types())
    if (t.handle_type() == name) return t;
  auto* t = kb_.add_types();
  t->set_handle_type(name);
  return *t;
}

// BuiltinPatterns scores "type/direction" and "type/direction/<direction>/<side>"; the knowledge
// base counts successes per direction and per turning sense (failures are not per direction, so
// they do not reorder).
void KnowledgeBasePatterns::refresh_prior() {
  std::map<std::string, int> prior;
  for (const auto& t : kb_.types()) {
    const std::string& n = t.handle_type();
    const auto& p = t.prior();
    prior[n + "/push"] = static_cast<int>(p.push_successes());
    prior[n + "/pull"] = static_cast<int>(p.pull_successes());
    // The last success breaks a tie.
    if (p.push_successes() == p.pull_successes() && !p.last_successful_direction().empty()) {
      if (p.last_successful_direction() == "push") prior[n + "/push"] += 1;
      if (p.last_successful_direction() == "pull") prior[n + "/pull"] += 1;
    }
    for (const char* d : {"push", "pull"}) {
      const std::string key = n + "/" + d + "/" + d + "/";
      prior[key + kCcw] = static_cast<int>(p.rotate_counterclockwise_successes());
      prior[key + kCw] = static_cast<int>(p.rotate_clockwise_successes());
    }
  }
  order_.set_prior(std::move(prior));
}

std::vector<Variant> KnowledgeBasePatterns::variants(HandleType type, Direction requested,
                                                     const DoorView& door) const {
  return order_.variants(type, requested, door);
}

void KnowledgeBasePatterns::record(HandleType type, const Variant& v, bool success) {
  auto& p = *entry(type).mutable_prior();
  if (success) {
    const bool push = v.direction == Direction::kPush;
    if (push) p.set_push_successes(p.push_successes() + 1);
    else p.set_pull_successes(p.pull_successes() + 1);
    p.set_last_successful_direction(push ? "push" : "pull");
    const std::string side = side_of(v);
    if (side == kCcw) p.set_rotate_counterclockwise_successes(p.rotate_counterclockwise_successes() + 1);
    if (side == kCw) p.set_rotate_clockwise_successes(p.rotate_clockwise_successes() + 1);
  } else {
    p.set_failures(p.failures() + 1);
  }
  refresh_prior();
  std::string error;
  save_error_ = save(error) ? "" : error;
}

bool KnowledgeBasePatterns::save(std::string& error) const {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path target(path_);
  if (target.has_parent_path()) fs::create_directories(target.parent_path(), ec);
  const std::string tmp = path_ + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out || !kb_.SerializeToOstream(&out) || !out.flush()) {
      error = "cannot write the knowledge base to '" + tmp + "': the prior knowledge of this attempt is kept "
              "in memory only (check the folder exists and is writable)";
      return false;
    }
  }
  fs::rename(tmp, target, ec);
  if (ec) {
    error = "cannot replace '" + path_ + "' with '" + tmp + "': " + ec.message();
    return false;
  }
  return true;
}

std::string KnowledgeBasePatterns::take_save_error() {
  std::string e;
  e.swap(save_error_);
  return e;
}

}  // namespace ajar::planner
