// Door-opening patterns with prior knowledge kept in the knowledge base (seed 002 II-B.2): the
// variants are ordered as BuiltinPatterns orders them, starting from the counts of what worked
// for the handle type in earlier tasks (PriorKnowledge in idl/config/knowledge_base.proto), and
// every attempt updates those counts and writes the file back, so the next task (or the next
// run of the robot) tries first what worked before.
//
// The file is the knowledge base perception reads its templates from (`ajar kb build`); the
// planner only changes `types[].prior` and keeps everything else as it was read. Writes go to a
// temporary file renamed over the old one, so a crash never leaves half a knowledge base.
#pragma once

#include <string>

#include "ajar/planner/pattern.hpp"
#include "config/knowledge_base.pb.h"

namespace ajar::planner {

class KnowledgeBasePatterns : public PatternSource {
 public:
  // Reads `path` (protobuf binary KnowledgeBase). A missing file is an empty knowledge base that
  // is created on the first update; an unreadable or corrupt one is an error (`error` says why)
  // and nothing is ever written over it.
  static std::unique_ptr<KnowledgeBasePatterns> open(const std::string& path, std::string& error);

  std::vector<Variant> variants(HandleType type, Direction requested, const DoorView& door) const override;
  void record(HandleType type, const Variant& v, bool success) override;

  const ajar::config::KnowledgeBase& knowledge() const { return kb_; }
  bool existed() const { return existed_; }
  // The last write error (empty when the last update was saved); cleared by reading it.
  std::string take_save_error();

 private:
  KnowledgeBasePatterns(std::string path, ajar::config::KnowledgeBase kb, bool existed);
  ajar::config::HandleTypeKnowledge& entry(HandleType type);
  void refresh_prior();
  bool save(std::string& error) const;

  std::string path_;
  ajar::config::KnowledgeBase kb_;
  bool existed_ = false;
  BuiltinPatterns order_;  // the ordering rules, fed with the counts of kb_
  std::string save_error_;
};

}  // namespace ajar::planner
