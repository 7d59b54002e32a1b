#include "sema/passes/run_output.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include "sema/evaluate.hpp"
#include "sema/lookup.hpp"
#include "sema/passes/typer.hpp"

namespace naut::sema {

namespace {

/// The folded scalar of `e` (nullopt when not constant); reports a non-scalar.
std::optional<double> scalar_value(Context& ctx, const ast::Expr& e, const std::string& what) {
  if (!e.type.known()) return std::nullopt;
  if (e.type.shape != Shape::scalar) {
    ctx.error(e.range, what + " must be a scalar, not " + a_shape(e.type));
    return std::nullopt;
  }
  if (e.type.locality != Locality::constant) return std::nullopt;
  auto v = evaluate(ctx, e);
  return v ? std::optional<double>(v->v[0]) : std::nullopt;
}

void check_run(Context& ctx, const ast::RunDecl& r) {
  if (!r.value) return;
  const bool steps = r.kind == ast::RunKind::steps;
  auto v = scalar_value(ctx, *r.value, steps ? "the number of steps" : "the end time");
  if (!v) return;
  if (steps && (*v < 1 || std::floor(*v) != *v))
    ctx.error(r.value->range,
              "the number of steps must be a positive integer, not " + format_number(*v));
  if (!steps && *v <= 0)
    ctx.error(r.value->range, "the end time must be positive, not " + format_number(*v));
}

void check_fields(Context& ctx, const ast::OutputDecl& o) {
  std::set<std::string> seen;
  for (const auto& f : o.fields) {
    if (!seen.insert(f.name).second) {
      ctx.error(f.range, "field '" + f.name + "' is listed twice");
      continue;
    }
    Lookup l = lookup_name(ctx, 0, f.name);
    if (l.entity.kind != EntityKind::symbol) {
      std::vector<std::string> fields;
      for (const auto& s : ctx.program.symbols)
        if (s.kind == ast::SymbolKind::field) fields.push_back(s.name);
      ctx.error(f.range, "unknown field '" + f.name + "'" + did_you_mean(f.name, fields));
      continue;
    }
    ast::Symbol& s = ctx.program.symbols[static_cast<std::size_t>(l.entity.index)];
    if (s.kind == ast::SymbolKind::field) {
      s.used = true;
    } else if (s.name == "r" || s.name == "id" || s.name == "gid") {
      ctx.error(f.range, "'" + s.name + "' is always written; list only fields");
    } else {
      ctx.error(f.range, "'" + s.name + "' is a " + kind_word(s) +
                             ", not a field (every var is written with each output)");
    }
  }
}

void check_output(Context& ctx, const ast::OutputDecl& o) {
  if (o.every) {
    auto v = scalar_value(ctx, *o.every, "the output interval");
    if (v && *v <= 0)
      ctx.error(o.every->range, "the output interval must be positive, not " + format_number(*v));
  }
  static const std::vector<std::string> formats = {"vtk", "vtk_binary", "hdf5", "none"};
  if (o.format && std::find(formats.begin(), formats.end(), o.format->name) == formats.end())
    ctx.error(o.format->range, "unknown output format '" + o.format->name + "'" +
                                   did_you_mean(o.format->name, formats) +
                                   " (the formats are vtk, vtk_binary, hdf5 and none)");
  check_fields(ctx, o);
}

void check_seed(Context& ctx, const ast::Seed& s) {
  if (!s.value) return;
  auto v = scalar_value(ctx, *s.value, "the seed");
  if (v && (*v < 0 || std::floor(*v) != *v || *v > 9.007199254740992e15))
    ctx.error(s.value->range, "the seed must be a non-negative integer, not " + format_number(*v));
}

}  // namespace

void check_run_output(Context& ctx) {
  if (ctx.program.run) check_run(ctx, *ctx.program.run);
  if (ctx.program.output) check_output(ctx, *ctx.program.output);
  if (ctx.program.seed) check_seed(ctx, *ctx.program.seed);
}

}  // namespace naut::sema
