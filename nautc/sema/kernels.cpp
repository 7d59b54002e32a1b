#include "sema/kernels.hpp"

#include <array>

#include "nrt/kernels.hpp"

namespace naut::sema {

namespace {

constexpr std::array<std::string_view, 8> family_names = {
    "quadratic", "cubic", "wendland_c2", "wendland_c4", "quintic", "gaussian", "tophat", "cone"};

struct OriginalName {
  std::string_view prefix;  ///< the name without its dimension digit and serial number
  KernelFamily family;
};
constexpr std::array<OriginalName, 6> original_names = {{
    {"Wp222", KernelFamily::quadratic},
    {"Wp322", KernelFamily::cubic},
    {"Wp522", KernelFamily::wendland_c2},
    {"We210", KernelFamily::gaussian},
    {"Wp011", KernelFamily::tophat},
    {"Wp111", KernelFamily::cone},
}};

std::optional<KernelInfo> find_original(std::string_view name) {
  if (name.size() != 7 || name[6] != '0') return std::nullopt;
  const char d = name[5];
  if (d < '1' || d > '3') return std::nullopt;
  for (const auto& o : original_names)
    if (name.substr(0, 5) == o.prefix) return KernelInfo{o.family, d - '0'};
  return std::nullopt;
}

/// What a kernel call computes: W, dW/dd or (dW/dd) / d.
enum class Form { w, dw, dw_over_d };

template <class K>
double eval_form(Form f, double d, double R) {
  return f == Form::w ? K::w(d, R) : f == Form::dw ? K::dw(d, R) : K::dw_over_d(d, R);
}

template <template <int> class K>
double eval(int dim, Form f, double d, double R) {
  switch (dim) {
    case 1:
      return eval_form<K<1>>(f, d, R);
    case 2:
      return eval_form<K<2>>(f, d, R);
    default:
      return eval_form<K<3>>(f, d, R);
  }
}

double evaluate(KernelInfo k, Form form, double d, double R) {
  namespace nk = nrt::kernels;
  switch (k.family) {
    case KernelFamily::quadratic:
      return eval<nk::quadratic>(k.dim, form, d, R);
    case KernelFamily::cubic:
      return eval<nk::cubic>(k.dim, form, d, R);
    case KernelFamily::wendland_c2:
      return eval<nk::wendland_c2>(k.dim, form, d, R);
    case KernelFamily::wendland_c4:
      return eval<nk::wendland_c4>(k.dim, form, d, R);
    case KernelFamily::quintic:
      return eval<nk::quintic>(k.dim, form, d, R);
    case KernelFamily::gaussian:
      return eval<nk::gaussian>(k.dim, form, d, R);
    case KernelFamily::tophat:
      return eval<nk::tophat>(k.dim, form, d, R);
    case KernelFamily::cone:
      return eval<nk::cone>(k.dim, form, d, R);
  }
  return 0.0;
}

}  // namespace

std::optional<KernelInfo> find_kernel(std::string_view name, int case_dim) {
  if (auto k = find_original(name)) return k;
  int dim = case_dim;
  std::string_view base = name;
  if (name.size() > 3 && name[name.size() - 3] == '_' && name.back() == 'd') {
    const char d = name[name.size() - 2];
    if (d >= '1' && d <= '3') {
      dim = d - '0';
      base = name.substr(0, name.size() - 3);
    }
  }
  for (std::size_t f = 0; f < family_names.size(); ++f)
    if (base == family_names[f]) return KernelInfo{static_cast<KernelFamily>(f), dim};
  return std::nullopt;
}

bool is_kernel_name(std::string_view name) {
  return find_kernel(name, 3).has_value();
}

const std::vector<std::string>& kernel_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (auto f : family_names) {
      out.emplace_back(f);
      for (const char* s : {"_1d", "_2d", "_3d"}) out.push_back(std::string(f) + s);
    }
    for (const auto& o : original_names)
      for (char d : {'1', '2', '3'}) out.push_back(std::string(o.prefix) + d + '0');
    return out;
  }();
  return names;
}

std::optional<KernelInfo> kernel_from_id(int id) {
  const int family = id / 4, dim = id % 4;
  if (id < 0 || family >= static_cast<int>(family_names.size()) || dim < 1) return std::nullopt;
  return KernelInfo{static_cast<KernelFamily>(family), dim};
}

std::string_view family_name(KernelFamily family) {
  return family_names[static_cast<std::size_t>(family)];
}

double kernel_value(KernelInfo k, double d, double R) {
  return evaluate(k, Form::w, d, R);
}
double kernel_derivative(KernelInfo k, double d, double R) {
  return evaluate(k, Form::dw, d, R);
}
double kernel_derivative_over_d(KernelInfo k, double d, double R) {
  return evaluate(k, Form::dw_over_d, d, R);
}

}  // namespace naut::sema
