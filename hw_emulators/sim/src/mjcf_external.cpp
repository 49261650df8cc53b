#include "mjcf_external.hpp"

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <vector>

#include "ajar/sim/world_file.hpp"

namespace ajar::sim::detail {
namespace {

namespace fs = std::filesystem;

bool opens_tag(const std::string& s, size_t at, const std::string& tag) {
  if (s.compare(at, tag.size() + 1, "<" + tag) != 0) return false;
  const char c = at + tag.size() + 1 < s.size() ? s[at + tag.size() + 1] : '>';
  return c == '>' || c == '/' || std::isspace(static_cast<unsigned char>(c));
}

// Cuts every <tag ...>...</tag> (nested ones of the same tag included) out of `s`; returns their
// inner texts. A self-closed <tag/> yields "". `attrs` gets the opening tags' attribute texts.
std::vector<std::string> cut_blocks(std::string& s, const std::string& tag, std::vector<std::string>* attrs = nullptr) {
  std::vector<std::string> inner;
  for (size_t at = s.find("<" + tag); at != std::string::npos; at = s.find("<" + tag, at)) {
    if (!opens_tag(s, at, tag)) { ++at; continue; }
    const size_t open_end = s.find('>', at);
    if (open_end == std::string::npos) throw WorldError("<" + tag + " is not closed");
    if (attrs) attrs->push_back(s.substr(at + tag.size() + 1, open_end - at - tag.size() - 1));
    if (s[open_end - 1] == '/') {
      inner.emplace_back();
      s.erase(at, open_end + 1 - at);
      continue;
    }
    int depth = 1;
    size_t pos = open_end + 1, close = std::string::npos;
    while (depth > 0) {
      const size_t next_open = s.find("<" + tag, pos), next_close = s.find("</" + tag + ">", pos);
      if (next_close == std::string::npos) throw WorldError("<" + tag + "> has no </" + tag + ">");
      if (next_open != std::string::npos && next_open < next_close && opens_tag(s, next_open, tag)) {
        const size_t e = s.find('>', next_open);
        if (e != std::string::npos && s[e - 1] != '/') ++depth;
        pos = e + 1;
      } else {
        --depth;
        close = next_close;
        pos = next_close + tag.size() + 3;
      }
    }
    inner.push_back(s.substr(open_end + 1, close - open_end - 1));
    s.erase(at, pos - at);
  }
  return inner;
}

std::string attribute(const std::string& attrs, const std::string& name) {
  const std::regex re("(^|\\s)" + name + "\\s*=\\s*\"([^\"]*)\"");
  std::smatch m;
  return std::regex_search(attrs, m, re) ? m[2].str() : "";
}

// file="x" of each mesh / skin / hfield (under meshdir) and texture (under texturedir) made absolute.
std::string absolute_files(const std::string& assets, const fs::path& meshdir, const fs::path& texturedir) {
  static const std::regex element("<(mesh|skin|hfield|texture)\\b([^>]*)>");
  static const std::regex file("(\\sfile\\s*=\\s*\")([^\"]*)(\")");
  std::string out;
  auto begin = std::sregex_iterator(assets.begin(), assets.end(), element);
  size_t last = 0;
  for (auto it = begin; it != std::sregex_iterator(); ++it) {
    const auto& m = *it;
    out += assets.substr(last, static_cast<size_t>(m.position()) - last);
    const fs::path& dir = m[1].str() == "texture" ? texturedir : meshdir;
    std::string attrs = m[2].str();
    std::smatch f;
    if (std::regex_search(attrs, f, file)) {
      const fs::path p(f[2].str());
      const std::string abs = p.is_absolute() ? p.string() : (dir / p).lexically_normal().string();
      attrs = f.prefix().str() + f[1].str() + abs + f[3].str() + f.suffix().str();
    }
    out += "<" + m[1].str() + attrs + ">";
    last = static_cast<size_t>(m.position() + m.length());
  }
  return out + assets.substr(last);
}

}  // namespace

ExternalMjcf read_external_mjcf(const std::string& path, const std::string& world_path) {
  std::ifstream in(path);
  if (!in) throw WorldError(world_path + ": external.mjcf: cannot open '" + path + "'");
  std::stringstream text;
  text << in.rdbuf();
  std::string s = text.str();
  const auto open = s.find("<mujoco");
  const auto open_end = open == std::string::npos ? open : s.find('>', open);
  const auto close = s.rfind("</mujoco>");
  if (open_end == std::string::npos || close == std::string::npos || close < open_end) {
    throw WorldError(path + ": not an MJCF file: expected <mujoco> ... </mujoco> (bodies or a <worldbody> for frame D)");
  }
  s = s.substr(open_end + 1, close - open_end - 1);
  try {
    std::vector<std::string> compiler_attrs;
    cut_blocks(s, "compiler", &compiler_attrs);
    fs::path dir = fs::absolute(path).parent_path(), meshdir = dir, texturedir = dir;
    for (const auto& a : compiler_attrs) {
      if (attribute(a, "angle") == "degree") {
        throw WorldError("<compiler angle=\"degree\">: give the door's angles in radians (the world compiles with angle=\"radian\")");
      }
      if (!attribute(a, "meshdir").empty()) meshdir = dir / attribute(a, "meshdir");
      if (!attribute(a, "texturedir").empty()) texturedir = dir / attribute(a, "texturedir");
    }
    ExternalMjcf x;
    for (const auto& a : cut_blocks(s, "asset")) x.assets += absolute_files(a, meshdir, texturedir);
    for (const auto& d : cut_blocks(s, "default")) x.defaults += d;  // nested classes stay inside
    for (const auto& c : cut_blocks(s, "contact")) x.contact += c;
    const auto bodies = cut_blocks(s, "worldbody");
    // Elements the world sets itself (option, size, visual, statistic) are left out.
    for (const char* t : {"option", "size", "visual", "statistic", "extension", "custom"}) cut_blocks(s, t);
    if (bodies.empty()) {
      x.bodies = s;
    } else {
      for (const auto& b : bodies) x.bodies += b;
    }
    return x;
  } catch (const WorldError& e) {
    throw WorldError(path + ": " + e.what());
  }
}

}  // namespace ajar::sim::detail
