// The expressions of xacro's ${...}: numbers, 'strings', names, + - * / ** %, comparisons, and/or/not, a few math
// functions; Python's meaning for each (xacro evaluates them in Python).
#pragma once
#include <functional>
#include <optional>
#include <string>
#include <variant>

namespace pinch::describe {

/// The most text one expansion may write, over all its substitutions and string sums: a property that doubles
/// another's text, nested, would otherwise double the output with each level.
constexpr std::size_t kMaxXacroTextBytes = std::size_t{16} << 20;

/// A value: a number or a string.
struct XacroValue {
  std::variant<double, std::string> v;
  bool is_number() const { return v.index() == 0; }
  double number() const { return std::get<0>(v); }
  const std::string& text() const { return std::get<1>(v); }
  /// As xacro writes it into the document: integers without a point, other numbers as Python's repr.
  std::string str() const;
  bool truthy() const;
};

/// Evaluates `expr`; `lookup` gives a name's value (nullopt: undefined). Throws std::runtime_error naming what is
/// wrong (an undefined name, a syntax error, a division by zero).
XacroValue evaluate_xacro_expression(const std::string& expr,
                                     const std::function<std::optional<XacroValue>(const std::string&)>& lookup);

/// A property or parameter's text as a value: a number when the whole text reads as one, else the text.
XacroValue xacro_literal(const std::string& text);

}  // namespace pinch::describe
