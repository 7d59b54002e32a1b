#include "import/xml_errata.hpp"

#include <algorithm>
#include <cctype>
#include <map>

namespace naut::xml {

namespace {

std::string stripped(const std::string& s) {
  std::string out;
  for (char c : s)
    if (!std::isspace(static_cast<unsigned char>(c))) out += c;
  return out;
}

constexpr std::string_view known_if = "if(eq(gid,2),R_w*0.002*m+0.15)";

/// In `e` (a chain of binary operators), removes the first `LEAF*` of the leftmost product:
/// `R_w*0.002*m+0.15` → `0.002*m+0.15`, `first` = `R_w`.
bool split_first_product(OExpr& e, OExpr& first) {
  if (e.kind != OExpr::Kind::binary) return false;
  OExpr& lhs = e.args[0];
  if (e.op == '*' && (lhs.kind == OExpr::Kind::name || lhs.kind == OExpr::Kind::number)) {
    first = std::move(lhs);
    OExpr rest = std::move(e.args[1]);
    e = std::move(rest);
    return true;
  }
  if (!split_first_product(lhs, first)) return false;
  e.range = SourceRange::span(e.args[0].range, e.args[1].range);
  e.source = e.args[0].source + e.op + e.args[1].source;
  return true;
}

bool is_call(const std::optional<OExpr>& e, std::string_view key) {
  return e && e->kind == OExpr::Kind::call && function_key(e->text) == key;
}

bool is_name(const OExpr& e, const std::string& n) {
  return e.kind == OExpr::Kind::name && e.text == n;
}

/// `wp_9`, `wp-10` → `wp`; names not ending in digits have no family.
std::string family(const std::string& name) {
  std::size_t e = name.size();
  while (e > 0 && std::isdigit(static_cast<unsigned char>(name[e - 1]))) --e;
  if (e == name.size()) return "";
  while (e > 0 && (name[e - 1] == '_' || name[e - 1] == '-')) --e;
  return name.substr(0, e);
}

void fix_sfm_target(std::vector<EquationText>& eqs, ImportReport& report,
                    const std::vector<std::string>& fields) {
  auto assigned = [&](const std::string& n) {
    return std::any_of(eqs.begin(), eqs.end(), [&](const EquationText& q) { return q.lhs == n; });
  };
  for (std::size_t k = 0; k < eqs.size(); ++k) {
    EquationText& q = eqs[k];
    if (!is_call(q.rhs, "sfm")) continue;
    for (std::size_t m = k + 1; m < eqs.size(); ++m) {
      const EquationText& next = eqs[m];
      if (next.lhs != q.lhs) continue;
      if (!is_call(next.rhs, "euler") || next.rhs->args.size() != 3) break;
      const OExpr& rate = next.rhs->args[1];
      if (!is_name(next.rhs->args[0], q.lhs) || rate.kind != OExpr::Kind::name) break;
      const std::string& y = rate.text;
      bool field = std::find(fields.begin(), fields.end(), y) != fields.end();
      if (y == q.lhs || !field || assigned(y)) break;
      report.entries.push_back(
          {q.line, "equation `" + q.xml_name + "`: `" + q.lhs + "=sfm(...)` overwrote `" + q.lhs +
                       "` with the acceleration sfm returns, while `" + y +
                       "`, which the next integration `" + next.lhs + "=" +
                       stripped(next.rhs->source) + "` reads, was never set; imported as `" + y +
                       " = sfm.sfm(...)` (the paper's erratum)"});
      q.lhs = y;
      break;
    }
  }
}

void fix_missing_condition(std::vector<EquationText>& eqs, ImportReport& report) {
  std::map<std::pair<std::string, std::string>, std::vector<EquationText*>> families;
  for (EquationText& q : eqs) {
    std::string f = family(q.xml_name);
    if (!f.empty()) families[{f, q.lhs}].push_back(&q);
  }
  for (auto& [key, members] : families) {
    std::vector<EquationText*> bare, with;
    for (EquationText* q : members) (q->condition ? with : bare).push_back(q);
    if (bare.size() != 1 || with.size() < 3) continue;
    std::string cond = stripped(with.front()->condition->source);
    bool same = std::all_of(with.begin(), with.end(), [&](const EquationText* q) {
      return stripped(q->condition->source) == cond;
    });
    if (!same) continue;
    EquationText* q = bare.front();
    q->condition = *with.front()->condition;
    report.entries.push_back(
        {q->line, "equation `" + q->xml_name + "` has no condition, unlike the " +
                      std::to_string(with.size()) + " other `" + key.first +
                      "_N` equations that set `" + key.second + "` where `" + cond +
                      "`; imported with that condition (the paper's erratum)"});
  }
}

}  // namespace

void fix_two_argument_if(OExpr& e, const std::string& what, ImportReport& report) {
  for (OExpr& a : e.args) fix_two_argument_if(a, what, report);
  if (e.kind != OExpr::Kind::call || function_key(e.text) != "if" || e.args.size() != 2) return;
  if (stripped(e.source) != known_if) return;
  OExpr first;
  if (!split_first_product(e.args[1], first)) return;
  std::string before = stripped(e.source);
  e.args.insert(e.args.begin() + 1, std::move(first));
  e.source =
      e.text + "(" + e.args[0].source + "," + e.args[1].source + "," + e.args[2].source + ")";
  report.entries.push_back({e.range.line, what + ": `" + before +
                                              "` has two arguments (the original cannot run it); "
                                              "imported as `" +
                                              stripped(e.source) + "` (the paper's erratum)"});
}

void fix_equation_errata(std::vector<EquationText>& eqs, ImportReport& report,
                         const std::vector<std::string>& field_names) {
  fix_sfm_target(eqs, report, field_names);
  fix_missing_condition(eqs, report);
}

}  // namespace naut::xml
