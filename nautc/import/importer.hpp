#pragma once
/// Internal to the XML importer: the Importer behind naut::import_xml. import.cpp holds the
/// workspace (constants, variables, fields), the equations and the assembly of the module;
/// import_setup.cpp the domain, the particle sets and the parameter space.
#include <map>
#include <set>

#include "import/import.hpp"
#include "import/xml_convert.hpp"
#include "import/xml_document.hpp"
#include "import/xml_errata.hpp"

namespace naut::xml {

/// One axis of an original <grid> as pmGrid builds it: `nodes` nodes at gpos + step·(k + 1/2).
struct GridAxis {
  long nodes = 0;
  double step = 0;
  bool offset = false;  ///< a nonzero <goffset> changed the count and the spacing
};
/// The original's node placement along one axis (pmGrid::initialize_direction); nullopt when the
/// axis has no nodes (or, with an offset, too few to space).
std::optional<GridAxis> original_grid_axis(double size, double dist, double offset);

class Importer {
 public:
  Importer(std::uint32_t file, Diagnostics& diags, ImportReport& report);
  bool run(ast::Module& out);

 private:
  struct Decl {
    const Leaf* leaf = nullptr;
    int symbol = -1;  ///< index into symbols_, -1 when dropped
    std::optional<OExpr> value;
  };

  // import.cpp
  bool check_required();
  void declare(const Section& s, SymKind kind);
  void declare_one(const Leaf& leaf, SymKind kind);
  void parse_values();
  void parse_equations();
  std::optional<Tensor> lookup_value(const std::string& xml_name, std::string& why);
  void set_scope(SymKind kind, int visible, const std::string& section);
  void convert_globals();
  void convert_fields();
  void convert_equations();
  std::optional<ast::Equation> convert_equation(const EquationText& q);
  ast::ExprPtr equation_rhs(const EquationText& q, const Symbol* target);
  void report_equation_notes();
  void report_literals();
  void assemble(ast::Module& out);
  void note(std::uint32_t line, std::string text) { report_.entries.push_back({line, text}); }
  const Symbol* symbol(const std::string& xml_name) const { return ctx_.find(xml_name); }

  // import_setup.cpp
  const std::optional<OExpr>& parsed(const Leaf& leaf);
  std::optional<Tensor> number_value(const Leaf& leaf, const std::string& what);
  bool find_dimension();
  void convert_domain();
  ast::ExprPtr convert_boundary(const Leaf& boundary);
  ast::ExprPtr physical_bound(const Leaf& bound, const Tensor& cells, int axis);
  ast::ExprPtr component(const Leaf& leaf, const OExpr& e, int axis, bool broadcast);
  void convert_grids();
  // import_lattice.cpp
  struct LatticeInputs {
    const Leaf *pos = nullptr, *size = nullptr, *dist = nullptr, *off = nullptr;
    Tensor p, s, d, o;
  };
  struct LatticeAxes {
    std::vector<GridAxis> axes;
    std::vector<ast::ExprPtr> origin, extent, spacing;
    bool keep_dist = true, keep_size = true;  ///< <gip_dist>, <gsize> kept as written
  };
  bool lattice_inputs(const Section& g, LatticeInputs& in);
  bool lattice_axes(const LatticeInputs& in, LatticeAxes& out);
  ast::ExprPtr whole_value(const Leaf& leaf);
  void convert_lattice(const Section& g, std::size_t index, int gid);
  void report_lattice(const LatticeInputs& in, const std::vector<GridAxis>& axes, std::size_t index,
                      int gid);
  void convert_point_file(const Section& g, int gid, const Leaf& file);
  bool check_path(const Leaf& file, const std::string& path);
  bool check_point_file(const Leaf& file, const std::string& path);
  void hot_start();
  void convert_parameters();
  std::optional<int> whole_number(const Leaf& leaf, const std::string& what);

  std::uint32_t file_;
  Diagnostics& diags_;
  ImportReport& report_;
  const SourceFile& src_;
  XmlCase xml_;
  std::vector<Symbol> symbols_;
  std::vector<Decl> decls_;
  std::set<std::string> taken_;
  std::map<int, std::optional<Tensor>> values_;  ///< evaluated constants / variables
  std::set<int> evaluating_;
  std::map<const Leaf*, std::optional<OExpr>> parsed_;  ///< domain, grid, parameter leaves
  std::vector<EquationText> eqs_;
  std::set<std::string> labels_;
  int dim_ = 0;
  bool writes_r_ = false;
  int symmetric_axes_ = 0;
  ConvertContext ctx_;

  // the module's parts, in print order
  std::vector<ast::Item> globals_, setup_, particles_, fields_, tail_;
  std::vector<ast::Equation> equations_;
  SourceRange step_range_;
};

/// "1.5", "-5", "0.072": the shortest spelling that reads back as `v`.
std::string shortest(double v);

}  // namespace naut::xml
