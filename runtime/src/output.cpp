// The output series: one writer call per output step plus the collection file.
#include "output.hpp"

#include <algorithm>
#include <charconv>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string_view>
#include <system_error>

namespace nrt {

double multiple(std::int64_t k, double interval) {
  const double plain = static_cast<double>(k) * interval;
  // interval = digits / 10^scale exactly as its shortest decimal form says (0.1 = 1 / 10).
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, interval, std::chars_format::scientific);
  if (res.ec != std::errc() || !(interval > 0.0) || k < 0) return plain;
  const std::string_view text(buf, static_cast<std::size_t>(res.ptr - buf));
  const std::size_t e = text.find('e');
  std::int64_t digits = 0;
  int n_frac = -1;  // digits after the point
  for (char c : text.substr(0, e)) {
    if (c == '.') {
      n_frac = 0;
      continue;
    }
    digits = digits * 10 + (c - '0');
    if (n_frac >= 0) ++n_frac;
  }
  const int scale = std::max(n_frac, 0) - std::atoi(text.data() + e + 1);
  constexpr std::int64_t exact = std::int64_t{1} << 53;  // integers a double holds exactly
  if (scale <= 0 || scale > 22 || digits >= exact || (k != 0 && digits > exact / k)) return plain;
  double pow10 = 1.0;
  for (int s = 0; s < scale; ++s) pow10 *= 10.0;  // exact up to 1e22
  return static_cast<double>(digits * k) / pow10;
}

double OutputClock::next(double now, double interval) {
  if (st_.count == 0 || interval != st_.interval) st_ = {now, interval, 0};
  ++st_.count;
  return st_.anchor + multiple(st_.count, st_.interval);
}

std::optional<io::Error> Output::open(Format format, const std::string& dir,
                                      const std::string& name, bool restart,
                                      std::int64_t first_index) {
  format_ = format;
  dir_ = dir;
  name_ = name;
  if (format == Format::none) return std::nullopt;
  if (auto e = io::ensure_directory(dir)) return e;
  io::remove_stale_temporaries(dir);  // a killed run's half-written files
  if (format == Format::hdf5) return h5_.open(dir + "/" + name + ".h5", restart);
  if (restart) load_pvd(first_index);
  return std::nullopt;
}

/// Keeps the entries of an existing CASE.pvd whose file is step_NNNNNN.vtk with NNNNNN below
/// `first_index` (the restart continues the series after them).
void Output::load_pvd(std::int64_t first_index) {
  std::ifstream in(dir_ + "/" + name_ + ".pvd");
  if (!in) return;
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  for (std::size_t at = text.find("<DataSet"); at != std::string::npos;
       at = text.find("<DataSet", at + 1)) {
    const std::size_t ts = text.find("timestep=\"", at), fs = text.find("file=\"", at);
    const std::size_t close = text.find("/>", at);
    if (ts == std::string::npos || fs == std::string::npos || ts > close || fs > close) continue;
    const double time = std::strtod(text.c_str() + ts + 10, nullptr);
    const std::size_t fe = text.find('"', fs + 6);
    const std::string file = text.substr(fs + 6, fe - fs - 6);
    if (file.size() < 15 || file.compare(0, 5, "step_") != 0) continue;
    const long long index = std::strtoll(file.c_str() + 5, nullptr, 10);
    if (index < first_index) pvd_.emplace_back(time, file);
  }
}

std::optional<io::Error> Output::write(const io::SnapshotView& v, std::string& file) {
  if (format_ == Format::none) return std::nullopt;
  if (format_ == Format::hdf5) {
    file = dir_ + "/" + name_ + ".h5:" + io::step_name(v.output_index);
    if (auto e = h5_.append(v)) return e;
    last_ = file;
    return std::nullopt;
  }
  const std::string base = io::step_name(v.output_index, ".vtk");
  file = dir_ + "/" + base;
  if (auto e = io::write_vtk(file, v, format_ == Format::vtk_binary)) return e;
  while (!pvd_.empty() && pvd_.back().second >= base) pvd_.pop_back();
  pvd_.emplace_back(v.time, base);
  if (auto e = io::write_pvd(dir_ + "/" + name_ + ".pvd", pvd_)) return e;
  last_ = file;
  return std::nullopt;
}

}  // namespace nrt
