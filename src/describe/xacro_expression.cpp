// A recursive-descent evaluator of xacro's expression subset (xacro_expression.h).
#include "xacro_expression.h"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

namespace pinch::describe {

std::string XacroValue::str() const {
  if (!is_number()) return text();
  const double x = number();
  if (std::isfinite(x) && x == std::floor(x) && std::abs(x) < 1e15) {
    char s[32];
    std::snprintf(s, sizeof s, "%.0f", x);
    return s;
  }
  // the shortest text that reads back as the same double, as Python's repr
  char s[40];
  for (int digits = 15; digits <= 17; ++digits) {
    std::snprintf(s, sizeof s, "%.*g", digits, x);
    if (std::strtod(s, nullptr) == x) break;
  }
  return s;
}

bool XacroValue::truthy() const {
  if (is_number()) return number() != 0.0;
  const std::string& t = text();
  if (t == "true" || t == "True" || t == "1") return true;
  if (t == "false" || t == "False" || t == "0" || t.empty()) return false;
  return true;
}

XacroValue xacro_literal(const std::string& text) {
  const char* b = text.c_str();
  while (std::isspace(static_cast<unsigned char>(*b))) ++b;
  char* end = nullptr;
  const double x = std::strtod(b, &end);
  if (end != b) {
    while (std::isspace(static_cast<unsigned char>(*end))) ++end;
    if (*end == '\0') return {x};
  }
  return {text};
}

namespace {

class Parser {
 public:
  Parser(const std::string& s, const std::function<std::optional<XacroValue>(const std::string&)>& lookup)
      : s_(s), lookup_(lookup) {}
  XacroValue parse() {
    XacroValue v = disjunction();
    skip();
    if (i_ != s_.size()) fail("unexpected '" + s_.substr(i_, 1) + "'");
    return v;
  }

 private:
  const std::string& s_;
  const std::function<std::optional<XacroValue>(const std::string&)>& lookup_;
  std::size_t i_ = 0;

  [[noreturn]] void fail(const std::string& why) const { throw std::runtime_error("in ${" + s_ + "}: " + why); }
  void skip() {
    while (i_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[i_]))) ++i_;
  }
  bool eat(const std::string& token) {
    skip();
    if (s_.compare(i_, token.size(), token) != 0) return false;
    // a word operator must end at a word boundary
    if (std::isalpha(static_cast<unsigned char>(token[0])) && i_ + token.size() < s_.size() &&
        (std::isalnum(static_cast<unsigned char>(s_[i_ + token.size()])) || s_[i_ + token.size()] == '_'))
      return false;
    i_ += token.size();
    return true;
  }
  static double num(const XacroValue& v, const char* op) {
    if (!v.is_number()) throw std::runtime_error(std::string("'") + op + "' needs numbers, got '" + v.text() + "'");
    return v.number();
  }
  XacroValue disjunction() {
    XacroValue a = conjunction();
    while (eat("or")) {
      XacroValue b = conjunction();
      a = a.truthy() ? a : b;
    }
    return a;
  }
  XacroValue conjunction() {
    XacroValue a = negation();
    while (eat("and")) {
      XacroValue b = negation();
      a = !a.truthy() ? a : b;
    }
    return a;
  }
  XacroValue negation() {
    if (eat("not")) return {negation().truthy() ? 0.0 : 1.0};
    return comparison();
  }
  XacroValue comparison() {
    XacroValue a = sum();
    for (const char* op : {"==", "!=", "<=", ">=", "<", ">"}) {
      if (!eat(op)) continue;
      const XacroValue b = sum();
      const std::string o = op;
      bool r;
      if (a.is_number() && b.is_number()) {
        const double x = a.number(), y = b.number();
        r = o == "==" ? x == y : o == "!=" ? x != y : o == "<=" ? x <= y : o == ">=" ? x >= y : o == "<" ? x < y : x > y;
      } else {
        if (o != "==" && o != "!=") fail("'" + o + "' needs numbers");
        r = (a.str() == b.str()) == (o == "==");
      }
      return {r ? 1.0 : 0.0};
    }
    return a;
  }
  XacroValue sum() {
    XacroValue a = product();
    while (true) {
      if (eat("+")) {
        const XacroValue b = product();
        if (a.is_number() && b.is_number()) a = {a.number() + b.number()};
        else if (!a.is_number() && !b.is_number()) {
          if (a.text().size() + b.text().size() > kMaxXacroTextBytes)
            fail("a string longer than " + std::to_string(kMaxXacroTextBytes >> 20) + " MiB");
          a = {a.text() + b.text()};
        }
        else fail("'+' of a number and a string");
      } else if (eat("-")) {
        a = {num(a, "-") - num(product(), "-")};
      } else {
        return a;
      }
    }
  }
  XacroValue product() {
    XacroValue a = unary();
    while (true) {
      skip();
      if (s_.compare(i_, 2, "**") == 0) return a;  // handled in power
      if (eat("*")) {
        a = {num(a, "*") * num(unary(), "*")};
      } else if (eat("/")) {
        const double d = num(unary(), "/");
        if (d == 0.0) fail("division by zero");
        a = {num(a, "/") / d};
      } else if (eat("%")) {
        const double d = num(unary(), "%");
        if (d == 0.0) fail("division by zero");
        a = {std::fmod(num(a, "%"), d)};
      } else {
        return a;
      }
    }
  }
  XacroValue unary() {
    if (eat("-")) return {-num(unary(), "-")};
    if (eat("+")) return {num(unary(), "+")};
    return power();
  }
  XacroValue power() {
    XacroValue a = atom();
    if (eat("**")) return {std::pow(num(a, "**"), num(unary(), "**"))};
    return a;
  }
  XacroValue atom() {
    skip();
    if (i_ >= s_.size()) fail("ends too soon");
    const char c = s_[i_];
    if (c == '(') {
      ++i_;
      XacroValue v = disjunction();
      if (!eat(")")) fail("missing ')'");
      return v;
    }
    if (c == '\'' || c == '"') {
      const std::size_t end = s_.find(c, i_ + 1);
      if (end == std::string::npos) fail("unterminated string");
      XacroValue v{s_.substr(i_ + 1, end - i_ - 1)};
      i_ = end + 1;
      return v;
    }
    if (std::isdigit(static_cast<unsigned char>(c)) || c == '.') {
      char* end = nullptr;
      const double x = std::strtod(s_.c_str() + i_, &end);
      if (end == s_.c_str() + i_) fail("bad number");
      i_ = static_cast<std::size_t>(end - s_.c_str());
      return {x};
    }
    if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') {
      std::size_t j = i_;
      while (j < s_.size() && (std::isalnum(static_cast<unsigned char>(s_[j])) || s_[j] == '_' || s_[j] == '.')) ++j;
      std::string name = s_.substr(i_, j - i_);
      i_ = j;
      if (name.rfind("math.", 0) == 0) name = name.substr(5);
      if (eat("(")) {
        const XacroValue x = disjunction();
        if (!eat(")")) fail("missing ')' after " + name + "(");
        const double v = num(x, name.c_str());
        if (name == "radians") return {v * M_PI / 180.0};
        if (name == "degrees") return {v * 180.0 / M_PI};
        if (name == "sin") return {std::sin(v)};
        if (name == "cos") return {std::cos(v)};
        if (name == "tan") return {std::tan(v)};
        if (name == "sqrt") return {std::sqrt(v)};
        if (name == "abs") return {std::abs(v)};
        if (name == "float") return {v};
        fail("unknown function " + name);
      }
      if (name == "pi") return {M_PI};
      if (name == "True" || name == "true") return {1.0};
      if (name == "False" || name == "false") return {0.0};
      if (auto v = lookup_(name)) return *v;
      fail("undefined name '" + name + "'");
    }
    fail("unexpected '" + std::string(1, c) + "'");
  }
};

}  // namespace

XacroValue evaluate_xacro_expression(const std::string& expr,
                                     const std::function<std::optional<XacroValue>(const std::string&)>& lookup) {
  return Parser(expr, lookup).parse();
}

}  // namespace pinch::describe
