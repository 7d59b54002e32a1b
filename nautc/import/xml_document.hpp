#pragma once
/// Reading an original Nauticle XML file (2017 form) into XmlCase: the schema checked, every
/// entry kept as text with the XML position of each character. No expression is parsed here.
///
/// Needs: the XML file registered in the SourceManager behind `diags`.
/// Guarantees: returns false after reporting (`CASE.xml:LINE:COL: error: …`) malformed XML (with
/// pugixml's error position), a root other than <simulation>, unknown or repeated tags, unknown,
/// repeated or missing attributes and non-empty text content; on success every Leaf has a value.
/// XML comments are kept on the entry they follow on the same line, else on the next entry.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "import/xml_expr.hpp"

namespace naut::xml {

/// `<tag value="…" [condition="…"] [symmetric="…"]/>`
struct Leaf {
  std::string tag;        ///< as written
  SourceRange tag_range;  ///< the tag name
  std::uint32_t line = 0;
  ValueText value;
  std::optional<ValueText> condition;  ///< equations only
  std::optional<ValueText> symmetric;  ///< fields only
  std::vector<std::string> comments;
};

struct Section {
  bool present = false;
  SourceRange range;  ///< the opening tag's name
  std::uint32_t line = 0;
  std::vector<Leaf> leaves;
  std::vector<std::string> comments;
};

struct XmlCase {
  SourceRange root_range;
  Section initial_condition;  ///< leaves: file
  Section case_;              ///< <case> itself (no leaves)
  Section constants, variables, fields, equations;
  Section particle_system;     ///< <particle_system> itself (no leaves)
  Section domain;              ///< leaves: minimum maximum cell_size boundary
  std::vector<Section> grids;  ///< leaves: gid gpos gsize goffset gip_dist file
  Section parameter_space;     ///< leaves: simulated_time print_interval … file_start
};

bool read_xml_case(std::uint32_t file, Diagnostics& diags, XmlCase& out);

/// The leaf called `tag` of a section, or null.
const Leaf* find_leaf(const Section& s, const std::string& tag);

}  // namespace naut::xml
