#include "import/xml_names.hpp"

#include <cctype>

#include "import/xml_table.hpp"

namespace naut::xml {

SanitizedName sanitize(const std::string& xml_name, const std::set<std::string>& taken) {
  SanitizedName out;
  std::string n;
  for (char c : xml_name) n += std::isalnum(static_cast<unsigned char>(c)) || c == '_' ? c : '_';
  if (n != xml_name) out.reason = "`" + xml_name + "` is not a valid .ntl name";
  if (n.empty() || std::isdigit(static_cast<unsigned char>(n[0]))) {
    n = "_" + n;
    if (out.reason.empty()) out.reason = "`" + xml_name + "` is not a valid .ntl name";
  }
  while (n.size() >= 2 && n[0] == '_' && n[1] == '_') n.erase(0, 1);
  if (n != xml_name && out.reason.empty()) out.reason = "names starting with `__` are reserved";
  if (auto why = ntl_reserved_reason(n)) {
    if (out.reason.empty()) out.reason = *why;
    while (ntl_reserved_reason(n)) n += '_';
  }
  if (taken.count(n)) {
    std::string base = n;
    int k = 2;
    while (taken.count(n) || ntl_reserved_reason(n)) n = base + "_" + std::to_string(k++);
    if (out.reason.empty())
      out.reason = "`" + base + "` is already taken";
    else
      out.reason += " and `" + base + "` is already taken";
  }
  out.name = n;
  return out;
}

}  // namespace naut::xml
