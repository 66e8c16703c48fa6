#include "learn/demos_io/demo_csv.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>

#include "learn/demos_io/differentiate.h"
#include "runtime/common/atomic_file.h"
#include "runtime/common/bounded_line.h"
#include "runtime/common/error.h"

namespace kg {

bool DemoCsvOptions::IsValid(std::string* error) const {
  std::string why;
  if (derivative_half_window < 1) why = "derivative_half_window must be >= 1";
  if (target_frame == TargetFrame::kGiven && (target.size() < 1 || !target.allFinite())) {
    why = "target_frame kGiven needs a finite target";
  }
  if (error) *error = why;
  return why.empty();
}

namespace {

std::vector<std::string> SplitFields(const std::string& line) {
  std::vector<std::string> out;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, ',')) {
    const auto b = field.find_first_not_of(" \t");
    const auto e = field.find_last_not_of(" \t");
    out.push_back(b == std::string::npos ? "" : field.substr(b, e - b + 1));
  }
  if (!line.empty() && line.back() == ',') out.push_back("");
  return out;
}

// The position column names of the header, in dimension order.
std::vector<std::string> PositionColumns(const std::map<std::string, int>& col,
                                         const std::string& where) {
  std::vector<std::string> names;
  if (col.count("x1")) {
    for (int i = 1; i <= 6 && col.count("x" + std::to_string(i)); ++i)
      names.push_back("x" + std::to_string(i));
    if (col.count("x")) throw InputError(where + ": header mixes 'x' with 'x1', 'x2', ...");
  } else {
    for (const char* n : {"x", "y", "z"}) {
      if (!col.count(n)) break;
      names.push_back(n);
    }
  }
  if (names.empty()) throw InputError(where + ": missing position columns (x[,y[,z]] or x1..xD)");
  return names;
}

}  // namespace

DemoSet ReadDemoCsv(const std::filesystem::path& file, const DemoCsvOptions& options) {
  std::string error;
  KG_CHECK_ARG(options.IsValid(&error), "options: ", error);
  const std::string name = file.string();
  std::ifstream in(file);
  if (!in) throw InputError(name + ": cannot open the demonstration file");
  std::string line;
  int line_no = 0;
  std::vector<std::string> header;
  while (GetBoundedLine(in, &line, name, line_no + 1)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos) continue;
    header = SplitFields(line);
    break;
  }
  const std::string header_where = name + ":" + std::to_string(line_no);
  if (header.empty()) throw InputError(name + ": empty file, expected a header 'demo,t,x,...'");
  std::map<std::string, int> col;
  for (size_t i = 0; i < header.size(); ++i) {
    if (header[i].empty()) throw InputError(header_where + ": empty column name in the header");
    if (!col.emplace(header[i], static_cast<int>(i)).second) {
      throw InputError(header_where + ": column '" + header[i] + "' appears twice");
    }
  }
  for (const char* required : {"demo", "t"}) {
    if (!col.count(required))
      throw InputError(header_where + ": missing column '" + required + "'");
  }
  DemoSet set;
  set.source = name;
  set.position_names = PositionColumns(col, header_where);
  const int D = set.dim();
  int velocities = 0;
  for (const auto& p : set.position_names) velocities += col.count("v" + p) ? 1 : 0;
  if (velocities != 0 && velocities != D) {
    throw InputError(header_where + ": velocity columns must be given for all " +
                     std::to_string(D) + " position columns or for none (found " +
                     std::to_string(velocities) + ")");
  }
  set.velocities_from_file = velocities == D;
  std::vector<int> pos_col, vel_col, extra_col;
  for (const auto& p : set.position_names) {
    pos_col.push_back(col.at(p));
    if (set.velocities_from_file) vel_col.push_back(col.at("v" + p));
  }
  for (const auto& e : options.extra_columns) {
    if (!col.count(e)) throw InputError(header_where + ": missing column '" + e + "'");
    extra_col.push_back(col.at(e));
    set.extra_names.push_back(e);
  }
  const size_t known = 2 + pos_col.size() + vel_col.size() + extra_col.size();
  if (header.size() != known) {
    for (const auto& h : header) {
      bool used = h == "demo" || h == "t";
      for (int c : pos_col) used |= header[c] == h;
      for (int c : vel_col) used |= header[c] == h;
      for (int c : extra_col) used |= header[c] == h;
      if (!used) throw InputError(header_where + ": unknown column '" + h + "'");
    }
  }
  if (options.target_frame == TargetFrame::kGiven && options.target.size() != D) {
    throw InputError(name + ": the given target has " + std::to_string(options.target.size()) +
                     " values but the file has " + std::to_string(D) + " position columns");
  }

  struct Raw {
    int id;
    int first_line;
    std::vector<double> t, x, v, e;
  };
  std::vector<Raw> raws;
  std::map<int, int> seen;  // demo id -> index in raws
  const int E = static_cast<int>(extra_col.size());
  auto parse = [&](const std::string& text, const std::string& column) {
    const std::string where = name + ":" + std::to_string(line_no);
    if (text.empty()) throw InputError(where + ": column '" + column + "' is empty");
    char* end = nullptr;
    const double value = std::strtod(text.c_str(), &end);
    if (end == text.c_str() || *end != '\0') {
      throw InputError(where + ": column '" + column + "': '" + text + "' is not a number");
    }
    if (!std::isfinite(value)) {
      throw InputError(where + ": column '" + column + "' is " + text + " (must be finite)");
    }
    return value;
  };
  while (GetBoundedLine(in, &line, name, line_no + 1)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos) continue;
    const std::vector<std::string> f = SplitFields(line);
    const std::string where = name + ":" + std::to_string(line_no);
    if (f.size() != header.size()) {
      throw InputError(where + ": expected " + std::to_string(header.size()) +
                       " fields as in the header, got " + std::to_string(f.size()));
    }
    const double id_value = parse(f[col.at("demo")], "demo");
    if (id_value != std::floor(id_value) || std::abs(id_value) > 1e9) {
      throw InputError(where + ": column 'demo': '" + f[col.at("demo")] + "' is not an integer");
    }
    const int id = static_cast<int>(id_value);
    if (raws.empty() || raws.back().id != id) {
      if (seen.count(id)) {
        throw InputError(where + ": rows of demo " + std::to_string(id) +
                         " are not contiguous (it started on line " +
                         std::to_string(raws[seen.at(id)].first_line) + ")");
      }
      seen[id] = static_cast<int>(raws.size());
      raws.push_back(Raw{id, line_no, {}, {}, {}, {}});
    }
    Raw& r = raws.back();
    const double t = parse(f[col.at("t")], "t");
    if (!r.t.empty() && !(t > r.t.back())) {
      throw InputError(where + ": t = " + f[col.at("t")] + " does not increase within demo " +
                       std::to_string(id) + " (previous t = " + std::to_string(r.t.back()) + ")");
    }
    r.t.push_back(t);
    for (int i = 0; i < D; ++i) r.x.push_back(parse(f[pos_col[i]], header[pos_col[i]]));
    for (int i = 0; i < static_cast<int>(vel_col.size()); ++i) {
      r.v.push_back(parse(f[vel_col[i]], header[vel_col[i]]));
    }
    for (int i = 0; i < E; ++i) r.e.push_back(parse(f[extra_col[i]], header[extra_col[i]]));
  }
  if (raws.empty()) throw InputError(name + ": no samples after the header");

  for (const Raw& r : raws) {
    const int N = static_cast<int>(r.t.size());
    if (N < 3) {
      throw InputError(name + ":" + std::to_string(r.first_line) + ": demo " +
                       std::to_string(r.id) + " has " + std::to_string(N) +
                       " samples, need at least 3");
    }
    Demo d;
    d.id = r.id;
    d.first_line = r.first_line;
    d.t = Eigen::Map<const Eigen::VectorXd>(r.t.data(), N);
    d.x = Eigen::Map<const Eigen::MatrixXd>(r.x.data(), D, N);
    d.xdot = set.velocities_from_file
                 ? Eigen::MatrixXd(Eigen::Map<const Eigen::MatrixXd>(r.v.data(), D, N))
                 : SmoothDerivative(d.t, d.x, options.derivative_half_window);
    d.extra = Eigen::Map<const Eigen::MatrixXd>(r.e.data(), E, N);
    switch (options.target_frame) {
      case TargetFrame::kLastSample:
        d.x.colwise() -= Eigen::VectorXd(d.x.col(N - 1));
        break;
      case TargetFrame::kGiven:
        d.x.colwise() -= options.target;
        break;
      case TargetFrame::kNone:
        break;
    }
    set.demos.push_back(std::move(d));
  }
  return set;
}

void WriteDemoCsv(const std::filesystem::path& file, const DemoSet& set) {
  const int D = set.dim();
  KG_CHECK_ARG(D >= 1 && D <= 6, "dimension ", D, " outside [1, 6]");
  const int E = static_cast<int>(set.extra_names.size());
  for (const auto& d : set.demos) {
    KG_CHECK_ARG(d.x.rows() == D && d.xdot.rows() == D && d.x.cols() == d.t.size() &&
                     d.xdot.cols() == d.t.size() && d.extra.rows() == E &&
                     (E == 0 || d.extra.cols() == d.t.size()),
                 "demo ", d.id, " has inconsistent sizes");
  }
  const auto dir = file.has_parent_path() ? file.parent_path() : std::filesystem::path(".");
  if (!std::filesystem::is_directory(dir)) {
    throw InputError(file.string() + ": output folder '" + dir.string() + "' does not exist");
  }
  WriteStreamAtomically(file, [&](std::ostream& out) {
    out.precision(10);
    out << "demo,t";
    for (const auto& p : set.position_names) out << "," << p;
    for (const auto& p : set.position_names) out << ",v" << p;
    for (const auto& e : set.extra_names) out << "," << e;
    out << "\n";
    for (const auto& d : set.demos) {
      for (int i = 0; i < d.t.size(); ++i) {
        out << d.id << "," << d.t(i);
        for (int j = 0; j < D; ++j) out << "," << d.x(j, i);
        for (int j = 0; j < D; ++j) out << "," << d.xdot(j, i);
        for (int j = 0; j < E; ++j) out << "," << d.extra(j, i);
        out << "\n";
      }
    }
  });
}

}  // namespace kg
