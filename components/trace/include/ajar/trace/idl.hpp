// A parser for the subset of OMG IDL 4 that ajar's schemas (idl/msg) and ROS 2 types use, so a
// trace can be decoded from the `omgidl` schema it carries, without compiled types:
//   modules; structs; enums; typedefs; constants; primitive types (boolean, octet, char, int8..
//   uint64, short/long/long long and their unsigned forms, float, double); string and
//   string<N>; sequence<T> and sequence<T, N>; fixed arrays (several dimensions); members of
//   struct/enum/typedef types by relative or qualified names; annotations (@key ...) ignored;
//   preprocessor lines (#include, include guards) ignored: schemas are self-contained.
// Errors (IdlError) name line and column.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace ajar::trace::idl {

class IdlError : public std::runtime_error {
 public:
  IdlError(int line, int column, const std::string& what)
      : std::runtime_error("IDL line " + std::to_string(line) + ", column " + std::to_string(column) + ": " + what),
        line_(line), column_(column) {}
  int line() const { return line_; }
  int column() const { return column_; }

 private:
  int line_;
  int column_;
};

enum class Prim {
  kBool, kOctet, kChar, kInt8, kUint8, kInt16, kUint16, kInt32, kUint32, kInt64, kUint64,
  kFloat, kDouble, kString, kStruct, kEnum,
};
// Size and CDR alignment of a primitive (0 for string/struct).
uint32_t prim_size(Prim p);
const char* prim_name(Prim p);

// A member's type: a base (primitive, string, struct or enum), optionally a sequence of it, then
// optionally fixed array dimensions over that (outermost first): `sequence<T> a[2][3]`.
struct Type {
  Prim base = Prim::kInt32;
  std::string name;            // struct or enum: fully qualified, e.g. "geometry_msgs::msg::Pose"
  uint32_t string_bound = 0;   // string<N>, 0 = unbounded
  bool sequence = false;
  uint32_t sequence_bound = 0; // 0 = unbounded
  std::vector<uint32_t> dims;  // fixed array dimensions
};

struct Member {
  std::string name;  // as declared, without the IDL escape underscore ("_wrench" -> "wrench")
  Type type;
};

struct Struct {
  std::string name;  // fully qualified
  std::vector<Member> members;
};

struct Constant {
  std::string name;  // fully qualified
  std::string type;  // as written
  std::string value; // as written
};

struct Schema {
  std::map<std::string, Struct> structs;
  std::map<std::string, std::vector<std::string>> enums;  // enumerator names, value = index
  std::vector<Constant> constants;
  std::vector<std::string> struct_order;  // definition order; the last one is the file's own type
  const Struct* find(const std::string& qualified_name) const;
};

// Parses `text`; throws IdlError.
Schema parse(const std::string& text);

// Largest CDR size in bytes (after the 4-byte encapsulation header) of `root`, or -1 when the type
// is unbounded (an unbounded string or sequence somewhere in it).
int64_t max_cdr_size(const Schema& schema, const std::string& root);

}  // namespace ajar::trace::idl
