// Legacy VTK POLYDATA reader (ASCII and BINARY) back into a Snapshot; every malformed input gives a
// located Error. Reads our own files exactly and tolerates common foreign ones (SCALARS/VECTORS/
// TENSORS attributes, float data, other cell sections, 5.x OFFSETS/CONNECTIVITY, METADATA blocks).
#include <bit>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>

#include <fmt/format.h>

#include "io_detail.hpp"

namespace nrt::io::detail {
namespace {

/// A cursor over the file: tokens in text parts, raw bytes in binary blocks; knows where it is.
class Cursor {
 public:
  Cursor(const std::string& file, std::string_view buf) : file_(file), buf_(buf) {}

  /// "file:LINE" before any binary block, "file: byte N" after one.
  std::string where(std::size_t at) const {
    if (binary_seen_) return fmt::format("{}: byte {}", file_, at);
    int line = 1;
    for (std::size_t k = 0; k < at && k < buf_.size(); ++k) line += buf_[k] == '\n';
    return fmt::format("{}:{}", file_, line);
  }
  std::string where() const { return where(token_start_); }

  std::string_view line() {  // the rest of the current line, without '\n' (and '\r')
    token_start_ = pos_;
    const auto end = std::min(buf_.find('\n', pos_), buf_.size());
    std::string_view text = buf_.substr(pos_, end - pos_);
    pos_ = std::min(end + 1, buf_.size());
    if (!text.empty() && text.back() == '\r') text.remove_suffix(1);
    return text;
  }
  std::string_view token() {  // empty at end of file
    while (pos_ < buf_.size() && is_space(buf_[pos_])) ++pos_;
    token_start_ = pos_;
    while (pos_ < buf_.size() && !is_space(buf_[pos_])) ++pos_;
    return buf_.substr(token_start_, pos_ - token_start_);
  }
  std::string_view peek() {
    const std::size_t save = pos_, save_start = token_start_;
    const std::string_view t = token();
    pos_ = save;
    token_start_ = save_start;
    return t;
  }
  /// Binary data starts after the end of the header line.
  void start_binary() {
    while (pos_ < buf_.size() && buf_[pos_] != '\n') ++pos_;
    if (pos_ < buf_.size()) ++pos_;
  }
  const char* bytes(std::size_t count) {  // nullptr if fewer remain
    token_start_ = pos_;
    if (count > buf_.size() - pos_) return nullptr;
    const char* p = buf_.data() + pos_;
    pos_ += count;
    binary_seen_ = true;
    return p;
  }
  std::size_t pos() const { return pos_; }
  std::size_t remaining() const { return buf_.size() - pos_; }

 private:
  static bool is_space(char c) { return c == ' ' || c == '\n' || c == '\t' || c == '\r'; }
  const std::string& file_;
  std::string_view buf_;
  std::size_t pos_ = 0, token_start_ = 0;
  bool binary_seen_ = false;
};

/// A data array as read: integers kept exact in `ints`, floating values in `reals`.
struct RawArray {
  std::string name;
  int components = 1;
  std::size_t tuples = 0;
  bool integer = false;
  std::vector<double> reals;
  std::vector<std::int64_t> ints;
  double at(std::size_t k) const { return integer ? static_cast<double>(ints[k]) : reals[k]; }
};

struct TypeInfo {
  int bytes;  // in BINARY files; 0 if not readable there
  bool integer, is_signed;
};

std::optional<TypeInfo> type_info(std::string_view type) {
  std::string t(type);
  for (char& c : t) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (t == "double") return TypeInfo{8, false, true};
  if (t == "float") return TypeInfo{4, false, true};
  if (t == "vtktypeint64") return TypeInfo{8, true, true};
  if (t == "vtktypeuint64") return TypeInfo{8, true, false};
  if (t == "int") return TypeInfo{4, true, true};
  if (t == "unsigned_int") return TypeInfo{4, true, false};
  if (t == "short") return TypeInfo{2, true, true};
  if (t == "unsigned_short") return TypeInfo{2, true, false};
  if (t == "char") return TypeInfo{1, true, true};
  if (t == "unsigned_char" || t == "bit") return TypeInfo{t == "bit" ? 0 : 1, true, false};
  if (t == "long" || t == "unsigned_long" || t == "vtkidtype")
    return TypeInfo{0, true, t != "unsigned_long"};
  return std::nullopt;
}

class VtkReader {
 public:
  VtkReader(const std::string& path, std::string_view bytes) : path_(path), in_(path_, bytes) {}
  std::variant<Snapshot, Error> run();

 private:
  template <class... Args>
  Error fail(fmt::format_string<Args...> f, Args&&... args) {
    return Error{in_.where() + ": " + fmt::format(f, std::forward<Args>(args)...)};
  }
  std::optional<Error> header();
  std::optional<Error> count(std::string_view what, std::size_t& out);
  std::optional<Error> values(RawArray& a, std::string_view type_name);
  std::optional<Error> ascii_value(RawArray& a, TypeInfo type);
  std::optional<Error> binary_values(RawArray& a, TypeInfo type, std::size_t total);
  std::optional<Error> section(std::string_view key);
  std::optional<Error> field(std::vector<RawArray>& into, std::size_t tuples_expected);
  std::optional<Error> attribute(std::string_view key);
  std::optional<Error> cells();
  std::optional<Error> skip_metadata();
  std::optional<Error> assemble(Snapshot& s);
  std::optional<Error> assemble_globals(Snapshot& s);

  std::string path_;
  Cursor in_;
  bool binary_ = false;
  int version_major_ = 4;
  std::string title_;
  std::optional<RawArray> points_;
  std::vector<RawArray> dataset_fields_, point_arrays_;
  std::optional<std::size_t> point_data_;  // POINT_DATA count, once seen
  bool in_cell_data_ = false;
  std::size_t cell_count_ = 0;
  std::vector<RawArray> ignored_;
};

std::optional<Error> VtkReader::header() {
  const std::string_view first = in_.line();
  constexpr std::string_view magic = "# vtk DataFile Version";
  if (!first.starts_with(magic))
    return fail("not a legacy VTK file (expected '{}', found '{}')", magic, printable(first));
  std::string_view version = first.substr(magic.size());
  while (!version.empty() && version.front() == ' ') version.remove_prefix(1);
  if (version.empty() || version[0] < '1' || version[0] > '9')
    return fail("unreadable VTK version '{}'", printable(version));
  version_major_ = version[0] - '0';
  title_ = std::string(in_.line());
  const std::string_view mode = in_.line();
  if (mode != "ASCII" && mode != "BINARY")
    return fail("expected ASCII or BINARY, found '{}'", printable(mode));
  binary_ = mode == "BINARY";
  const std::string_view dataset = in_.token(), kind = in_.token();
  if (dataset != "DATASET" || kind != "POLYDATA")
    return fail("expected 'DATASET POLYDATA', found '{} {}'", printable(dataset), printable(kind));
  return std::nullopt;
}

std::optional<Error> VtkReader::count(std::string_view what, std::size_t& out) {
  const std::string_view t = in_.token();
  std::uint64_t v = 0;
  const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
  if (t.empty() || ec != std::errc{} || end != t.data() + t.size() || v > (std::uint64_t{1} << 40))
    return fail("expected {}, found '{}'", what, t.empty() ? "end of file" : printable(t));
  out = static_cast<std::size_t>(v);
  return std::nullopt;
}

std::optional<Error> VtkReader::ascii_value(RawArray& a, TypeInfo type) {
  const std::string_view t = in_.token();
  if (t.empty())
    return fail("unexpected end of file in array '{}' ({} of {} values)", a.name,
                a.integer ? a.ints.size() : a.reals.size(), a.components * a.tuples);
  if (type.integer) {
    std::int64_t v = 0;
    const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    if (ec != std::errc{} || end != t.data() + t.size())
      return fail("expected an integer in array '{}', found '{}'", a.name, printable(t));
    a.ints.push_back(v);
    return std::nullopt;
  }
  bool out_of_range = false;
  const auto v = parse_double(t, out_of_range);
  if (out_of_range) return fail("number out of range in array '{}': '{}'", a.name, printable(t));
  if (!v) return fail("expected a number in array '{}', found '{}'", a.name, printable(t));
  if (!std::isfinite(*v)) return fail("non-finite value in array '{}': '{}'", a.name, printable(t));
  a.reals.push_back(*v);
  return std::nullopt;
}

std::optional<Error> VtkReader::binary_values(RawArray& a, TypeInfo type, std::size_t total) {
  if (type.bytes == 0)
    return fail("array '{}': this type cannot be read from a BINARY file", a.name);
  in_.start_binary();
  const std::size_t need = total * static_cast<std::size_t>(type.bytes);
  const char* p = in_.bytes(need);
  if (!p)
    return fail("array '{}' is truncated: {} bytes needed, {} left", a.name, need, in_.remaining());
  for (std::size_t k = 0; k < total; ++k, p += type.bytes) {
    const std::uint64_t raw = load_be(p, type.bytes);
    if (!type.integer) {
      const double v = type.bytes == 8 ? std::bit_cast<double>(raw)
                                       : std::bit_cast<float>(static_cast<std::uint32_t>(raw));
      if (!std::isfinite(v))
        return Error{fmt::format("{}: non-finite value in array '{}'",
                                 in_.where(in_.pos() - need + k * type.bytes), a.name)};
      a.reals.push_back(v);
      continue;
    }
    const int bits = 8 * type.bytes;
    std::int64_t v = static_cast<std::int64_t>(raw);
    if (type.is_signed && bits < 64 && (raw >> (bits - 1)) != 0)
      v = static_cast<std::int64_t>(raw) - (std::int64_t{1} << bits);
    a.ints.push_back(v);
  }
  return std::nullopt;
}

std::optional<Error> VtkReader::values(RawArray& a, std::string_view type_name) {
  const auto type = type_info(type_name);
  if (!type) return fail("unknown data type '{}' for array '{}'", printable(type_name), a.name);
  a.integer = type->integer;
  const std::size_t total = a.tuples * static_cast<std::size_t>(a.components);
  auto reserve = [&] { a.integer ? a.ints.reserve(total) : a.reals.reserve(total); };
  if (binary_) {
    if (total > in_.remaining())  // at least one byte each: reject before allocating
      return fail("array '{}' is truncated: {} values needed, {} bytes left", a.name, total,
                  in_.remaining());
    reserve();
    return binary_values(a, *type, total);
  }
  if (total > in_.remaining() / 2 + 1)  // at least "0 " each
    return fail("array '{}' is truncated: {} values needed, {} bytes left", a.name, total,
                in_.remaining());
  reserve();
  for (std::size_t k = 0; k < total; ++k)
    if (auto e = ascii_value(a, *type)) return e;
  return std::nullopt;
}

std::optional<Error> VtkReader::skip_metadata() {
  // VTK 5.x may follow an array with "METADATA" and lines up to a blank line.
  if (in_.peek() != "METADATA") return std::nullopt;
  in_.token();
  in_.line();
  while (in_.remaining() > 0 && !in_.line().empty()) {
  }
  return std::nullopt;
}

std::optional<Error> VtkReader::field(std::vector<RawArray>& into, std::size_t tuples_expected) {
  in_.token();  // the field's name
  std::size_t arrays = 0;
  if (auto e = count("the number of arrays", arrays)) return e;
  for (std::size_t k = 0; k < arrays; ++k) {
    RawArray a;
    a.name = std::string(in_.token());
    if (a.name.empty()) return fail("expected {} arrays in FIELD, found {}", arrays, k);
    std::size_t components = 0;
    if (auto e = count(fmt::format("the number of components of '{}'", a.name), components))
      return e;
    if (components < 1 || components > 64)
      return fail("array '{}' has {} components", a.name, components);
    a.components = static_cast<int>(components);
    if (auto e = count(fmt::format("the number of tuples of '{}'", a.name), a.tuples)) return e;
    if (tuples_expected != 0 && a.tuples != tuples_expected)
      return fail("array '{}' has {} tuples, expected {}", a.name, a.tuples, tuples_expected);
    if (auto e = values(a, in_.token())) return e;
    into.push_back(std::move(a));
    if (auto e = skip_metadata()) return e;
  }
  return std::nullopt;
}

std::optional<Error> VtkReader::attribute(std::string_view key) {
  if (!point_data_ && !in_cell_data_) return fail("'{}' before POINT_DATA", key);
  RawArray a;
  a.name = std::string(in_.token());
  std::string_view type = in_.token();
  a.components = key == "SCALARS" ? 1 : key == "TENSORS" ? 9 : 3;
  if (key == "SCALARS") {
    if (in_.peek() != "LOOKUP_TABLE") {
      std::size_t c = 0;
      if (auto e = count("the number of components", c)) return e;
      if (c < 1 || c > 4) return fail("SCALARS '{}' has {} components", a.name, c);
      a.components = static_cast<int>(c);
    }
    if (in_.token() != "LOOKUP_TABLE") return fail("expected LOOKUP_TABLE after SCALARS");
    in_.token();
  }
  a.tuples = in_cell_data_ ? cell_count_ : *point_data_;
  if (auto e = values(a, type)) return e;
  (in_cell_data_ ? ignored_ : point_arrays_).push_back(std::move(a));
  return skip_metadata();
}

std::optional<Error> VtkReader::cells() {
  std::size_t n = 0, size = 0;
  if (auto e = count("the number of cells", n)) return e;
  if (auto e = count("the cell list size", size)) return e;
  cell_count_ += version_major_ >= 5 && n > 0 ? n - 1 : n;
  RawArray list;
  list.name = "cells";
  if (version_major_ < 5) {
    list.tuples = size;
    return values(list, "int");
  }
  for (const char* part : {"OFFSETS", "CONNECTIVITY"}) {
    if (in_.token() != part) return fail("expected {}", part);
    list.tuples = part[0] == 'O' ? n : size;
    list.ints.clear();
    if (auto e = values(list, in_.token())) return e;
  }
  return std::nullopt;
}

std::optional<Error> VtkReader::section(std::string_view key) {
  if (key == "FIELD") {
    if (in_cell_data_) return field(ignored_, cell_count_);
    return point_data_ ? field(point_arrays_, *point_data_) : field(dataset_fields_, 0);
  }
  if (key == "POINTS") {
    if (points_) return fail("a second POINTS section");
    RawArray a;
    a.name = "POINTS";
    a.components = 3;
    if (auto e = count("the number of points", a.tuples)) return e;
    if (auto e = values(a, in_.token())) return e;
    points_ = std::move(a);
    return skip_metadata();
  }
  if (key == "VERTICES" || key == "LINES" || key == "POLYGONS" || key == "TRIANGLE_STRIPS")
    return cells();
  if (key == "POINT_DATA" || key == "CELL_DATA") {
    std::size_t n = 0;
    if (auto e = count(fmt::format("the number of {}", key), n)) return e;
    in_cell_data_ = key == "CELL_DATA";
    if (in_cell_data_) {
      if (n != cell_count_) return fail("CELL_DATA {} does not match {} cells", n, cell_count_);
      return std::nullopt;
    }
    if (!points_ || n != points_->tuples)
      return fail("POINT_DATA {} does not match {} points", n, points_ ? points_->tuples : 0);
    point_data_ = n;
    return std::nullopt;
  }
  if (key == "SCALARS" || key == "VECTORS" || key == "NORMALS" || key == "TENSORS")
    return attribute(key);
  return fail("unexpected '{}'", printable(key));
}

std::optional<Error> VtkReader::assemble_globals(Snapshot& s) {
  for (const RawArray& a : dataset_fields_) {
    const std::size_t count = a.tuples * static_cast<std::size_t>(a.components);
    const bool scalar = count == 1;
    auto integer = [&](std::int64_t& out) -> std::optional<Error> {
      if (!scalar || !a.integer)
        return Error{fmt::format("{}: field data '{}' must be one integer", path_, a.name)};
      out = a.ints[0];
      return std::nullopt;
    };
    if (a.name == "time") {
      if (!scalar) return Error{fmt::format("{}: field data 'time' must be one number", path_)};
      s.time = a.at(0);
    } else if (a.name == "step") {
      if (auto e = integer(s.step)) return e;
    } else if (a.name == "__output_index") {
      if (auto e = integer(s.output_index)) return e;
    } else if (a.name == "__dim") {
      std::int64_t dim = 0;
      if (auto e = integer(dim)) return e;
      if (dim < 1 || dim > 3) return Error{fmt::format("{}: dimension {} in '__dim'", path_, dim)};
      s.dim = static_cast<int>(dim);
    } else if (count >= 1 && count <= 9) {  // larger arrays cannot be globals: ignored
      Global g;
      g.components = static_cast<int>(count);
      for (std::size_t k = 0; k < count; ++k) g.value[k] = a.at(k);
      const bool is_state = a.name.starts_with("__");
      g.name = is_state ? a.name.substr(2) : a.name;
      (is_state ? s.state : s.globals).push_back(std::move(g));
    }
  }
  return std::nullopt;
}

std::optional<Error> VtkReader::assemble(Snapshot& s) {
  constexpr std::string_view ours = "nauticle case ";
  if (title_.starts_with(ours)) s.case_name = title_.substr(ours.size());
  if (auto e = assemble_globals(s)) return e;
  const auto dim = static_cast<std::size_t>(s.dim);
  s.n = points_->tuples;
  s.r.resize(s.n * dim);
  for (std::size_t k = 0; k < s.n; ++k)
    for (std::size_t c = 0; c < dim; ++c) s.r[k * dim + c] = points_->at(3 * k + c);
  s.id.resize(s.n);
  s.gid.assign(s.n, 0);
  for (std::size_t k = 0; k < s.n; ++k) s.id[k] = static_cast<std::int64_t>(k);
  for (const RawArray& a : point_arrays_) {
    for (const Array& f : s.fields)
      if (f.name == a.name)
        return Error{fmt::format("{}: point array '{}' appears twice", path_, a.name)};
    if (a.name == "id" || a.name == "gid") {
      if (a.components != 1 || !a.integer)
        return Error{
            fmt::format("{}: point array '{}' must hold one integer per point", path_, a.name)};
      for (std::size_t k = 0; k < s.n; ++k) {
        const std::int64_t v = a.ints[k];
        if (a.name == "id") {
          s.id[k] = v;
        } else if (v < INT32_MIN || v > INT32_MAX) {
          return Error{fmt::format("{}: gid {} of point {} is out of range", path_, v, k)};
        } else {
          s.gid[k] = static_cast<std::int32_t>(v);
        }
      }
      continue;
    }
    if (a.name == "r" && a.components == 3) continue;  // positions as point data (the original's)
    if (a.components != 1 && a.components != 3 && a.components != 9)
      return Error{fmt::format("{}: point array '{}' has {} components (expected 1, 3 or 9)", path_,
                               a.name, a.components)};
    Array f;
    f.name = a.name;
    f.components = a.components;
    f.dim_components = dim_components_of(a.components, s.dim);
    f.data.resize(s.n * static_cast<std::size_t>(f.dim_components));
    double padded[9];
    for (std::size_t k = 0; k < s.n; ++k) {
      for (int c = 0; c < a.components; ++c) padded[c] = a.at(k * a.components + c);
      unpad_tuple(padded, a.components, s.dim, f.data.data() + k * f.dim_components);
    }
    s.fields.push_back(std::move(f));
  }
  return std::nullopt;
}

std::variant<Snapshot, Error> VtkReader::run() {
  if (auto e = header()) return *e;
  for (std::string_view key = in_.token(); !key.empty(); key = in_.token())
    if (auto e = section(key)) return *e;
  if (!points_) return Error{fmt::format("{}: no POINTS section", path_)};
  Snapshot s;
  if (auto e = assemble(s)) return *e;
  return s;
}

}  // namespace

std::variant<Snapshot, Error> read_vtk(const std::string& path, std::string_view bytes) {
  return VtkReader(path, bytes).run();
}

}  // namespace nrt::io::detail
