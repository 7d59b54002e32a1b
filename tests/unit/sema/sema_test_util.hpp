#pragma once
// Helpers for the sema unit tests: analyse an inline case and inspect the result.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "ast/program.hpp"
#include "diag/diagnostics.hpp"
#include "sema/sema.hpp"

namespace naut::test {

struct Analysis {
  SourceManager sources;
  std::unique_ptr<Diagnostics> diags;
  ast::Program program;
  bool ok = false;

  /// Diagnostics::render() of everything reported.
  std::string render() const { return diags->render(); }
  /// The messages of the diagnostics of one severity, in order.
  std::vector<std::string> messages(Severity s) const;
  std::vector<std::string> errors() const { return messages(Severity::error); }
  std::vector<std::string> warnings() const { return messages(Severity::warning); }
  /// The symbol named `name` (asserts it exists).
  const ast::Symbol& symbol(const std::string& name) const;
  /// The right side of the k-th step equation.
  const ast::Expr& rhs(std::size_t k) const;
};

/// Parses `text` as case.ntl and analyses it. Extra module files can be given as
/// {name, text}; they are written to a temporary directory used as the case directory.
std::unique_ptr<Analysis> analyze_text(
    const std::string& text, const std::vector<std::pair<std::string, std::string>>& modules = {});

/// A minimal valid 2-D case header (dimensions, domain, a particle set, run) to which a
/// test appends declarations and a step block.
std::string case_2d(const std::string& body);
std::string case_3d(const std::string& body);

/// A compact, fully parenthesised form of an expression: `(2 * m[j])`, `f(x)`, `[a, b]`,
/// `(c ? a : b)`; fn calls print their expansion as `f(x){...}`.
std::string show(const ast::Expr& e);

/// Calls `f` on every Expr reachable from what the program evaluates: the sites' expressions,
/// fn expansions and pair instances (not fn call arguments, which are left as written).
void for_each_evaluated(const ast::Program& p, const std::function<void(const ast::Expr&)>& f);

/// Whether `haystack` holds a message containing `needle`.
bool has(const std::vector<std::string>& haystack, const std::string& needle);

}  // namespace naut::test
