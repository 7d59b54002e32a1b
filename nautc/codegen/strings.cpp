// String helpers of the code generator: C++ literals and identifiers from case text.
#include <fmt/format.h>

#include <cmath>
#include <cstdio>

#include "codegen/codegen.hpp"
#include "codegen/writer.hpp"

namespace naut::codegen {

std::string cpp_string(std::string_view s) {
  std::string out = "\"";
  for (char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '?':
        out += "\\?";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\t':
        out += "\\t";
        break;
      default:
        if (c < 0x20 || c >= 0x7f)
          out += fmt::format("\\{:03o}", c);  // 3 digits: never merges
        else
          out += ch;
    }
  }
  return out + "\"";
}

namespace {
bool ident_char(char c) {
  return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
}
bool plain_identifier(std::string_view s) {
  if (s.empty() || (s[0] >= '0' && s[0] <= '9')) return false;
  for (char c : s)
    if (!ident_char(c)) return false;
  return true;
}
}  // namespace

std::string mangle(std::string_view prefix, std::string_view name) {
  std::string out(prefix);
  if (plain_identifier(name)) return out + std::string(name);
  // Dotted names: every qualifier length-prefixed ("dem.x" -> 3dem_x). A digit can never start
  // a plain name, so the forms cannot collide; anything else is spelled in hex ("0x…").
  bool dotted = !name.empty() && name.front() != '.' && name.back() != '.';
  for (char c : name) dotted = dotted && (ident_char(c) || c == '.');
  if (dotted) {
    std::string_view rest = name;
    for (auto dot = rest.find('.'); dot != std::string_view::npos; dot = rest.find('.')) {
      if (dot == 0) {
        dotted = false;
        break;
      }
      out += std::to_string(dot) + std::string(rest.substr(0, dot));
      rest.remove_prefix(dot + 1);
    }
    if (dotted && plain_identifier(rest)) return out + "_" + std::string(rest);
    out = std::string(prefix);
  }
  out += "0x";
  for (char c : name) out += fmt::format("{:02x}", static_cast<unsigned char>(c));
  return out;
}

std::string cpp_double(double v) {
  if (std::isnan(v)) return "std::numeric_limits<double>::quiet_NaN()";
  if (std::isinf(v))
    return v > 0 ? "std::numeric_limits<double>::infinity()"
                 : "-std::numeric_limits<double>::infinity()";
  std::string s = fmt::format("{}", v);  // shortest round-trip representation
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}

std::string comment_text(std::string_view s, std::size_t max) {
  std::string out;
  for (char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    if (out.size() >= max) {
      out += "...";
      break;
    }
    if (c == '\\')
      out += '/';
    else if (c < 0x20 || c >= 0x7f)
      out += ' ';
    else
      out += ch;
  }
  while (!out.empty() && out.back() == ' ') out.pop_back();
  return out;
}

}  // namespace naut::codegen
