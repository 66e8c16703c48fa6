#include "models/mesh_preparation.h"

#include <chrono>
#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

#include "runtime/common/error.h"

namespace kg {
namespace {

std::string Number(double v) {
  std::ostringstream s;
  s.precision(4);
  s << v;
  return s.str();
}

std::string SizeIn(double metres) {
  return metres >= 1.0 ? Number(metres) + " m" : Number(100.0 * metres) + " cm";
}

constexpr MeshUnits kUnits[] = {MeshUnits::kMetres, MeshUnits::kMillimetres,
                                MeshUnits::kCentimetres, MeshUnits::kInches};

// The unit of a file whose largest side is `side` file units: among those
// that make it kitchenware-sized, the one closest (in log scale) to 15 cm.
std::optional<MeshUnits> GuessUnits(double side, double min_size, double max_size,
                                    std::vector<MeshUnits>* plausible) {
  std::optional<MeshUnits> best;
  double best_score = 0.0;
  for (MeshUnits u : kUnits) {
    const double m = side * MetresPerUnit(u);
    if (m < min_size || m > max_size) continue;
    plausible->push_back(u);
    const double score = std::abs(std::log(m / 0.15));
    if (!best || score < best_score) {
      best = u;
      best_score = score;
    }
  }
  return best;
}

nlohmann::json TopologyJson(const MeshTopology& t) {
  return {{"triangles", t.triangles},
          {"vertices", t.vertices},
          {"boundary_edges", t.boundary_edges},
          {"non_manifold_edges", t.non_manifold_edges},
          {"misoriented_edges", t.misoriented_edges},
          {"degenerate_faces", t.degenerate_faces},
          {"components", t.components},
          {"closed", t.watertight()}};
}

nlohmann::json Vec(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

}  // namespace

std::optional<Eigen::Vector3d> ParseUpAxis(const std::string& text) {
  if (text == "auto") return std::nullopt;
  const bool negative = !text.empty() && text[0] == '-';
  const std::string axis = negative ? text.substr(1) : text;
  Eigen::Vector3d v;
  if (axis == "x") {
    v = Eigen::Vector3d::UnitX();
  } else if (axis == "y") {
    v = Eigen::Vector3d::UnitY();
  } else if (axis == "z") {
    v = Eigen::Vector3d::UnitZ();
  } else {
    throw ArgumentError("ParseUpAxis: up must be x, y, z, -x, -y, -z or auto, got '" + text + "'");
  }
  return negative ? -v : v;
}

bool MeshPreparationOptions::IsValid(std::string* error) const {
  if (!(scale >= 0.0 && std::isfinite(scale))) {
    if (error) *error = "scale must be >= 0 (0: from the units)";
    return false;
  }
  if (!(min_size > 0.0 && max_size > min_size)) {
    if (error) *error = "need 0 < min_size < max_size";
    return false;
  }
  if (up_F && !(up_F->allFinite() && std::abs(up_F->norm() - 1.0) < 1e-6)) {
    if (error) *error = "up_F must be a unit vector";
    return false;
  }
  std::string why;
  if (!repair.IsValid(&why)) {
    if (error) *error = "repair: " + why;
    return false;
  }
  if (!frame.IsValid(&why)) {
    if (error) *error = "frame: " + why;
    return false;
  }
  return true;
}

std::string MeshPreparationOptions::ToJson() const {
  nlohmann::json j;
  j["units"] = units ? std::string(ToString(*units)) : std::string("auto");
  j["scale"] = scale;
  j["up"] = up_F ? Vec(*up_F) : nlohmann::json("auto");
  j["symmetry"] = symmetry ? std::string(ToString(*symmetry)) : std::string("auto");
  j["size_range_m"] = {min_size, max_size};
  j["repair"] = {{"weld_tolerance_rel", repair.weld_tolerance_rel},
                 {"max_hole_edges", repair.max_hole_edges},
                 {"max_hole_size_rel", repair.max_hole_size_rel},
                 {"allow_wrap", repair.allow_wrap},
                 {"force_wrap", repair.force_wrap},
                 {"wrap_alpha_rel", repair.wrap_alpha_rel},
                 {"wrap_offset_rel", repair.wrap_offset_rel}};
  j["frame"] = {{"fit_samples", frame.fit_samples},
                {"target_samples", frame.target_samples},
                {"symmetry_tolerance_rel", frame.symmetry_tolerance_rel},
                {"symmetry_tolerance_min", frame.symmetry_tolerance_min},
                {"symmetry_max_outliers", frame.symmetry_max_outliers},
                {"symmetry_decision_factor", frame.symmetry_decision_factor},
                {"ambiguous_depth_rel", frame.ambiguous_depth_rel},
                {"seed", frame.seed}};
  return j.dump();
}

std::string MeshPreparationReport::BriefReport() const {
  std::ostringstream s;
  s << "units    " << units_reason << "\n"
    << "repair   " << repair.BriefReport() << " (" << Number(repair.seconds) << " s)\n"
    << "frame    " << frame.BriefReport();
  return s.str();
}

std::string MeshPreparationReport::ToJson() const {
  const ObjectFrameResult& f = frame;
  const MeshRepairReport& r = repair;
  nlohmann::json j;
  j["file"] = import.file;
  j["units"] = units;
  j["metres_per_unit"] = metres_per_unit;
  j["units_guessed"] = units_guessed;
  j["units_reason"] = units_reason;
  j["largest_side_m"] = largest_side;
  j["repair"] = {{"summary", r.BriefReport()},
                 {"weld_tolerance_m", r.weld_tolerance},
                 {"vertices_welded", r.vertices_welded},
                 {"degenerate_faces_removed", r.degenerate_faces_removed},
                 {"duplicate_faces_removed", r.duplicate_faces_removed},
                 {"faces_reoriented", r.faces_reoriented},
                 {"non_manifold_splits", r.non_manifold_splits},
                 {"holes_filled", r.holes_filled},
                 {"hole_faces_added", r.hole_faces_added},
                 {"holes_left", r.holes_left},
                 {"flipped_outward", r.flipped_outward},
                 {"wrapped", r.wrapped},
                 {"wrap_alpha_m", r.wrap_alpha},
                 {"wrap_offset_m", r.wrap_offset},
                 {"before", TopologyJson(r.before)},
                 {"after", TopologyJson(r.after)},
                 {"seconds", r.seconds}};
  const Eigen::Matrix4d X = f.X_OF.matrix();
  j["frame"] = {{"axis_file", Vec(f.axis_F)},
                {"origin_file_m", Vec(f.origin_F)},
                {"axis_offset_m", f.axis_offset},
                {"fit_residual_m", f.fit_residual},
                {"fit_inliers", f.fit_inliers},
                {"symmetry", std::string(ToString(f.symmetry))},
                {"symmetry_given", f.symmetry_given},
                {"symmetry_outliers", f.symmetry_outliers},
                {"symmetry_tolerance_m", f.symmetry_tolerance},
                {"symmetry_outliers_wide", f.symmetry_outliers_wide},
                {"symmetry_tolerance_wide_m", f.symmetry_tolerance_wide},
                {"up_given", f.up_given},
                {"up_ambiguous", f.up_ambiguous},
                {"depth_top_m", f.depth_top},
                {"depth_bottom_m", f.depth_bottom},
                {"height_m", f.height},
                {"diameter_m", f.diameter},
                {"X_OF",
                 {{X(0, 0), X(0, 1), X(0, 2), X(0, 3)},
                  {X(1, 0), X(1, 1), X(1, 2), X(1, 3)},
                  {X(2, 0), X(2, 1), X(2, 2), X(2, 3)}}},
                {"seconds", f.seconds}};
  j["seconds"] = seconds;
  return j.dump();
}

PreparedMesh PrepareMesh(const std::filesystem::path& path, const MeshPreparationOptions& options) {
  std::string why;
  KG_CHECK_ARG(options.IsValid(&why), "invalid options: ", why);
  const auto t0 = std::chrono::steady_clock::now();
  const std::string name = path.string();
  MeshImportOptions import;
  import.scale = 1.0;  // the file's own units; the unit is decided below
  import.check_size = false;
  ImportedMesh imported = ImportMesh(path, import);

  PreparedMesh out;
  MeshPreparationReport& r = out.report;
  r.import = imported.report;
  const double side_file = imported.report.bounding_box.sizes().maxCoeff();
  auto size_error = [&](const std::string& what) {
    std::vector<MeshUnits> plausible;
    GuessUnits(side_file, options.min_size, options.max_size, &plausible);
    std::string fix = "give --scale S (metres per file unit)";
    if (!plausible.empty()) {
      fix = "the file looks like it is in ";
      for (size_t k = 0; k < plausible.size(); ++k)
        fix += (k ? " or " : "") + std::string(ToString(plausible[k]));
      fix += " (--units " + std::string(ToString(plausible.front())) + ")";
    }
    throw InputError(name + ": " + what + "; kitchenware is " + SizeIn(options.min_size) + " to " +
                     SizeIn(options.max_size) + " across: " + fix);
  };
  if (options.scale > 0.0) {
    r.units = "scale";
    r.metres_per_unit = options.scale;
    r.units_reason = "--scale " + Number(options.scale) + " m per file unit";
  } else if (options.units) {
    r.units = ToString(*options.units);
    r.metres_per_unit = MetresPerUnit(*options.units);
    r.units_reason = "given: " + r.units;
  } else {
    std::vector<MeshUnits> plausible;
    const std::optional<MeshUnits> guess =
        GuessUnits(side_file, options.min_size, options.max_size, &plausible);
    if (!guess) {
      size_error("the largest side is " + Number(side_file) +
                 " file units, kitchenware-sized in none of m, mm, cm, in");
    }
    r.units = ToString(*guess);
    r.metres_per_unit = MetresPerUnit(*guess);
    r.units_guessed = true;
    r.units_reason = "guessed " + r.units + " from the size (largest side " + Number(side_file) +
                     " file units = " + SizeIn(side_file * r.metres_per_unit) + ")";
    if (plausible.size() > 1) {
      r.units_reason += "; also plausible:";
      for (MeshUnits u : plausible)
        if (u != *guess) r.units_reason += " " + std::string(ToString(u));
      r.units_reason += " (give --units)";
    }
  }
  r.largest_side = side_file * r.metres_per_unit;
  if (r.largest_side < options.min_size || r.largest_side > options.max_size) {
    size_error("the largest side is " + SizeIn(r.largest_side) + " read in " + r.units);
  }
  const TriangleMesh mesh_F = Scaled(imported.mesh, r.metres_per_unit);
  r.import.bounding_box = BoundingBox(mesh_F);
  r.import.bounding_diagonal = BoundingDiagonal(mesh_F);
  r.import.signed_volume = SignedVolume(mesh_F);
  r.import.surface_area = SurfaceArea(mesh_F);

  RepairedMesh repaired = RepairMesh(mesh_F, name, options.repair);
  r.repair = repaired.report;

  ObjectFrameOptions frame = options.frame;
  frame.up_F = options.up_F;
  frame.symmetry = options.symmetry;
  r.frame = FindObjectFrame(repaired.mesh, frame);
  out.mesh = Transformed(repaired.mesh, r.frame.X_OF);
  out.symmetry = r.frame.symmetry;
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace kg
