// Legacy VTK 4.2 POLYDATA writer (ASCII and big-endian BINARY) and the .pvd collection writer.
#include <bit>
#include <cstring>

#include <fmt/format.h>

#include "io_detail.hpp"

namespace nrt::io {
namespace {

using detail::AtomicFile;

/// Emits header lines and data blocks in ASCII or BINARY form into an AtomicFile.
class VtkOut {
 public:
  VtkOut(AtomicFile& file, bool binary) : file_(file), out_(file.buffer()), binary_(binary) {}

  void line(std::string_view text) {
    out_.append(text);
    out_ += '\n';
  }

  /// `count` tuples of `width` doubles taken from `tuple(k, double* out)`; one tuple a line.
  template <class Tuple>
  void doubles(std::size_t count, int width, Tuple&& tuple) {
    double t[9];
    for (std::size_t k = 0; k < count; ++k) {
      tuple(k, t);
      for (int c = 0; c < width; ++c) {
        if (binary_) {
          detail::append_be64(out_, std::bit_cast<std::uint64_t>(t[c]));
        } else {
          if (c > 0) out_ += ' ';
          detail::append_double(out_, t[c]);
        }
      }
      if (!binary_) out_ += '\n';
      file_.maybe_flush();
    }
    if (binary_) out_ += '\n';
  }

  /// `count` integers of `bytes` (4 or 8) bytes each from `value(k)`, `per_line` a line in ASCII.
  template <class Value>
  void integers(std::size_t count, int bytes, int per_line, Value&& value) {
    for (std::size_t k = 0; k < count; ++k) {
      const std::int64_t v = value(k);
      if (binary_) {
        if (bytes == 8)
          detail::append_be64(out_, static_cast<std::uint64_t>(v));
        else
          detail::append_be32(out_, static_cast<std::uint32_t>(v));
      } else {
        fmt::format_to(std::back_inserter(out_), "{}", v);
        out_ += (k + 1) % static_cast<std::size_t>(per_line) == 0 ? '\n' : ' ';
      }
      file_.maybe_flush();
    }
    if (binary_ || count % static_cast<std::size_t>(per_line) != 0) out_ += '\n';
  }

 private:
  AtomicFile& file_;
  std::string& out_;
  bool binary_;
};

std::string title_of(std::string_view case_name) {
  std::string title = "nauticle case ";
  for (char c : case_name.substr(0, 200)) title += (c > 0x20 && c < 0x7f) ? c : '_';
  return title;
}

void write_global(VtkOut& out, std::string_view prefix, const Global& g) {
  out.line(fmt::format("{}{} {} 1 double", prefix, g.name, g.components));
  out.doubles(1, g.components, [&](std::size_t, double* t) {
    std::memcpy(t, g.value.data(), sizeof(double) * static_cast<std::size_t>(g.components));
  });
}

void write_field_data(VtkOut& out, const SnapshotView& s) {
  out.line(fmt::format("FIELD FieldData {}", 4 + s.globals.size() + s.state.size()));
  out.line("time 1 1 double");
  out.doubles(1, 1, [&](std::size_t, double* t) { t[0] = s.time; });
  out.line("step 1 1 vtktypeint64");
  out.integers(1, 8, 1, [&](std::size_t) { return s.step; });
  out.line("__dim 1 1 int");
  out.integers(1, 4, 1, [&](std::size_t) { return s.dim; });
  out.line("__output_index 1 1 vtktypeint64");
  out.integers(1, 8, 1, [&](std::size_t) { return s.output_index; });
  for (const Global& g : s.globals) write_global(out, "", g);
  for (const Global& g : s.state) write_global(out, "__", g);
}

void write_geometry(VtkOut& out, const SnapshotView& s) {
  const auto dim = static_cast<std::size_t>(s.dim);
  out.line(fmt::format("POINTS {} double", s.n));
  out.doubles(s.n, 3, [&](std::size_t k, double* t) {
    for (std::size_t c = 0; c < 3; ++c) t[c] = c < dim ? s.r[k * dim + c] : 0.0;
  });
  out.line(fmt::format("VERTICES {} {}", s.n, 2 * s.n));
  out.integers(2 * s.n, 4, 2, [](std::size_t k) -> std::int64_t {
    return k % 2 == 0 ? 1 : static_cast<std::int64_t>(k / 2);
  });
}

void write_point_data(VtkOut& out, const SnapshotView& s) {
  out.line(fmt::format("POINT_DATA {}", s.n));
  out.line(fmt::format("FIELD FieldData {}", 2 + s.fields.size()));
  out.line(fmt::format("id 1 {} vtktypeint64", s.n));
  out.integers(s.n, 8, 1, [&](std::size_t k) { return s.id[k]; });
  out.line(fmt::format("gid 1 {} int", s.n));
  out.integers(s.n, 4, 1, [&](std::size_t k) { return s.gid[k]; });
  for (const ArrayView& a : s.fields) {
    out.line(fmt::format("{} {} {} double", a.name, a.components, s.n));
    const auto stride = static_cast<std::size_t>(a.dim_components);
    out.doubles(s.n, a.components, [&](std::size_t k, double* t) {
      detail::pad_tuple(a.data + k * stride, a.components, s.dim, t);
    });
  }
}

std::string xml_escape(std::string_view text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

}  // namespace

std::optional<Error> write_vtk(const std::string& path, const SnapshotView& s, bool binary) {
  if (auto e = detail::check_snapshot(s, path)) return e;
  AtomicFile file;
  if (auto e = file.open(path)) return e;
  VtkOut out(file, binary);
  out.line("# vtk DataFile Version 4.2");
  out.line(title_of(s.case_name));
  out.line(binary ? "BINARY" : "ASCII");
  out.line("DATASET POLYDATA");
  write_field_data(out, s);
  write_geometry(out, s);
  write_point_data(out, s);
  return file.commit();
}

std::optional<Error> write_pvd(const std::string& path,
                               const std::vector<std::pair<double, std::string>>& entries) {
  std::vector<PvdEntry> parts;
  parts.reserve(entries.size());
  for (const auto& [time, file] : entries) parts.push_back(PvdEntry{time, 0, file});
  return write_pvd(path, parts);
}

std::optional<Error> write_pvd(const std::string& path, const std::vector<PvdEntry>& entries) {
  std::string xml =
      "<?xml version=\"1.0\"?>\n"
      "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      "  <Collection>\n";
  for (const auto& e : entries) {
    xml += "    <DataSet timestep=\"";
    detail::append_double(xml, e.time);
    xml += fmt::format("\" group=\"\" part=\"{}\" file=\"{}\"/>\n", e.part, xml_escape(e.file));
  }
  xml += "  </Collection>\n</VTKFile>\n";
  return write_file_atomic(path, xml);
}

}  // namespace nrt::io
