// `ajar trace info | cat | check`: reading traces without DDS.
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <iomanip>
#include <map>
#include <sstream>

#include "ajar/trace/cli.hpp"
#include "ajar/trace/mcap_reader.hpp"
#include "ajar/trace/qos_yaml.hpp"
#include "ajar/trace/sample_json.hpp"
#include "ajar/trace/topic_names.hpp"

namespace ajar::trace {
namespace {

std::string bytes_text(uint64_t n) {
  char buf[32];
  if (n >= (1u << 20)) std::snprintf(buf, sizeof(buf), "%.1f MiB", n / 1048576.0);
  else if (n >= 1024) std::snprintf(buf, sizeof(buf), "%.1f KiB", n / 1024.0);
  else std::snprintf(buf, sizeof(buf), "%" PRIu64 " B", n);
  return buf;
}

std::string time_text(uint64_t ns) {
  const time_t s = static_cast<time_t>(ns / 1000000000ull);
  char buf[64];
  if (s > 946684800) {  // after 2000: a wall-clock time
    std::tm tm{};
    gmtime_r(&s, &tm);
    std::strftime(buf, sizeof(buf), "%Y-%m-%d %H:%M:%S", &tm);
    char out[96];
    std::snprintf(out, sizeof(out), "%s.%03u UTC", buf, static_cast<unsigned>((ns / 1000000) % 1000));
    return out;
  }
  std::snprintf(buf, sizeof(buf), "%.3f s", ns * 1e-9);  // sim time
  return buf;
}

std::string qos_text(const Channel& ch) {
  auto it = ch.metadata.find("offered_qos_profiles");
  if (it == ch.metadata.end()) return "";
  try {
    auto profiles = qos_from_yaml(it->second);
    if (profiles.empty()) return "";
    const OfferedQos& q = profiles.front();
    std::ostringstream o;
    o << (q.reliable ? "reliable" : "best effort") << ", " << (q.transient_local ? "transient local" : "volatile");
    if (q.deadline_s > 0) o << ", deadline " << q.deadline_s << " s";
    if (q.exclusive) o << ", exclusive " << q.strength;
    if (q.data_sharing) o << ", data sharing";
    if (profiles.size() > 1) o << " (" << profiles.size() << " writers)";
    return o.str();
  } catch (const std::exception& e) {
    return std::string("unreadable QoS: ") + e.what();
  }
}

}  // namespace

int trace_info(const std::string& file, std::ostream& out) {
  McapReader r(file);
  const TraceSummary& s = r.summary();
  const Statistics& st = s.statistics;
  out << "file:        " << file << " (" << bytes_text(s.file_bytes) << ")\n";
  out << "library:     " << s.header.library << "   profile: " << s.header.profile << "\n";
  if (s.recovered) out << "RECOVERED:   " << s.recovery_note << "\n";
  out << "messages:    " << st.message_count << "\n";
  const double duration = st.message_count ? (st.message_end_time - st.message_start_time) * 1e-9 : 0;
  out << "duration:    " << std::fixed << std::setprecision(3) << duration << " s\n";
  if (st.message_count) {
    out << "start:       " << time_text(st.message_start_time) << "\n";
    out << "end:         " << time_text(st.message_end_time) << "\n";
  }
  std::map<std::string, std::pair<uint64_t, std::pair<uint64_t, uint64_t>>> comp;  // name -> count, (compressed, uncompressed)
  for (const ChunkInfo& c : s.chunks) {
    if (c.loose) continue;
    auto& e = comp[c.index.compression.empty() ? "none" : c.index.compression];
    ++e.first;
    e.second.first += c.index.compressed_size;
    e.second.second += c.index.uncompressed_size;
  }
  out << "compression:\n";
  for (const auto& [name, e] : comp) {
    out << "  " << std::left << std::setw(6) << name << " " << e.first << " chunks, " << bytes_text(e.second.first)
        << " of " << bytes_text(e.second.second);
    if (e.second.second) out << " (" << std::setprecision(1) << 100.0 * e.second.first / e.second.second << " %)";
    out << "\n" << std::setprecision(3);
  }
  out << "channels:\n";
  for (const auto& [id, ch] : s.channels) {
    uint64_t n = st.channel_message_counts.count(id) ? st.channel_message_counts.at(id) : 0;
    std::string type;
    if (auto it = ch.metadata.find("dds_type"); it != ch.metadata.end()) type = it->second;
    else if (s.schemas.count(ch.schema_id)) type = s.schemas.at(ch.schema_id).name;
    out << "  (" << id << ") " << std::left << std::setw(22) << ch.topic << " " << std::setw(9) << n << " msgs";
    if (duration > 0 && n > 1) out << " " << std::right << std::setw(8) << std::setprecision(1) << (n - 1) / duration << " Hz";
    out << std::setprecision(3) << "  " << type << "  [" << ch.message_encoding;
    if (s.schemas.count(ch.schema_id)) out << ", schema " << s.schemas.at(ch.schema_id).encoding;
    out << "]  " << qos_text(ch) << "\n";
  }
  out << "schemas:     " << s.schemas.size() << "\n";
  return 0;
}

int trace_check(const std::string& file, std::ostream& out) {
  McapReader r(file);
  CheckReport report = r.check();
  for (const auto& p : report.problems) out << "PROBLEM: " << p << "\n";
  for (const auto& n : report.notes) out << "note: " << n << "\n";
  if (!report.ok) {
    out << file << ": " << report.problems.size() << " problem(s)\n";
    return 1;
  }
  if (r.summary().recovered) {
    out << file << ": RECOVERED " << report.messages << " messages in " << report.chunks
        << " chunks; the file has no usable footer/summary (recording interrupted?)\n";
    return 3;
  }
  out << file << ": OK, " << report.messages << " messages in " << report.chunks << " chunks\n";
  return 0;
}

int trace_cat(const std::string& file, const CatOptions& options, std::ostream& out) {
  McapReader r(file);
  const TraceSummary& s = r.summary();
  MessageFilter filter;
  for (const auto& t : options.topics) filter.topics.insert(normalize_topic(t));
  filter.start_time = s.statistics.message_start_time + static_cast<uint64_t>(options.start_s * 1e9);
  // One decoder per schema id (the IDL parsed once); channels without a decodable schema print
  // size and hex (SampleDecoder's default).
  std::map<uint16_t, SampleDecoder> decoders;
  const SampleDecoder no_schema;
  MessageCursor cursor = r.messages(filter);
  MessageView m;
  uint64_t n = 0;
  while (cursor.next(m) && (options.limit == 0 || n < options.limit)) {
    ++n;
    const SampleDecoder* decoder = &no_schema;
    if (m.schema && m.schema->encoding == "omgidl" && m.channel->message_encoding == "cdr") {
      auto it = decoders.find(m.schema->id);
      if (it == decoders.end()) it = decoders.emplace(m.schema->id, SampleDecoder(m.schema->name, m.schema->data)).first;
      decoder = &it->second;
    }
    const SampleMeta meta{m.channel->topic, m.log_time, m.publish_time, m.sequence};
    out << sample_json_line(meta, decoder->payload_fields(m.data, m.size, options.max_array)) << "\n";
  }
  return 0;
}

}  // namespace ajar::trace
