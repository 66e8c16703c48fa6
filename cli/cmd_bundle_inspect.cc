// kgrasp bundle inspect FILE [--json] [--png P]: print what a model bundle holds (and draw its
// collision pieces).

#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "cli/command_registry.h"
#include "learn/bundle_compiler/pieces_figure.h"
#include "runtime/bundle/bundle_reader.h"
#include "runtime/bundle/bundle_sections.h"
#include "runtime/bundle/mesh_section.h"
#include "runtime/common/error.h"
#include "runtime/grasp/grasp_set_io.h"

namespace kg::cli {
namespace {

struct Options {
  std::string file;
  bool json = false;
  std::string png;  // picture of the collision pieces, or empty
  int grasps = 5;   // best grasps drawn in it
};

const char* DTypeText(h5::DType t) {
  switch (t) {
    case h5::DType::kFloat64:
      return "float64";
    case h5::DType::kFloat32:
      return "float32";
    case h5::DType::kInt64:
      return "int64";
    case h5::DType::kInt32:
      return "int32";
    case h5::DType::kUInt8:
      return "uint8";
    default:
      return "other";
  }
}

nlohmann::json Describe(const h5::Group& g) {
  nlohmann::json out = nlohmann::json::object();
  nlohmann::json attrs = nlohmann::json::object();
  for (const auto& [k, v] : g.AttributesAsText()) attrs[k] = v;
  if (!attrs.empty()) out["attributes"] = attrs;
  for (const auto& child : g.Children()) {
    if (g.IsGroup(child)) {
      out["groups"][child] = Describe(g.OpenGroup(child));
    } else {
      const h5::DatasetInfo info = g.Info(child);
      out["datasets"][child] = {{"shape", info.shape}, {"dtype", DTypeText(info.dtype)}};
    }
  }
  return out;
}

void PrintTree(const nlohmann::json& node, const std::string& indent) {
  if (node.contains("attributes")) {
    for (const auto& [k, v] : node["attributes"].items()) {
      std::string text = v.get<std::string>();
      if (text.size() > 100) text = text.substr(0, 97) + "...";
      std::cout << indent << "@" << k << " = " << text << "\n";
    }
  }
  if (node.contains("datasets")) {
    for (const auto& [k, v] : node["datasets"].items()) {
      std::cout << indent << k << "  (";
      const auto& shape = v["shape"];
      for (size_t i = 0; i < shape.size(); ++i)
        std::cout << (i ? " x " : "") << shape[i].get<long long>();
      std::cout << ") " << v["dtype"].get<std::string>() << "\n";
    }
  }
  if (node.contains("groups")) {
    for (const auto& [k, v] : node["groups"].items()) {
      std::cout << indent << k << "/\n";
      PrintTree(v, indent + "  ");
    }
  }
}

// The collision pieces' figures the bundle compiler stores (null when the
// bundle has none: built before they were measured).
nlohmann::json CollisionFit(const BundleReader& reader) {
  if (!reader.HasSection(kCollisionSection)) return nullptr;
  const h5::Group g = reader.Section(kCollisionSection);
  if (!g.HasAttr("pieces_phantom_max_m")) return nullptr;
  nlohmann::json j = {{"pieces", g.GetInt("pieces_count")},
                      {"method", g.GetString("pieces_method")},
                      {"coverage_max_m", g.GetDouble("pieces_coverage_max_m")},
                      {"phantom_max_m", g.GetDouble("pieces_phantom_max_m")},
                      {"split_tolerance_m", g.GetDouble("pieces_split_tolerance_m")},
                      {"surface_closed", g.GetInt("pieces_surface_closed") != 0}};
  if (g.HasAttr("pieces_phantom_bound_m"))
    j["phantom_bound_m"] = g.GetDouble("pieces_phantom_bound_m");
  return j;
}

int Run(const Options& opt) {
  const BundleReader reader(opt.file);
  const BundleMeta& m = reader.meta();
  if (!opt.png.empty()) {
    if (!reader.HasSection(kCollisionSection))
      throw InputError(opt.file + ": no /collision section to draw (rebuild the bundle)");
    std::vector<Grasp> best;
    if (reader.HasSection(kGraspSection)) {
      const GraspSet set = ReadGraspSet(reader.Section(kGraspSection));
      for (size_t k = 0; k < set.size() && k < static_cast<size_t>(opt.grasps); ++k)
        best.push_back(set[k]);
    }
    const CollisionGeometry geometry = ReadCollisionGeometry(reader.Section(kCollisionSection));
    DrawPiecesFigure(geometry, best,
                     m.name + ": repaired mesh (grey), " +
                         std::to_string(geometry.convex_pieces.size()) + " convex pieces, best " +
                         std::to_string(best.size()) + " grasps",
                     opt.png);
  }
  nlohmann::json sections = nlohmann::json::object();
  for (const auto& s : reader.Sections()) sections[s] = Describe(reader.Section(s));
  if (opt.json) {
    nlohmann::json j;
    j["file"] = opt.file;
    j["meta"] = {{"name", m.name},
                 {"units", m.units},
                 {"symmetry", std::string(ToString(m.symmetry))},
                 {"schema_version", m.schema_version},
                 {"tool_version", m.tool_version},
                 {"build_params", nlohmann::json::parse(m.build_params, nullptr, false)},
                 {"seed", m.seed},
                 {"source_hash", m.source_hash},
                 {"created_utc", m.created_utc}};
    j["collision"] = CollisionFit(reader);
    j["sections"] = sections;
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  std::cout << opt.file << "\n"
            << "  object         " << m.name << "\n"
            << "  symmetry       " << ToString(m.symmetry) << "\n"
            << "  schema         " << m.schema_version << " (kgrasp " << m.tool_version << ")\n"
            << "  seed           " << m.seed << "\n"
            << "  source hash    " << m.source_hash << "\n"
            << "  created        " << m.created_utc << "\n"
            << "  build params   " << m.build_params << "\n";
  const nlohmann::json fit = CollisionFit(reader);
  if (!fit.is_null()) {
    std::cout << "  collision      " << fit["pieces"].get<int>() << " convex pieces ("
              << fit["method"].get<std::string>() << "), every surface sample within "
              << 1000 * fit["coverage_max_m"].get<double>()
              << " mm of a piece, every piece point within "
              << 1000 * fit["phantom_max_m"].get<double>() << " mm of the "
              << (fit["surface_closed"].get<bool>() ? "object" : "surface");
    if (fit.contains("phantom_bound_m")) {
      std::cout << " (no point of a piece's faces beyond "
                << 1000 * fit["phantom_bound_m"].get<double>() << " mm)";
    }
    const double tol = fit["split_tolerance_m"].get<double>();
    if (tol > 0) std::cout << " (split to " << 1000 * tol << " mm)";
    std::cout << "\n";
  }
  std::cout << "  sections       " << (sections.empty() ? "(none)" : "")
            << (reader.HasSection(kGraspSection) ? ""
                                                 : "(no grasps: detection only, `kgrasp detect` "
                                                   "uses it, the grasping runtime refuses it)")
            << "\n";
  for (const auto& [name, node] : sections.items()) {
    std::cout << "    " << name << "/\n";
    PrintTree(node, "      ");
  }
  return 0;
}

const Registrar kReg("bundle inspect",
                     "Print what a model bundle holds: metadata, sections, datasets and shapes",
                     [](CLI::App& app) -> RunFn {
                       auto opt = std::make_shared<Options>();
                       app.add_option("file", opt->file, "bundle file (.h5)")->required();
                       app.add_flag("--json", opt->json, "print JSON instead of text");
                       app.add_option("--png", opt->png,
                                      "also draw the convex collision pieces over the object "
                                      "(three views) into this PNG, with the best grasps");
                       app.add_option("--grasps", opt->grasps,
                                      "with --png: how many of the best grasps to draw")
                           ->capture_default_str()
                           ->check(CLI::NonNegativeNumber);
                       return [opt] { return Run(*opt); };
                     });

}  // namespace
}  // namespace kg::cli
