#pragma once
/// XML tag names → .ntl identifiers. An XML name may hold `-`, `.`, `:` or non-ASCII letters, or
/// clash with a .ntl keyword or built-in; none of that may reach the generated C++ unchecked.
///
/// Needs: the names already given out (`taken`).
/// Guarantees: `sanitize` returns an identifier `[A-Za-z_][A-Za-z0-9_]*`, not starting with `__`,
/// not reserved in .ntl and not in `taken`; `reason` says why it differs from the XML name
/// (empty when it does not).
#include <set>
#include <string>

namespace naut::xml {

struct SanitizedName {
  std::string name;
  std::string reason;
};

SanitizedName sanitize(const std::string& xml_name, const std::set<std::string>& taken);

}  // namespace naut::xml
