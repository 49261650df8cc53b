#include <cmath>
#include <cstring>
#include <sstream>
#include <vector>

#include "ajar/trace/cdr.hpp"

namespace ajar::trace::cdr {
namespace {

using idl::Prim;

constexpr int kMaxDepth = 64;

class Decoder {
 public:
  Decoder(const idl::Schema& schema, const uint8_t* data, uint64_t size, Visitor& v)
      : schema_(schema), data_(data), size_(size), v_(v) {}

  void run(const std::string& root) {
    if (size_ < 4) throw CdrError(0, "sample of " + std::to_string(size_) + " bytes has no 4-byte encapsulation header");
    const uint8_t kind = data_[1];
    if (data_[0] != 0 || (kind != 0 && kind != 1)) {
      throw CdrError(0, "encapsulation " + std::to_string(data_[0]) + "," + std::to_string(kind) +
                            " is not plain CDR (only CDR_BE 0,0 and CDR_LE 0,1 are decoded; XCDR2 and "
                            "parameter lists are not)");
    }
    swap_ = (kind == 0);  // big endian on a little-endian host
    pos_ = 4;
    const idl::Struct* s = schema_.find(root);
    if (!s) throw CdrError(0, "type '" + root + "' is not defined by the schema");
    decode_struct(*s, 0);
  }

 private:
  void need(uint64_t n, const char* what) {
    if (n > size_ - pos_) {
      throw CdrError(pos_, std::string(what) + " needs " + std::to_string(n) + " bytes but the sample has " +
                               std::to_string(size_ - pos_) + " left (truncated or wrong type)");
    }
  }
  void align(uint32_t n) {
    if (n <= 1) return;
    uint64_t rel = pos_ - 4;  // alignment counts from the end of the encapsulation header
    uint64_t pad = (n - rel % n) % n;
    need(pad, "alignment");
    pos_ += pad;
  }
  template <typename T>
  T read(const char* what) {
    align(sizeof(T));
    need(sizeof(T), what);
    T v;
    if (swap_) {
      uint8_t b[sizeof(T)];
      for (size_t i = 0; i < sizeof(T); ++i) b[i] = data_[pos_ + sizeof(T) - 1 - i];
      std::memcpy(&v, b, sizeof(T));
    } else {
      std::memcpy(&v, data_ + pos_, sizeof(T));
    }
    pos_ += sizeof(T);
    return v;
  }

  void decode_struct(const idl::Struct& s, int depth) {
    if (depth > kMaxDepth) throw CdrError(pos_, "types nested deeper than 64 levels");
    v_.begin_struct(s.name);
    for (const idl::Member& m : s.members) {
      v_.field(m.name);
      decode_dims(m.type, 0, depth);
    }
    v_.end_struct();
  }

  void decode_dims(const idl::Type& t, size_t dim, int depth) {
    if (dim < t.dims.size()) {
      const uint32_t n = t.dims[dim];
      v_.begin_array(n);
      if (dim + 1 == t.dims.size() && !t.sequence && is_block_prim(t.base)) {
        block(t.base, n);
      } else {
        for (uint32_t i = 0; i < n; ++i) {
          v_.element(i);
          decode_dims(t, dim + 1, depth);
        }
      }
      v_.end_array();
      return;
    }
    if (t.sequence) {
      const uint64_t at = pos_;
      const uint32_t n = read<uint32_t>("sequence length");
      if (t.sequence_bound && n > t.sequence_bound) {
        throw CdrError(at, "sequence of " + std::to_string(n) + " exceeds its bound " + std::to_string(t.sequence_bound));
      }
      const uint64_t min_elem = std::max<uint64_t>(1, min_size(t.base, t.name));
      if (n > (size_ - pos_) / min_elem) {
        throw CdrError(at, "sequence declares " + std::to_string(n) + " elements, more than the " +
                               std::to_string(size_ - pos_) + " bytes left can hold");
      }
      v_.begin_array(n);
      if (is_block_prim(t.base)) {
        block(t.base, n);
      } else {
        for (uint32_t i = 0; i < n; ++i) {
          v_.element(i);
          decode_base(t, depth);
        }
      }
      v_.end_array();
      return;
    }
    decode_base(t, depth);
  }

  static bool is_block_prim(Prim p) { return p != Prim::kString && p != Prim::kStruct && p != Prim::kEnum; }

  void block(Prim p, uint32_t n) {
    const uint32_t sz = idl::prim_size(p);
    if (n > 0) align(sz);
    need(static_cast<uint64_t>(sz) * n, "array");
    const uint64_t start = pos_;
    if (v_.primitive_block(p, data_ + start, n, swap_ && sz > 1)) {
      pos_ = start + static_cast<uint64_t>(sz) * n;
      return;
    }
    for (uint32_t i = 0; i < n; ++i) {
      v_.element(i);
      scalar(p);
    }
  }

  uint64_t min_size(Prim p, const std::string& name) const {
    if (p == Prim::kString) return 4;
    if (p == Prim::kStruct) {
      const idl::Struct* s = schema_.find(name);
      uint64_t total = 0;
      if (s) {
        for (const auto& m : s->members) {
          uint64_t one = m.type.sequence ? 4 : min_size(m.type.base, m.type.name);
          for (uint32_t d : m.type.dims) one *= d;
          total += one;
          if (total > (uint64_t{1} << 32)) break;
        }
      }
      return total;
    }
    return idl::prim_size(p);
  }

  void decode_base(const idl::Type& t, int depth) {
    switch (t.base) {
      case Prim::kStruct: {
        const idl::Struct* s = schema_.find(t.name);
        if (!s) throw CdrError(pos_, "type '" + t.name + "' is not defined by the schema");
        decode_struct(*s, depth + 1);
        return;
      }
      case Prim::kEnum: {
        const uint64_t at = pos_;
        uint32_t v = read<uint32_t>("enum");
        const auto& names = schema_.enums.at(t.name);
        if (v >= names.size()) throw CdrError(at, "enum " + t.name + " has no value " + std::to_string(v));
        v_.value_enum(names[v], v);
        return;
      }
      case Prim::kString: {
        const uint64_t at = pos_;
        uint32_t n = read<uint32_t>("string length");
        need(n, "string");
        if (t.string_bound && n > t.string_bound + 1u) {
          throw CdrError(at, "string of " + std::to_string(n) + " bytes exceeds its bound " + std::to_string(t.string_bound));
        }
        // The length counts the terminating NUL; a zero length is tolerated as an empty string.
        uint32_t len = (n > 0 && data_[pos_ + n - 1] == 0) ? n - 1 : n;
        v_.value_string(std::string(reinterpret_cast<const char*>(data_ + pos_), len));
        pos_ += n;
        return;
      }
      default:
        scalar(t.base);
    }
  }

  void scalar(Prim p) {
    switch (p) {
      case Prim::kBool: v_.value_bool(read<uint8_t>("boolean") != 0); break;
      case Prim::kOctet: case Prim::kUint8: case Prim::kChar: v_.value_uint(read<uint8_t>("uint8")); break;
      case Prim::kInt8: v_.value_int(read<int8_t>("int8")); break;
      case Prim::kInt16: v_.value_int(read<int16_t>("int16")); break;
      case Prim::kUint16: v_.value_uint(read<uint16_t>("uint16")); break;
      case Prim::kInt32: v_.value_int(read<int32_t>("int32")); break;
      case Prim::kUint32: v_.value_uint(read<uint32_t>("uint32")); break;
      case Prim::kInt64: v_.value_int(read<int64_t>("int64")); break;
      case Prim::kUint64: v_.value_uint(read<uint64_t>("uint64")); break;
      case Prim::kFloat: v_.value_double(read<float>("float")); break;
      case Prim::kDouble: v_.value_double(read<double>("double")); break;
      default: break;
    }
  }

  const idl::Schema& schema_;
  const uint8_t* data_;
  uint64_t size_;
  uint64_t pos_ = 0;
  bool swap_ = false;
  Visitor& v_;
};

// Reads element `i` of a primitive block as a double (for printing and flattening).
double block_value(Prim p, const uint8_t* data, uint32_t i, bool swap) {
  const uint32_t sz = idl::prim_size(p);
  uint8_t b[8];
  for (uint32_t k = 0; k < sz; ++k) b[k] = data[i * sz + (swap ? sz - 1 - k : k)];
  switch (p) {
    case Prim::kBool: return b[0] != 0;
    case Prim::kInt8: return static_cast<int8_t>(b[0]);
    case Prim::kOctet: case Prim::kUint8: case Prim::kChar: return b[0];
    case Prim::kInt16: { int16_t v; std::memcpy(&v, b, 2); return v; }
    case Prim::kUint16: { uint16_t v; std::memcpy(&v, b, 2); return v; }
    case Prim::kInt32: { int32_t v; std::memcpy(&v, b, 4); return v; }
    case Prim::kUint32: { uint32_t v; std::memcpy(&v, b, 4); return v; }
    case Prim::kInt64: { int64_t v; std::memcpy(&v, b, 8); return static_cast<double>(v); }
    case Prim::kUint64: { uint64_t v; std::memcpy(&v, b, 8); return static_cast<double>(v); }
    case Prim::kFloat: { float v; std::memcpy(&v, b, 4); return v; }
    case Prim::kDouble: { double v; std::memcpy(&v, b, 8); return v; }
    default: return 0;
  }
}

std::string json_number(double v) {
  if (std::isnan(v) || std::isinf(v)) return "null";  // JSON has no NaN/Inf
  std::ostringstream o;
  o.precision(17);
  o << v;
  return o.str();
}

}  // namespace

std::string json_string(const std::string& s) {
  std::string out = "\"";
  for (unsigned char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += static_cast<char>(c);
    } else if (c < 0x20) {
      static const char* hex = "0123456789abcdef";
      out += "\\u00";
      out += hex[c >> 4];
      out += hex[c & 15];
    } else {
      out += static_cast<char>(c);
    }
  }
  return out + "\"";
}

namespace {

class JsonWriter : public Visitor {
 public:
  explicit JsonWriter(uint32_t max_array) : max_(max_array) {}
  std::string out;

  void begin_struct(const std::string&) override { open('{', false, 0); }
  void end_struct() override { close('}'); }
  void field(const std::string& name) override {
    if (hidden()) return;
    Level& l = levels_.back();
    if (l.need_comma) out += ',';
    l.need_comma = true;
    out += json_string(name) + ":";
  }
  void begin_array(uint32_t n) override { open('[', true, n); }
  void element(uint32_t i) override { levels_.back().hidden_element = i >= max_; }
  void end_array() override {
    Level& l = levels_.back();
    l.hidden_element = false;
    if (l.count > max_ && !hidden()) {
      if (l.need_comma) out += ',';
      out += "{\"...\":" + std::to_string(l.count - max_) + "}";
    }
    close(']');
  }
  void value_int(int64_t v) override { scalar(std::to_string(v)); }
  void value_uint(uint64_t v) override { scalar(std::to_string(v)); }
  void value_double(double v) override { scalar(json_number(v)); }
  void value_bool(bool v) override { scalar(v ? "true" : "false"); }
  void value_string(const std::string& v) override { scalar(json_string(v)); }
  void value_enum(const std::string& name, uint32_t) override { scalar(json_string(name)); }
  bool primitive_block(idl::Prim p, const uint8_t* data, uint32_t n, bool swap) override {
    for (uint32_t i = 0; i < n && i < max_; ++i) {
      scalar(p == idl::Prim::kBool ? (data[i] ? "true" : "false") : json_number(block_value(p, data, i, swap)));
    }
    return true;
  }

 private:
  struct Level {
    bool is_array = false;
    bool need_comma = false;
    bool hidden_element = false;  // the current element is past max_array: not printed
    uint32_t count = 0;
  };
  bool hidden() const {
    for (const Level& l : levels_) if (l.hidden_element) return true;
    return false;
  }
  // A value or container starts: in an array it needs a comma after the previous one; in a
  // struct field() has written the key already.
  void item_start() {
    if (levels_.empty() || hidden()) return;
    Level& l = levels_.back();
    if (!l.is_array) return;
    if (l.need_comma) out += ',';
    l.need_comma = true;
  }
  void open(char c, bool is_array, uint32_t count) {
    item_start();
    if (!hidden()) out += c;
    levels_.push_back(Level{is_array, false, false, count});
  }
  void close(char c) {
    levels_.pop_back();
    if (!hidden()) out += c;
  }
  void scalar(const std::string& s) {
    item_start();
    if (!hidden()) out += s;
  }
  uint32_t max_;
  std::vector<Level> levels_;
};

class Flattener : public Visitor {
 public:
  explicit Flattener(uint32_t max_array) : max_(max_array) {}
  std::map<std::string, double> out;

  void begin_struct(const std::string&) override { stack_.push_back(path()); }
  void end_struct() override { stack_.pop_back(); }
  void field(const std::string& name) override { leaf_ = (stack_.back().empty() ? "" : stack_.back() + ".") + name; }
  void begin_array(uint32_t n) override {
    arrays_.push_back(path());
    too_big_.push_back(n > max_);
  }
  void element(uint32_t i) override { leaf_ = arrays_.back() + "[" + std::to_string(i) + "]"; }
  void end_array() override {
    arrays_.pop_back();
    too_big_.pop_back();
  }
  void value_int(int64_t v) override { put(static_cast<double>(v)); }
  void value_uint(uint64_t v) override { put(static_cast<double>(v)); }
  void value_double(double v) override { put(v); }
  void value_bool(bool v) override { put(v ? 1 : 0); }
  void value_enum(const std::string&, uint32_t v) override { put(v); }
  bool primitive_block(idl::Prim p, const uint8_t* data, uint32_t n, bool swap) override {
    if (skipping()) return true;
    const std::string base = arrays_.back();
    for (uint32_t i = 0; i < n; ++i) out[base + "[" + std::to_string(i) + "]"] = block_value(p, data, i, swap);
    return true;
  }

 private:
  std::string path() const { return leaf_; }
  bool skipping() const {
    for (bool b : too_big_) if (b) return true;
    return false;
  }
  void put(double v) {
    if (!skipping()) out[leaf_] = v;
  }
  uint32_t max_;
  std::string leaf_;
  std::vector<std::string> stack_;
  std::vector<std::string> arrays_;
  std::vector<bool> too_big_;
};

}  // namespace

void decode(const idl::Schema& schema, const std::string& root, const uint8_t* data, uint64_t size,
            Visitor& visitor) {
  Decoder d(schema, data, size, visitor);
  d.run(root);
}

std::string to_json(const idl::Schema& schema, const std::string& root, const uint8_t* data, uint64_t size,
                    uint32_t max_array) {
  JsonWriter w(max_array);
  decode(schema, root, data, size, w);
  return w.out;
}

std::map<std::string, double> flatten_numbers(const idl::Schema& schema, const std::string& root,
                                              const uint8_t* data, uint64_t size, uint32_t max_array) {
  Flattener f(max_array);
  decode(schema, root, data, size, f);
  return std::move(f.out);
}

}  // namespace ajar::trace::cdr
