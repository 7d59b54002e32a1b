#pragma once
/// The paper's known errata (reference/paper-cases/README.md), recognised and corrected on the
/// original expressions before translation:
///  1. `if(eq(gid,2),R_w*0.002*m+0.15)`, a two-argument `if`, → `if(eq(gid,2),R_w,0.002*m+0.15)`;
///  2. `v=sfm(...)` followed by `v=euler(v,a,dt)` with `a` never set → `a=sfm(...)`;
///  3. one equation of a numbered family (`wp_1` … `wp_12`) writing the same left side without the
///     condition all its siblings share → that condition added.
///
/// Needs: the parsed equations (and any value, for 1).
/// Guarantees: each correction changes only input that matches the erratum exactly as described
/// and adds a report entry with the XML line; anything else is left for the translator (where a
/// two-argument `if` is an arity error).
#include <optional>
#include <string>
#include <vector>

#include "import/import.hpp"
#include "import/xml_expr.hpp"

namespace naut::xml {

/// One `<NAME value="LHS=RHS" condition="…"/>`, parsed.
struct EquationText {
  std::string xml_name;
  std::uint32_t line = 0;
  std::string lhs;  ///< as written, trimmed
  SourceRange lhs_range;
  std::optional<OExpr> rhs;
  std::optional<OExpr> condition;
  std::string label;  ///< the .ntl equation name
};

/// Erratum 1 inside `e` (anywhere in the tree). `what` names the entry for the report.
void fix_two_argument_if(OExpr& e, const std::string& what, ImportReport& report);

/// Errata 2 and 3. `field_names` are the XML names of the fields.
void fix_equation_errata(std::vector<EquationText>& eqs, ImportReport& report,
                         const std::vector<std::string>& field_names);

}  // namespace naut::xml
