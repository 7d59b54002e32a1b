#include "sema/passes/domain.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>

#include "sema/evaluate.hpp"
#include "sema/lookup.hpp"
#include "sema/passes/typer.hpp"

namespace naut::sema {

namespace {

const char* axis_name(int k) {
  return k == 0 ? "x" : k == 1 ? "y" : "z";
}

bool check_shape(Context& ctx, const ast::DomainEntry& e, bool scalar_ok) {
  const Type t = e.value->type;
  if (!t.known()) return false;
  if (t.shape == Shape::vector && (t.dim == ctx.dim || !ctx.dim_known)) return true;
  if (t.shape == Shape::scalar && scalar_ok) return true;
  const std::string d = std::to_string(ctx.dim);
  ctx.error(e.value->range, "the domain's '" + e.key.name + "' must be " +
                                (scalar_ok && ctx.dim > 1 ? "a scalar or " : "") + "a vector of " +
                                d + " components in a " + d + "-D case, not " + a_shape(t));
  return false;
}

void check_boundary(Context& ctx, const ast::Expr& e) {
  static const std::vector<std::string> names = {"periodic", "symmetric", "cutoff"};
  std::vector<const ast::Expr*> items;
  if (auto* v = std::get_if<ast::VectorLit>(&e.node)) {
    for (const auto& x : v->elems) items.push_back(x.get());
    if (ctx.dim_known && static_cast<int>(items.size()) != ctx.dim)
      ctx.error(e.range, "the boundary list needs one entry per axis (" + std::to_string(ctx.dim) +
                             "), not " + std::to_string(items.size()));
  } else {
    items.push_back(&e);
  }
  for (const ast::Expr* x : items) {
    auto* n = x ? std::get_if<ast::NameRef>(&x->node) : nullptr;
    if (!n) {
      if (x) ctx.error(x->range, "a boundary is periodic, symmetric or cutoff");
      continue;
    }
    if (std::find(names.begin(), names.end(), n->name) != names.end()) continue;
    ctx.error(x->range, "unknown boundary '" + n->name + "'" + did_you_mean(n->name, names) +
                            " (a boundary is periodic, symmetric or cutoff)");
  }
}

// The runtime's cell list is dense: (n_a + 2) cells along each axis a (one layer of padding
// cells at each end), n_a = floor(extent / cell + 1e-9) (nrt::Domain::cells), indexed by int.
// Each cell costs 9 bytes (two int bounds and a padding flag).
constexpr double max_cells = 2147483647.0;  // INT_MAX: the largest cell index
constexpr double many_cells = 1e8;          // 0.9 GB of cell list: likely a cell set too small

// A large count to two digits: 1.0e12, 2.1e9.
std::string approx(double x) {
  const int e = static_cast<int>(std::floor(std::log10(x)));
  double m = std::round(x / std::pow(10.0, e) * 10.0) / 10.0;
  int shift = 0;
  if (m >= 10.0) m /= 10.0, shift = 1;
  std::string digits = std::to_string(static_cast<int>(std::round(m * 10.0)));
  return digits.substr(0, 1) + "." + digits.substr(1, 1) + "e" + std::to_string(e + shift);
}

void check_cell_count(Context& ctx, const ast::DomainEntry& cell, const std::vector<double>& lo,
                      const std::vector<double>& hi, const std::vector<double>& c) {
  double total = 1;
  std::string grid;
  for (int k = 0; k < ctx.dim; ++k) {
    const auto a = static_cast<std::size_t>(k);
    const double n = std::max(1.0, std::floor((hi[a] - lo[a]) / c[a] + 1e-9));
    total *= n + 2;
    grid += (k ? " x " : "") + format_number(n);
  }
  if (total <= many_cells) return;
  const std::string what =
      "the domain has " + grid + " cells (" + approx(total) + " with the padding layers)";
  const std::string fix =
      "; the cell is likely too small (it needs to be only as large as the largest interaction "
      "radius), or the box too large";
  if (total > max_cells)
    ctx.error(cell.value->range,
              what + ", more than the cell list can index (" + approx(max_cells) + ")" + fix);
  else
    ctx.warning(cell.value->range, what + ": the cell list alone takes " +
                                       format_number(std::round(total * 9.0 / 1e8) / 10.0) + " GB" +
                                       fix);
}

void check_box(Context& ctx, const std::map<std::string, const ast::DomainEntry*>& entries) {
  auto get = [&](const char* k) {
    auto it = entries.find(k);
    return it == entries.end() ? nullptr : it->second;
  };
  const ast::DomainEntry *cell = get("cell"), *lo = get("min"), *hi = get("max");
  const bool cell_ok = cell && check_shape(ctx, *cell, true);
  const bool lo_ok = lo && check_shape(ctx, *lo, ctx.dim == 1);
  const bool hi_ok = hi && check_shape(ctx, *hi, ctx.dim == 1);
  std::vector<double> c = cell_ok ? fold_per_axis(ctx, *cell->value) : std::vector<double>{};
  for (std::size_t k = 0; k < c.size(); ++k)
    if (c[k] <= 0) {
      ctx.error(cell->value->range, "the cell size must be positive, not " + format_number(c[k]));
      c.clear();
      break;
    }
  ctx.cell_size = c;
  if (!lo_ok || !hi_ok) return;
  const auto a = fold_per_axis(ctx, *lo->value), b = fold_per_axis(ctx, *hi->value);
  if (a.empty() || b.empty()) return;
  for (int k = 0; k < ctx.dim; ++k) {
    const double x = a[static_cast<std::size_t>(k)], y = b[static_cast<std::size_t>(k)];
    const std::string axis = ctx.dim > 1 ? std::string(" along ") + axis_name(k) : "";
    if (x >= y) {
      ctx.error(hi->value->range, "the domain's max must be above its min" + axis + " (" +
                                      format_number(y) + " <= " + format_number(x) + ")");
      return;
    }
    if (!c.empty() && y - x < c[static_cast<std::size_t>(k)]) {
      ctx.error(hi->value->range, "the domain is smaller than one cell" + axis + " (" +
                                      format_number(y - x) + " < " +
                                      format_number(c[static_cast<std::size_t>(k)]) + ")");
      return;
    }
  }
  if (!c.empty()) check_cell_count(ctx, *cell, a, b, c);
}

}  // namespace

void check_domain(Context& ctx) {
  const ast::DomainDecl* d = ctx.program.domain;
  if (!d) return;
  static const std::vector<std::string> keys = {"cell", "min", "max", "boundary"};
  std::map<std::string, const ast::DomainEntry*> entries;
  for (const auto& e : d->entries) {
    if (!e.value) continue;
    if (std::find(keys.begin(), keys.end(), e.key.name) == keys.end()) {
      ctx.error(e.key.range, "unknown domain entry '" + e.key.name + "'" +
                                 did_you_mean(e.key.name, keys) +
                                 " (the entries are cell, min, max and boundary)");
      continue;
    }
    auto [it, fresh] = entries.emplace(e.key.name, &e);
    if (!fresh) {
      if (ctx.error(e.key.range, "the domain's '" + e.key.name + "' is given twice"))
        ctx.note(it->second->key.range, "first given here");
      continue;
    }
  }
  for (const auto& k : keys)
    if (!entries.count(k)) ctx.error(ctx.item_range(d), "the domain has no '" + k + "'");
  if (auto it = entries.find("boundary"); it != entries.end())
    check_boundary(ctx, *it->second->value);
  check_box(ctx, entries);
}

}  // namespace naut::sema
