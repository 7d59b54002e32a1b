#pragma once
/// Helpers of the scheme tests: compile a case under cases/ with the real nautc, run it into a
/// temporary directory with `--format vtk`, and read its legacy-VTK ASCII output.
///
/// Needs: NAUTC (path of bin/nautc) and SCHEME_CASES (the cases/ folder) as compile definitions.
/// Guarantees: every failure (nautc missing or failing, the executable failing, an output
/// file that does not parse) is reported as a gtest failure with the command and its output;
/// nothing is skipped.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace naut::schemes {

/// One array of point data: `comps` values per particle, row-major.
struct Array {
  int comps = 1;
  std::vector<double> v;
  double at(std::size_t particle, int c = 0) const {
    return v[particle * static_cast<std::size_t>(comps) + static_cast<std::size_t>(c)];
  }
};

/// One output step of a case.
struct Snapshot {
  double time = 0;
  std::map<std::string, std::vector<double>> globals;  ///< field data (time, step, every var)
  std::vector<double> points;                          ///< n × 3 (z = 0 in 2-D)
  std::map<std::string, Array> fields;                 ///< point data: id, gid, every field
  std::size_t size() const { return points.size() / 3; }
  double x(std::size_t k, int c) const { return points[3 * k + static_cast<std::size_t>(c)]; }
  double global(const std::string& name, int c = 0) const;  ///< fails the test when missing
  const Array& field(const std::string& name) const;        ///< fails the test when missing
};

/// Parses an ASCII legacy VTK file as our runtime writes it; `error` is set on failure.
Snapshot read_vtk(const std::filesystem::path& file, std::string& error);

/// The result of a run: its output files in step order (empty on failure) and the log.
struct CaseRun {
  bool ok = false;
  std::string log;
  std::vector<std::filesystem::path> outputs;
  Snapshot last() const;             ///< the last output (a failure when there is none)
  Snapshot at(std::size_t k) const;  ///< output k
};

/// Compiles cases/NAME.ntl once per test process; returns the executable ("" after a
/// failure, which is reported).
std::string compile_case(const std::string& name);

/// Compiles (once) and runs a case: `./EXE --out TMP --format vtk --quiet ARGS`.
CaseRun run_case(const std::string& name, const std::string& args = "");

/// Runs a shell command, capturing stdout and stderr; returns its exit status.
int shell(const std::string& command, std::string& output);

}  // namespace naut::schemes
