#include "ajar/planner/knowledge_patterns.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>

namespace ajar::planner {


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

// BuiltinPatterns scores a direction and a side of a direction (PriorKey); the knowledge base
// counts successes per direction and per turning sense (failures are not per direction, so they
// do not reorder). The file names handle types and directions by their words (types.hpp,
// vocabulary.hpp); an entry whose handle type is not one of ajar's is kept but not used.
void KnowledgeBasePatterns::refresh_prior() {
  std::map<PriorKey, int> prior;
  for (const auto& t : kb_.types()) {
    const HandleType type = parse_handle_type(t.handle_type());
    if (type == HandleType::kUnknown && t.handle_type() != to_string(HandleType::kUnknown)) continue;
    const auto& p = t.prior();
    int push = static_cast<int>(p.push_successes());
    int pull = static_cast<int>(p.pull_successes());
    // The last success breaks a tie.
    Direction last = Direction::kAuto;
    if (p.push_successes() == p.pull_successes() && task::parse(p.last_successful_direction(), last)) {
      if (last == Direction::kPush) push += 1;
      if (last == Direction::kPull) pull += 1;
    }
    prior[{type, Direction::kPush, std::nullopt}] = push;
    prior[{type, Direction::kPull, std::nullopt}] = pull;
    for (Direction d : {Direction::kPush, Direction::kPull}) {
      prior[{type, d, Side::kCounterClockwise}] = static_cast<int>(p.rotate_counterclockwise_successes());
      prior[{type, d, Side::kClockwise}] = static_cast<int>(p.rotate_clockwise_successes());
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
    p.set_last_successful_direction(task::to_string(v.direction));
    if (v.side == Side::kCounterClockwise)
      p.set_rotate_counterclockwise_successes(p.rotate_counterclockwise_successes() + 1);
    if (v.side == Side::kClockwise) p.set_rotate_clockwise_successes(p.rotate_clockwise_successes() + 1);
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
