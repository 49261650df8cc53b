// IDL text to a Schema: a lexer and a recursive-descent parser of the subset idl.hpp states. The
// schema's queries (sizes, names, lookup, largest CDR size) are in idl_schema.cpp.
#include <cctype>

#include "ajar/trace/idl.hpp"

namespace ajar::trace::idl {
namespace {

struct Token {
  enum Kind { kIdent, kNumber, kString, kPunct, kEnd } kind = kEnd;
  std::string text;
  int line = 1;
  int column = 1;
};

class Lexer {
 public:
  explicit Lexer(const std::string& text) : s_(text) {}
  std::vector<Token> run() {
    std::vector<Token> out;
    for (;;) {
      skip_space_and_comments();
      Token t;
      t.line = line_;
      t.column = col_;
      if (i_ >= s_.size()) {
        out.push_back(t);
        return out;
      }
      char c = s_[i_];
      if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') {
        t.kind = Token::kIdent;
        while (i_ < s_.size() && (std::isalnum(static_cast<unsigned char>(s_[i_])) || s_[i_] == '_')) t.text += get();
      } else if (std::isdigit(static_cast<unsigned char>(c)) || (c == '-' && i_ + 1 < s_.size() && std::isdigit(static_cast<unsigned char>(s_[i_ + 1])))) {
        t.kind = Token::kNumber;
        t.text += get();
        while (i_ < s_.size() && (std::isalnum(static_cast<unsigned char>(s_[i_])) || s_[i_] == '.' ||
                                   ((s_[i_] == '-' || s_[i_] == '+') && (s_[i_ - 1] == 'e' || s_[i_ - 1] == 'E')))) {
          t.text += get();
        }
      } else if (c == '"' || c == '\'') {
        t.kind = Token::kString;
        char q = get();
        while (i_ < s_.size() && s_[i_] != q) {
          if (s_[i_] == '\\' && i_ + 1 < s_.size()) t.text += get();
          t.text += get();
        }
        if (i_ >= s_.size()) throw IdlError(t.line, t.column, "unterminated string literal");
        get();
      } else if (c == ':' && i_ + 1 < s_.size() && s_[i_ + 1] == ':') {
        t.kind = Token::kPunct;
        t.text = "::";
        get();
        get();
      } else {
        t.kind = Token::kPunct;
        t.text = std::string(1, get());
      }
      out.push_back(t);
    }
  }

 private:
  char get() {
    char c = s_[i_++];
    if (c == '\n') {
      ++line_;
      col_ = 1;
    } else {
      ++col_;
    }
    return c;
  }
  void skip_space_and_comments() {
    for (;;) {
      while (i_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[i_]))) get();
      if (i_ >= s_.size()) return;
      if (s_[i_] == '#' && at_line_start()) {  // preprocessor: the schema is self-contained
        while (i_ < s_.size() && s_[i_] != '\n') get();
      } else if (s_.compare(i_, 2, "//") == 0) {
        while (i_ < s_.size() && s_[i_] != '\n') get();
      } else if (s_.compare(i_, 2, "/*") == 0) {
        int l = line_, c = col_;
        get();
        get();
        while (i_ < s_.size() && s_.compare(i_, 2, "*/") != 0) get();
        if (i_ >= s_.size()) throw IdlError(l, c, "unterminated /* comment");
        get();
        get();
      } else {
        return;
      }
    }
  }
  bool at_line_start() const {
    for (size_t k = i_; k-- > 0;) {
      if (s_[k] == '\n') return true;
      if (!std::isspace(static_cast<unsigned char>(s_[k]))) return false;
    }
    return true;
  }
  const std::string& s_;
  size_t i_ = 0;
  int line_ = 1;
  int col_ = 1;
};

struct Alias {
  Type type;
};

class Parser {
 public:
  explicit Parser(std::vector<Token> tokens) : t_(std::move(tokens)) {}

  Schema run() {
    while (peek().kind != Token::kEnd) definition();
    return std::move(schema_);
  }

 private:
  const Token& peek(size_t ahead = 0) const { return t_[std::min(pos_ + ahead, t_.size() - 1)]; }
  Token next() {
    Token t = peek();
    if (pos_ < t_.size() - 1) ++pos_;
    return t;
  }
  [[noreturn]] void fail(const Token& t, const std::string& what) const {
    throw IdlError(t.line, t.column, what + (t.kind == Token::kEnd ? " (at the end of the text)" : " (found '" + t.text + "')"));
  }
  bool accept(const std::string& text) {
    if (peek().kind != Token::kString && peek().text == text) {
      next();
      return true;
    }
    return false;
  }
  void expect(const std::string& text) {
    if (!accept(text)) fail(peek(), "expected '" + text + "'");
  }
  std::string ident() {
    if (peek().kind != Token::kIdent) fail(peek(), "expected a name");
    return next().text;
  }
  std::string scoped(const std::string& name) const {
    std::string s;
    for (const auto& m : scope_) s += m + "::";
    return s + name;
  }
  void skip_annotations() {
    while (accept("@")) {
      ident();
      if (accept("(")) {
        int depth = 1;
        while (depth > 0) {
          if (peek().kind == Token::kEnd) fail(peek(), "unterminated annotation");
          Token t = next();
          if (t.kind == Token::kPunct && t.text == "(") ++depth;
          if (t.kind == Token::kPunct && t.text == ")") --depth;
        }
      }
    }
  }

  void definition() {
    skip_annotations();
    const Token& t = peek();
    if (t.kind != Token::kIdent) {
      if (accept(";")) return;
      fail(t, "expected module, struct, enum, typedef or const");
    }
    if (t.text == "module") {
      next();
      scope_.push_back(ident());
      expect("{");
      while (!accept("}")) {
        if (peek().kind == Token::kEnd) fail(peek(), "module '" + scope_.back() + "' is not closed");
        definition();
      }
      accept(";");
      scope_.pop_back();
    } else if (t.text == "struct") {
      next();
      struct_def();
    } else if (t.text == "enum") {
      next();
      enum_def();
    } else if (t.text == "typedef") {
      next();
      Type base = type_spec();
      do {
        std::string name = ident();
        Type ty = base;
        std::vector<uint32_t> dims = array_dims();
        dims.insert(dims.end(), ty.dims.begin(), ty.dims.end());
        ty.dims = dims;
        aliases_[scoped(name)] = Alias{ty};
      } while (accept(","));
      expect(";");
    } else if (t.text == "const") {
      next();
      Constant c;
      while (peek().kind == Token::kIdent && peek(1).kind != Token::kPunct) c.type += next().text + " ";
      if (peek().kind == Token::kIdent && peek(1).text == "::") {
        while (peek().kind == Token::kIdent || peek().text == "::") c.type += next().text;
      } else if (peek().kind == Token::kIdent && peek(1).text == "<") {
        c.type += next().text;
        // At the end of the text next() stays on the end token: stop there (fuzz_idl_parser_live
        // found "const string<" looping forever).
        while (!accept(">")) {
          if (peek().kind == Token::kEnd) fail(peek(), "the '<' of constant " + c.type + "'s type is not closed");
          c.type += next().text;
        }
      }
      c.name = scoped(ident());
      expect("=");
      while (peek().kind != Token::kEnd && !(peek().kind == Token::kPunct && peek().text == ";")) {
        Token v = next();
        c.value += (v.kind == Token::kString ? "\"" + v.text + "\"" : v.text);
      }
      expect(";");
      schema_.constants.push_back(std::move(c));
    } else {
      fail(t, "expected module, struct, enum, typedef or const");
    }
  }

  void struct_def() {
    Struct s;
    s.name = scoped(ident());
    if (accept(";")) return;  // forward declaration
    if (accept(":")) fail(peek(), "struct inheritance is not supported");
    expect("{");
    while (!accept("}")) {
      skip_annotations();
      if (peek().kind == Token::kEnd) fail(peek(), "struct '" + s.name + "' is not closed");
      Type base = type_spec();
      do {
        skip_annotations();
        Member m;
        m.name = ident();
        if (m.name.size() > 1 && m.name[0] == '_') m.name.erase(0, 1);  // IDL escaped identifier
        m.type = base;
        std::vector<uint32_t> dims = array_dims();
        dims.insert(dims.end(), base.dims.begin(), base.dims.end());
        m.type.dims = dims;
        s.members.push_back(std::move(m));
      } while (accept(","));
      expect(";");
    }
    accept(";");
    schema_.struct_order.push_back(s.name);
    schema_.structs[s.name] = std::move(s);
  }

  void enum_def() {
    std::string name = scoped(ident());
    expect("{");
    std::vector<std::string> values;
    while (!accept("}")) {
      skip_annotations();
      values.push_back(ident());
      if (accept("=")) fail(peek(), "enumerators with explicit values are not supported");
      if (!accept(",")) {
        expect("}");
        break;
      }
    }
    accept(";");
    schema_.enums[name] = std::move(values);
  }

  std::vector<uint32_t> array_dims() {
    std::vector<uint32_t> dims;
    while (accept("[")) {
      dims.push_back(positive_number("array size"));
      expect("]");
    }
    return dims;
  }

  uint32_t positive_number(const char* what) {
    const Token& t = peek();
    if (t.kind != Token::kNumber) {
      // A named constant as the bound (e.g. an array sized by a const).
      std::string n = qualified_name();
      for (const Constant& c : schema_.constants) {
        if (c.name == n || c.name == scoped(n)) return parse_u32(c.value, t, what);
      }
      fail(t, std::string("expected a number for the ") + what);
    }
    next();
    return parse_u32(t.text, t, what);
  }
  uint32_t parse_u32(const std::string& text, const Token& t, const char* what) {
    try {
      size_t used = 0;
      unsigned long long v = std::stoull(text, &used, 0);
      if (used != text.size() || v == 0 || v > 0xFFFFFFFFull) throw std::out_of_range("");
      return static_cast<uint32_t>(v);
    } catch (const std::exception&) {
      fail(t, std::string("the ") + what + " must be a positive 32-bit integer");
    }
  }

  std::string qualified_name() {
    std::string n;
    if (accept("::")) n = "::";
    n += ident();
    while (accept("::")) n += "::" + ident();
    return n;
  }

  Type type_spec() {
    const Token start = peek();
    Type ty;
    if (accept("sequence")) {
      expect("<");
      Type element = type_spec();
      if (element.sequence || !element.dims.empty()) fail(start, "sequences of sequences or arrays are not supported");
      ty = element;
      ty.sequence = true;
      if (accept(",")) ty.sequence_bound = positive_number("sequence bound");
      expect(">");
      return ty;
    }
    if (accept("string")) {
      ty.base = Prim::kString;
      if (accept("<")) {
        ty.string_bound = positive_number("string bound");
        expect(">");
      }
      return ty;
    }
    if (peek().kind == Token::kIdent && (peek().text == "wstring" || peek().text == "wchar" || peek().text == "any")) {
      fail(peek(), "type '" + peek().text + "' is not supported");
    }
    if (accept("unsigned")) {
      if (accept("short")) return prim(Prim::kUint16);
      if (accept("long")) return accept("long") ? prim(Prim::kUint64) : prim(Prim::kUint32);
      fail(peek(), "expected short or long after unsigned");
    }
    if (accept("long")) {
      if (accept("double")) fail(start, "long double is not supported");
      return accept("long") ? prim(Prim::kInt64) : prim(Prim::kInt32);
    }
    static const std::map<std::string, Prim> kNames = {
        {"boolean", Prim::kBool}, {"octet", Prim::kOctet}, {"char", Prim::kChar}, {"int8", Prim::kInt8},
        {"uint8", Prim::kUint8}, {"short", Prim::kInt16}, {"int16", Prim::kInt16}, {"uint16", Prim::kUint16},
        {"int32", Prim::kInt32}, {"uint32", Prim::kUint32}, {"int64", Prim::kInt64}, {"uint64", Prim::kUint64},
        {"float", Prim::kFloat}, {"double", Prim::kDouble}};
    if (peek().kind == Token::kIdent) {
      auto it = kNames.find(peek().text);
      if (it != kNames.end()) {
        next();
        return prim(it->second);
      }
    }
    if (peek().kind != Token::kIdent && peek().text != "::") fail(peek(), "expected a type");
    std::string name = qualified_name();
    return resolve(name, start);
  }

  static Type prim(Prim p) {
    Type t;
    t.base = p;
    return t;
  }

  // Looks a name up from the innermost scope outwards, as IDL scoping does.
  Type resolve(const std::string& name, const Token& where) const {
    std::vector<std::string> candidates;
    if (name.rfind("::", 0) == 0) {
      candidates.push_back(name.substr(2));
    } else {
      for (size_t depth = scope_.size() + 1; depth-- > 0;) {
        std::string prefix;
        for (size_t k = 0; k < depth; ++k) prefix += scope_[k] + "::";
        candidates.push_back(prefix + name);
      }
    }
    for (const std::string& c : candidates) {
      if (schema_.structs.count(c)) {
        Type t;
        t.base = Prim::kStruct;
        t.name = c;
        return t;
      }
      if (schema_.enums.count(c)) {
        Type t;
        t.base = Prim::kEnum;
        t.name = c;
        return t;
      }
      auto a = aliases_.find(c);
      if (a != aliases_.end()) return a->second.type;
    }
    fail(where, "unknown type '" + name + "' (a self-contained schema defines every type it uses before use)");
  }

  std::vector<Token> t_;
  size_t pos_ = 0;
  std::vector<std::string> scope_;
  std::map<std::string, Alias> aliases_;
  Schema schema_;
};

}  // namespace

Schema parse(const std::string& text) {
  Lexer lexer(text);
  Parser parser(lexer.run());
  return parser.run();
}

}  // namespace ajar::trace::idl
