#pragma once
/// The kernel table: every kernel name the language knows, mapped to a family and a dimension.
///
/// Names (docs/language.md "Kernels"): the families `quadratic cubic wendland_c2 wendland_c4
/// quintic gaussian tophat cone`, each also with a suffix `_1d _2d _3d` (unsuffixed names take the
/// case's dimension), and the original Nauticle's names: `Wp22210 Wp22220 Wp22230` (quadratic),
/// `Wp32210 Wp32220 Wp32230` (cubic), `Wp52210 Wp52220 Wp52230` (wendland_c2),
/// `We21010 We21020 We21030` (gaussian), HEAD's `Wp01110 Wp01120 Wp01130` (tophat) and
/// `Wp11110 Wp11120 Wp11130` (cone); the fourth digit is the dimension.
///
/// A kernel name is a constant: its Symbol (SymbolKind::kernel) holds the kernel id
/// `family * 4 + dim` (a scalar ConstValue), so the code generator maps an id back with
/// kernel_from_id() and calls nrt::kernels::FAMILY<dim>::w / ::dw.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace naut::sema {

enum class KernelFamily : int {
  quadratic,
  cubic,
  wendland_c2,
  wendland_c4,
  quintic,
  gaussian,
  tophat,
  cone,
};

struct KernelInfo {
  KernelFamily family = KernelFamily::cubic;
  int dim = 3;  ///< 1, 2 or 3
  friend bool operator==(const KernelInfo&, const KernelInfo&) = default;
};

/// The kernel a name denotes (`case_dim` for unsuffixed family names); nullopt for other names.
std::optional<KernelInfo> find_kernel(std::string_view name, int case_dim);
bool is_kernel_name(std::string_view name);
/// Every kernel spelling, for "did you mean" suggestions.
const std::vector<std::string>& kernel_names();

constexpr int kernel_id(KernelInfo k) {
  return static_cast<int>(k.family) * 4 + k.dim;
}
/// The inverse of kernel_id(); nullopt when `id` is not a valid kernel id.
std::optional<KernelInfo> kernel_from_id(int id);
/// "quadratic", "cubic", …: the family's name, which is also nrt::kernels' struct name.
std::string_view family_name(KernelFamily family);

/// The kernel's value W(d, R) and derivative dW/dd, as the runtime computes them (sema folds
/// constant kernel calls with these).
double kernel_value(KernelInfo k, double d, double R);
double kernel_derivative(KernelInfo k, double d, double R);
/// (dW/dd) / d, as the runtime's dw_over_d computes it (its limit or 0 at d = 0).
double kernel_derivative_over_d(KernelInfo k, double d, double R);

}  // namespace naut::sema
