// The parsed schema's queries: primitive sizes and names, struct lookup, and the largest CDR
// size of a type (what a bounded DDS type may reserve). The text itself is parsed in idl_parser.cpp.
#include "ajar/trace/idl.hpp"

namespace ajar::trace::idl {

uint32_t prim_size(Prim p) {
  switch (p) {
    case Prim::kBool: case Prim::kOctet: case Prim::kChar: case Prim::kInt8: case Prim::kUint8: return 1;
    case Prim::kInt16: case Prim::kUint16: return 2;
    case Prim::kInt32: case Prim::kUint32: case Prim::kFloat: case Prim::kEnum: return 4;
    case Prim::kInt64: case Prim::kUint64: case Prim::kDouble: return 8;
    case Prim::kString: case Prim::kStruct: return 0;
  }
  return 0;
}

const char* prim_name(Prim p) {
  switch (p) {
    case Prim::kBool: return "boolean";
    case Prim::kOctet: return "octet";
    case Prim::kChar: return "char";
    case Prim::kInt8: return "int8";
    case Prim::kUint8: return "uint8";
    case Prim::kInt16: return "int16";
    case Prim::kUint16: return "uint16";
    case Prim::kInt32: return "int32";
    case Prim::kUint32: return "uint32";
    case Prim::kInt64: return "int64";
    case Prim::kUint64: return "uint64";
    case Prim::kFloat: return "float";
    case Prim::kDouble: return "double";
    case Prim::kString: return "string";
    case Prim::kStruct: return "struct";
    case Prim::kEnum: return "enum";
  }
  return "?";
}

const Struct* Schema::find(const std::string& qualified_name) const {
  std::string n = qualified_name.rfind("::", 0) == 0 ? qualified_name.substr(2) : qualified_name;
  auto it = structs.find(n);
  return it == structs.end() ? nullptr : &it->second;
}

namespace {

constexpr int64_t kUnbounded = -1;

int64_t align_to(int64_t pos, int64_t n) { return n <= 1 ? pos : (pos + n - 1) / n * n; }

int64_t layout_struct(const Schema& schema, const std::string& name, int64_t pos, int depth);

int64_t layout_base(const Schema& schema, const Type& t, int64_t pos, int depth) {
  switch (t.base) {
    case Prim::kString:
      if (t.string_bound == 0) return kUnbounded;
      return align_to(pos, 4) + 4 + t.string_bound + 1;
    case Prim::kStruct:
      return layout_struct(schema, t.name, pos, depth + 1);
    default: {
      int64_t sz = prim_size(t.base);
      return align_to(pos, sz) + sz;
    }
  }
}

int64_t layout_member(const Schema& schema, const Type& t, int64_t pos, int depth) {
  int64_t count = 1;
  for (uint32_t d : t.dims) count *= d;
  for (int64_t i = 0; i < count; ++i) {
    if (t.sequence) {
      if (t.sequence_bound == 0) return kUnbounded;
      pos = align_to(pos, 4) + 4;
      for (uint32_t k = 0; k < t.sequence_bound; ++k) {
        pos = layout_base(schema, t, pos, depth);
        if (pos < 0) return kUnbounded;
      }
    } else if (t.base != Prim::kStruct && t.base != Prim::kString) {
      // A block of primitives: aligned once, then packed.
      int64_t sz = prim_size(t.base);
      return align_to(pos, sz) + sz * count;
    } else {
      pos = layout_base(schema, t, pos, depth);
      if (pos < 0) return kUnbounded;
    }
  }
  return pos;
}

int64_t layout_struct(const Schema& schema, const std::string& name, int64_t pos, int depth) {
  const Struct* s = schema.find(name);
  if (!s || depth > 64) return kUnbounded;
  for (const Member& m : s->members) {
    pos = layout_member(schema, m.type, pos, depth);
    if (pos < 0) return kUnbounded;
  }
  return pos;
}

}  // namespace

int64_t max_cdr_size(const Schema& schema, const std::string& root) {
  return layout_struct(schema, root, 0, 0);
}

}  // namespace ajar::trace::idl
