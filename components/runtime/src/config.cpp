#include "ajar/runtime/config.hpp"

#include <google/protobuf/io/tokenizer.h>
#include <google/protobuf/text_format.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "ajar/runtime/network.hpp"

namespace ajar::runtime {
namespace {

class CollectingErrors final : public google::protobuf::io::ErrorCollector {
 public:
  explicit CollectingErrors(std::string path) : path_(std::move(path)) {}
  void AddError(int line, google::protobuf::io::ColumnNumber column, const std::string& message) override {
    add("error", line, column, message);
  }
  void AddWarning(int line, google::protobuf::io::ColumnNumber column, const std::string& message) override {
    add("warning", line, column, message);
  }
  std::string text() const { return out_.str(); }

 private:
  void add(const char* what, int line, int column, const std::string& message) {
    // protobuf reports an unknown field just past its name: point at the name itself, where the
    // typo is.
    const std::string marker = "no field named \"";
    if (const auto at = message.find(marker); at != std::string::npos) {
      const auto start = at + marker.size();
      const auto end = message.find('"', start);
      if (end != std::string::npos && column >= static_cast<int>(end - start)) column -= static_cast<int>(end - start);
    }
    // protobuf counts lines and columns from 0; editors and compilers from 1.
    out_ << path_ << ':' << line + 1 << ':' << column + 1 << ": " << what << ": " << message << '\n';
  }
  std::string path_;
  std::ostringstream out_;
};

}  // namespace

void load_text_proto(const std::string& path, google::protobuf::Message& message) {
  std::ifstream in(path);
  if (!in) {
    throw ConfigError(path + ": cannot open file (check the path; relative paths are resolved "
                      "against the working directory or the deployment file)");
  }
  std::stringstream buffer;
  buffer << in.rdbuf();
  parse_text_proto(buffer.str(), path, message);
}

void parse_text_proto(const std::string& text, const std::string& path, google::protobuf::Message& message) {
  CollectingErrors errors(path);
  google::protobuf::TextFormat::Parser parser;
  parser.RecordErrorsTo(&errors);
  if (!parser.ParseFromString(text, &message)) {
    throw ConfigError(errors.text().empty() ? path + ": parse error" : errors.text());
  }
}

ajar::config::Deployment load_deployment(const std::string& path) {
  ajar::config::Deployment d;
  load_text_proto(path, d);
  check_deployment(d, path);
  return d;
}

void check_deployment(const ajar::config::Deployment& d, const std::string& path) {
  std::set<std::string> names;
  std::set<std::string> hosts;
  for (const auto& h : d.hosts()) hosts.insert(h.name());
  for (int i = 0; i < d.components_size(); ++i) {
    const auto& c = d.components(i);
    const std::string where = path + ": component #" + std::to_string(i + 1);
    if (c.name().empty()) throw ConfigError(where + ": has no name (add name: \"...\")");
    if (c.kind().empty()) throw ConfigError(where + " '" + c.name() + "': has no kind (add kind: \"...\")");
    if (!names.insert(c.name()).second) throw ConfigError(where + ": duplicate name '" + c.name() + "'");
    if (!c.host().empty() && !hosts.count(c.host())) {
      throw ConfigError(where + " '" + c.name() + "': host '" + c.host() + "' is not in hosts { }");
    }
  }
  for (const auto& u : d.until_exit_of()) {
    if (!names.count(u)) throw ConfigError(path + ": until_exit_of names unknown component '" + u + "'");
    for (const auto& c : d.components()) {
      if (c.name() == u && c.spare()) {
        throw ConfigError(path + ": until_exit_of names '" + u + "', a spare (not started by the launch): the run would never end");
      }
    }
  }
  for (const auto& c : d.components()) {
    if (c.spare() && c.external()) {
      throw ConfigError(path + ": component '" + c.name() + "' is spare and external: a spare is started by `ajar swap`, "
                        "an external one by a tool; give it one of the two");
    }
  }
  // A standby (standby_for) takes over by outranking its primary: same kind, a primary that is not
  // itself a standby, and a lower strength, or the two would both be owners.
  for (int i = 0; i < d.components_size(); ++i) {
    const auto& c = d.components(i);
    if (c.standby_for().empty()) continue;
    const std::string where = path + ": component #" + std::to_string(i + 1) + " '" + c.name() + "': standby_for '" +
                              c.standby_for() + "'";
    const ajar::config::Component* primary = nullptr;
    for (const auto& p : d.components()) if (p.name() == c.standby_for()) primary = &p;
    if (primary == nullptr) throw ConfigError(where + " is not a component of the deployment");
    if (primary->name() == c.name()) throw ConfigError(where + ": a component cannot be its own standby");
    if (primary->kind() != c.kind()) {
      throw ConfigError(where + " is of kind '" + primary->kind() + "', this one of kind '" + c.kind() +
                        "': a standby runs the same binary as its primary");
    }
    if (!primary->standby_for().empty()) throw ConfigError(where + " is itself a standby (one level of standby only)");
    if (c.ownership_strength() >= primary->ownership_strength()) {
      throw ConfigError(where + ": ownership_strength " + std::to_string(c.ownership_strength()) +
                        " must be lower than its primary's (" + std::to_string(primary->ownership_strength()) +
                        "); give the primary e.g. ownership_strength: 10 and the standby 5");
    }
    if (c.spare() || primary->spare()) throw ConfigError(where + ": a standby and its primary run from the start (not spare)");
  }
  check_network(d, path);
}

const ajar::config::Component& find_component(const ajar::config::Deployment& deployment,
                                              const std::string& name, const std::string& path) {
  std::string known;
  for (const auto& c : deployment.components()) {
    if (c.name() == name) return c;
    known += (known.empty() ? "" : ", ") + c.name();
  }
  throw ConfigError(path + ": no component named '" + name + "' (components: " + known + ")");
}

std::string resolve_relative_to(const std::string& file, const std::string& relative) {
  namespace fs = std::filesystem;
  if (relative.empty()) return relative;
  fs::path r(relative);
  if (r.is_absolute()) return relative;
  return (fs::path(file).parent_path() / r).lexically_normal().string();
}

}  // namespace ajar::runtime
