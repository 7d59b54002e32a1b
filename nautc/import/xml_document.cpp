#include "import/xml_document.hpp"

#include <algorithm>
#include <cctype>
#include <cstring>
#include <functional>
#include <pugixml.hpp>
#include <string_view>

namespace naut::xml {

const Leaf* find_leaf(const Section& s, const std::string& tag) {
  for (const Leaf& l : s.leaves)
    if (l.tag == tag) return &l;
  return nullptr;
}

namespace {

bool blank(std::string_view s) {
  return std::all_of(s.begin(), s.end(), [](char c) { return std::isspace((unsigned char)c); });
}

std::string trim(std::string_view s) {
  std::size_t b = 0, e = s.size();
  while (b < e && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
  while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1]))) --e;
  return std::string(s.substr(b, e - b));
}

/// Where an attribute's raw value lies in the file.
struct RawAttr {
  std::string name;
  std::size_t begin = 0, end = 0;
};

/// The attributes of the start tag whose name begins at `off` (pugixml has checked the syntax).
std::vector<RawAttr> scan_attributes(const std::string& t, std::size_t off) {
  std::vector<RawAttr> out;
  std::size_t k = off;
  auto space = [&] {
    while (k < t.size() && std::isspace(static_cast<unsigned char>(t[k]))) ++k;
  };
  while (k < t.size() && !std::isspace((unsigned char)t[k]) && t[k] != '>' && t[k] != '/') ++k;
  while (true) {
    space();
    if (k >= t.size() || t[k] == '>' || t[k] == '/') break;
    RawAttr a;
    std::size_t nb = k;
    while (k < t.size() && t[k] != '=' && !std::isspace((unsigned char)t[k])) ++k;
    a.name = t.substr(nb, k - nb);
    space();
    if (k >= t.size() || t[k] != '=') break;
    ++k;
    space();
    if (k >= t.size() || (t[k] != '"' && t[k] != '\'')) break;
    char q = t[k++];
    a.begin = k;
    while (k < t.size() && t[k] != q) ++k;
    a.end = k;
    if (k < t.size()) ++k;
    out.push_back(std::move(a));
  }
  return out;
}

/// Decodes a raw attribute value as pugixml does (entities, whitespace to spaces), keeping the
/// file offset of each decoded character.
void decode(const std::string& t, std::size_t b, std::size_t e, ValueText& v) {
  std::size_t k = b;
  while (k < e) {
    std::size_t start = k;
    char c = t[k];
    if (c == '&') {
      std::size_t semi = t.find(';', k);
      std::string ent = semi != std::string::npos && semi < e ? t.substr(k + 1, semi - k - 1) : "";
      std::string out;
      if (ent == "lt")
        out = "<";
      else if (ent == "gt")
        out = ">";
      else if (ent == "amp")
        out = "&";
      else if (ent == "quot")
        out = "\"";
      else if (ent == "apos")
        out = "'";
      else if (!ent.empty() && ent[0] == '#')
        out = "\x01";  // numeric: a placeholder
      if (out.empty()) {
        v.text += c;
        ++k;
      } else {
        v.text += out;
        k = semi + 1;
      }
    } else if (c == '\r' && k + 1 < e && t[k + 1] == '\n') {
      v.text += ' ';
      k += 2;
    } else {
      v.text += (c == '\t' || c == '\n' || c == '\r') ? ' ' : c;
      ++k;
    }
    while (v.offsets.size() < v.text.size()) v.offsets.push_back(static_cast<std::uint32_t>(start));
  }
  v.offsets.push_back(static_cast<std::uint32_t>(e));
}

class Reader {
 public:
  Reader(std::uint32_t file, Diagnostics& diags)
      : file_(file), src_(diags.sources().file(file)), diags_(diags) {}

  bool run(XmlCase& out);

 private:
  using Handler = std::function<void(pugi::xml_node)>;
  struct Child {
    std::string_view name;
    Handler handler;
  };

  SourceRange node_range(pugi::xml_node n) const {
    auto off = static_cast<std::size_t>(std::max<std::ptrdiff_t>(n.offset_debug(), 0));
    return offset_range(src_, file_, off, off + std::strlen(n.name()));
  }
  std::uint32_t line_of(pugi::xml_node n) const { return node_range(n).line; }
  std::string where(pugi::xml_node n) const {
    return std::string("<").append(n.name()).append(">");
  }

  void section_start(pugi::xml_node n, Section& s) {
    if (s.present) {
      diags_.error(node_range(n), "repeated " + where(n) + ": give it once");
      return;
    }
    s.present = true;
    s.range = node_range(n);
    s.line = s.range.line;
    no_attributes(n);
  }

  void no_attributes(pugi::xml_node n) {
    for (pugi::xml_attribute a : n.attributes())
      diags_.error(node_range(n),
                   "unexpected attribute `" + std::string(a.name()) + "` on " + where(n));
  }

  void text_content(pugi::xml_node parent, pugi::xml_node c) {
    if (blank(c.value())) return;
    diags_.error(node_range(parent), "unexpected text inside " + where(parent) + ": `" +
                                         trim(c.value()).substr(0, 40) + "`");
  }

  std::vector<std::string> comment_lines(pugi::xml_node c) const {
    std::vector<std::string> out;
    std::string_view s = c.value();
    std::size_t b = 0;
    while (b <= s.size()) {
      std::size_t e = s.find('\n', b);
      if (e == std::string_view::npos) e = s.size();
      std::string line = trim(s.substr(b, e - b));
      if (!line.empty()) out.push_back(line);
      b = e + 1;
    }
    return out;
  }

  /// Runs `children` handlers on the element children of `n`; anything else is an error.
  void container(pugi::xml_node n, const std::vector<Child>& children, std::string hint = "");
  /// Reads the leaves of a section: any tag (`fixed` empty) or only those in `fixed`.
  void leaves(pugi::xml_node n, Section& s, const std::vector<std::string_view>& fixed,
              const std::vector<std::string_view>& extra_attrs);
  std::optional<Leaf> leaf(pugi::xml_node n, const std::vector<std::string_view>& extra_attrs);
  void grid(pugi::xml_node n);
  void read_simulation(pugi::xml_node root);

  std::uint32_t file_;
  const SourceFile& src_;
  Diagnostics& diags_;
  XmlCase* out_ = nullptr;
};

void Reader::container(pugi::xml_node n, const std::vector<Child>& children, std::string hint) {
  for (pugi::xml_node c : n.children()) {
    if (c.type() == pugi::node_pcdata || c.type() == pugi::node_cdata) {
      text_content(n, c);
      continue;
    }
    if (c.type() != pugi::node_element) continue;
    auto it = std::find_if(children.begin(), children.end(),
                           [&](const Child& ch) { return ch.name == c.name(); });
    if (it != children.end()) {
      it->handler(c);
      continue;
    }
    std::string allowed;
    for (const Child& ch : children)
      allowed.append(allowed.empty() ? "<" : ", <").append(ch.name).append(">");
    std::string msg = "unknown tag " + where(c) + " in " + where(n) + " (expected " + allowed + ")";
    std::string_view name = c.name();
    if (name == "function_space" || name == "functions" || name == "solver")
      msg += "; " + where(c) + " belongs to the 2016 form, which the importer does not read";
    diags_.error(node_range(c), msg + hint);
  }
}

std::optional<Leaf> Reader::leaf(pugi::xml_node n, const std::vector<std::string_view>& extra) {
  Leaf l;
  l.tag = n.name();
  l.tag_range = node_range(n);
  l.line = l.tag_range.line;
  auto raw = scan_attributes(src_.text, static_cast<std::size_t>(n.offset_debug()));
  bool ok = true, has_value = false;
  std::vector<std::string> seen;
  for (pugi::xml_attribute a : n.attributes()) {
    std::string name = a.name();
    if (std::find(seen.begin(), seen.end(), name) != seen.end()) {
      diags_.error(l.tag_range, "repeated attribute `" + name + "` on " + where(n));
      ok = false;
      continue;
    }
    seen.push_back(name);
    bool known = name == "value" || std::find(extra.begin(), extra.end(), name) != extra.end();
    if (!known) {
      diags_.error(l.tag_range, "unknown attribute `" + name + "` on " + where(n));
      ok = false;
      continue;
    }
    ValueText v;
    v.file = file_;
    v.source = &src_;
    auto r = std::find_if(raw.begin(), raw.end(), [&](const RawAttr& x) { return x.name == name; });
    if (r != raw.end()) decode(src_.text, r->begin, r->end, v);
    if (r == raw.end() || v.text != a.value()) {  // fall back: every character at the value start
      std::size_t at = r != raw.end() ? r->begin : static_cast<std::size_t>(n.offset_debug());
      v.text = a.value();
      v.offsets.assign(v.text.size() + 1, static_cast<std::uint32_t>(at));
    }
    if (name == "value") {
      l.value = std::move(v);
      has_value = true;
    } else if (name == "condition") {
      l.condition = std::move(v);
    } else {
      l.symmetric = std::move(v);
    }
  }
  for (pugi::xml_node c : n.children()) {
    if (c.type() == pugi::node_element) {
      diags_.error(node_range(c), "unexpected " + where(c) + " inside " + where(n) +
                                      " (an entry is a single <NAME value=\"...\"/>)");
      ok = false;
    } else if (c.type() == pugi::node_pcdata || c.type() == pugi::node_cdata) {
      if (!blank(c.value())) ok = false;
      text_content(n, c);
    }
  }
  if (!has_value && ok) {
    diags_.error(l.tag_range, where(n) + " has no `value` attribute");
    ok = false;
  }
  if (!ok) return std::nullopt;
  return l;
}

void Reader::leaves(pugi::xml_node n, Section& s, const std::vector<std::string_view>& fixed,
                    const std::vector<std::string_view>& extra) {
  section_start(n, s);
  std::vector<std::string> pending;
  Leaf* last = nullptr;
  for (pugi::xml_node c : n.children()) {
    if (c.type() == pugi::node_comment) {
      auto lines = comment_lines(c);
      bool same_line = last && offset_range(src_, file_, (std::size_t)c.offset_debug(),
                                            (std::size_t)c.offset_debug())
                                       .line == last->line;
      auto& into = same_line ? last->comments : pending;
      into.insert(into.end(), lines.begin(), lines.end());
      continue;
    }
    if (c.type() == pugi::node_pcdata || c.type() == pugi::node_cdata) text_content(n, c);
    if (c.type() != pugi::node_element) continue;
    if (!fixed.empty() && std::find(fixed.begin(), fixed.end(), c.name()) == fixed.end()) {
      std::string allowed;
      for (auto f : fixed) allowed += (allowed.empty() ? "<" : ", <") + std::string(f) + ">";
      diags_.error(node_range(c),
                   "unknown tag " + where(c) + " in " + where(n) + " (expected " + allowed + ")");
      continue;
    }
    if (!fixed.empty() && find_leaf(s, c.name())) {
      diags_.error(node_range(c), "repeated " + where(c) + " in " + where(n) + ": give it once");
      continue;
    }
    auto l = leaf(c, extra);
    last = nullptr;
    if (!l) continue;
    l->comments.insert(l->comments.begin(), pending.begin(), pending.end());
    pending.clear();
    s.leaves.push_back(std::move(*l));
    last = &s.leaves.back();
  }
}

void Reader::grid(pugi::xml_node n) {
  Section g;
  leaves(n, g, {"gid", "gpos", "gsize", "goffset", "gip_dist", "file"}, {});
  out_->grids.push_back(std::move(g));
}

void Reader::read_simulation(pugi::xml_node root) {
  XmlCase& out = *out_;
  auto fixed = [this](Section& s, std::vector<std::string_view> tags) {
    return [this, &s, tags](pugi::xml_node n) { leaves(n, s, tags, {}); };
  };
  auto free_leaves = [this](Section& s, std::vector<std::string_view> extra) {
    return [this, &s, extra](pugi::xml_node n) { leaves(n, s, {}, extra); };
  };
  auto particle_system = [&](pugi::xml_node n) {
    section_start(n, out.particle_system);
    container(n, {{"domain", fixed(out.domain, {"minimum", "maximum", "cell_size", "boundary"})},
                  {"grid", [this](pugi::xml_node g) { grid(g); }}});
  };
  auto workspace = [&](pugi::xml_node n) {
    no_attributes(n);
    container(n, {{"constants", free_leaves(out.constants, {})},
                  {"variables", free_leaves(out.variables, {})},
                  {"particle_system", particle_system},
                  {"fields", free_leaves(out.fields, {"symmetric"})}});
  };
  container(root, {{"initial_condition", fixed(out.initial_condition, {"file"})},
                   {"case",
                    [&](pugi::xml_node n) {
                      section_start(n, out.case_);
                      container(n, {{"workspace", workspace},
                                    {"equations", free_leaves(out.equations, {"condition"})}});
                    }},
                   {"parameter_space", fixed(out.parameter_space,
                                             {"simulated_time", "print_interval", "confirm_on_exit",
                                              "output_format", "file_start"})}});
}

bool Reader::run(XmlCase& out) {
  out_ = &out;
  pugi::xml_document doc;
  const unsigned opts = pugi::parse_default | pugi::parse_comments;
  pugi::xml_parse_result res =
      doc.load_buffer(src_.text.data(), src_.text.size(), opts, pugi::encoding_utf8);
  if (!res) {
    std::string d = res.description();
    if (!d.empty()) d[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(d[0])));
    auto off = static_cast<std::size_t>(std::max<std::ptrdiff_t>(res.offset, 0));
    off = std::min(off, src_.text.size());
    diags_.error(offset_range(src_, file_, off, off + 1), "malformed XML: " + d);
    return false;
  }
  int errors = diags_.error_count();
  pugi::xml_node root;
  for (pugi::xml_node c : doc.children()) {
    if (c.type() != pugi::node_element) continue;
    if (root) {
      diags_.error(node_range(c), "a second top-level element " + where(c) +
                                      ": the file must hold one <simulation>");
      continue;
    }
    root = c;
  }
  if (std::string_view(root.name()) != "simulation") {
    diags_.error(node_range(root),
                 "the top-level element is " + where(root) + ", expected <simulation>");
    return false;
  }
  out.root_range = node_range(root);
  no_attributes(root);
  read_simulation(root);
  return diags_.error_count() == errors;
}

}  // namespace

bool read_xml_case(std::uint32_t file, Diagnostics& diags, XmlCase& out) {
  Reader r(file, diags);
  return r.run(out);
}

}  // namespace naut::xml
