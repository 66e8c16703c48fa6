#include "learn/bundle_compiler/bundle_compiler.h"

#include <algorithm>
#include <chrono>
#include <functional>
#include <future>
#include <nlohmann/json.hpp>
#include <sstream>

#include "learn/demos_io/demo_csv.h"
#include "models/kitchenware.h"
#include "runtime/bundle/bundle_reader.h"
#include "runtime/bundle/bundle_sections.h"
#include "runtime/bundle/bundle_writer.h"
#include "runtime/bundle/mesh_section.h"
#include "runtime/common/error.h"
#include "runtime/common/hash.h"
#include "runtime/dynamics/stability_verification.h"
#include "runtime/grasp/grasp_set_io.h"
#include "runtime/ppf/ppf_model_io.h"

namespace kg {
namespace {

using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

// The object as the builders need it.
struct LoadedSource {
  std::string name;
  Symmetry symmetry = Symmetry::kNone;
  TriangleMesh mesh;                        // object frame, metres
  std::vector<TriangleMesh> convex_pieces;  // empty for a mesh file: decomposed later
  std::string source_json;                  // what the object is (part of the hash)
  std::string preparation_json;             // a mesh file's MeshPreparationReport, or empty
  std::string preparation;                  // its BriefReport
};

LoadedSource LoadSource(const BundleSource& src) {
  LoadedSource out;
  nlohmann::json j;
  if (!src.object.empty()) {
    KitchenObject obj = MakeKitchenObject(src.object);
    out.name = src.name.empty() ? obj.name : src.name;
    out.symmetry = src.symmetry.value_or(obj.symmetry);
    out.mesh = std::move(obj.mesh);
    out.convex_pieces = std::move(obj.convex_pieces);
    j = {{"kind", "kitchenware"}, {"object", src.object}, {"spec_hash", obj.spec_hash}};
  } else {
    MeshPreparationOptions prepare = src.prepare;
    if (src.symmetry) prepare.symmetry = src.symmetry;
    PreparedMesh prepared = PrepareMesh(src.mesh, prepare);
    out.name = src.name.empty() ? src.mesh.stem().string() : src.name;
    out.symmetry = prepared.symmetry;
    out.mesh = std::move(prepared.mesh);
    out.preparation_json = prepared.report.ToJson();
    out.preparation = prepared.report.BriefReport();
    j = {{"kind", "mesh"},
         {"file", src.mesh.filename().string()},
         {"file_hash", HashFile(src.mesh)},
         {"prepare", nlohmann::json::parse(prepare.ToJson())}};
  }
  j["symmetry"] = std::string(ToString(out.symmetry));
  j["name"] = out.name;
  out.source_json = j.dump();
  return out;
}

// The reach demonstrations: every *.csv of the folder, in name order, 3-D
// positions in the grasp frame.
struct LoadedDemos {
  std::vector<Demo> demos;
  std::string hash;  // FNV-1a 64 over every file's name and bytes
};

LoadedDemos LoadDemos(const std::filesystem::path& folder) {
  if (!std::filesystem::is_directory(folder)) {
    throw InputError(folder.string() +
                     ": the demonstrations folder does not exist (give --demos DIR)");
  }
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(folder)) {
    if (entry.is_regular_file() && entry.path().extension() == ".csv")
      files.push_back(entry.path());
  }
  if (files.empty())
    throw InputError(folder.string() + ": no demonstration CSV (*.csv) in the folder");
  std::sort(files.begin(), files.end());
  LoadedDemos out;
  std::uint64_t h = Fnv1a64("demos");
  DemoCsvOptions csv;
  csv.target_frame = TargetFrame::kNone;
  for (const auto& file : files) {
    DemoSet set = ReadDemoCsv(file, csv);
    if (set.dim() != 3) {
      throw InputError(file.string() +
                       ": reach demonstrations need x, y, z in the grasp frame, got " +
                       std::to_string(set.dim()) + "-D positions");
    }
    for (Demo& d : set.demos) out.demos.push_back(std::move(d));
    h = Fnv1a64(file.filename().string(), h);
    h = Fnv1a64(HashFile(file), h);
  }
  out.hash = ToHex64(h);
  return out;
}

nlohmann::json PpfOptionsJson(const PpfBuildOptions& o) {
  nlohmann::json j = {{"sampling_step_rel", o.sampling_step_rel},
                      {"distance_step_rel", o.distance_step_rel},
                      {"num_angle_bins", o.num_angle_bins},
                      {"num_alpha_bins", o.num_alpha_bins},
                      {"refine_step_rel", o.refine_step_rel},
                      {"normal_angle", o.normal_angle},
                      {"d_th_rel", o.d_th_rel},
                      {"alpha_th", o.alpha_th}};
  j["mode"] = o.mode ? std::string(ToString(*o.mode)) : std::string("auto");
  return j;
}

// The cache key of a bundle: everything its content depends on, including
// the PPF format version, which changes with the feature keys.
std::string HashOf(const LoadedSource& loaded, const LoadedDemos& demos,
                   const BundleCompilerOptions& options) {
  std::uint64_t h = Fnv1a64(kToolVersion);
  h = Fnv1a64(std::to_string(kBundleSchemaVersion), h);
  h = Fnv1a64(std::to_string(kPpfFormatVersion), h);
  h = Fnv1a64(loaded.source_json, h);
  h = Fnv1a64(demos.hash, h);
  h = Fnv1a64(options.ToJson(), h);
  return ToHex64(h);
}

// True when `path` holds a readable bundle of `name` with `hash` and every section.
bool UpToDate(const std::filesystem::path& path, const std::string& name, const std::string& hash) {
  if (!std::filesystem::is_regular_file(path)) return false;
  try {
    const BundleReader reader(path);
    if (reader.meta().name != name || reader.meta().source_hash != hash) return false;
    for (const char* s : {kPpfSection, kGraspSection, kCdsSection, kCollisionSection}) {
      if (!reader.HasSection(s)) return false;
    }
    return true;
  } catch (const InputError&) {
    return false;
  }
}

// The collision geometry of the object: a mesh file's convex pieces from the
// shell decomposition (where fine relief, a scanned plate's foot ring or a
// can's rim, needs more pieces than allowed at the tolerance, the max_pieces
// that reach least beyond it, and the summary and the bundle say so), a
// shipped object's own; and their two-way fit.
struct CollisionBuild {
  CollisionGeometry geometry;
  PieceFit fit;
  double split_tolerance = 0.0;  // metres the pieces were split to (0: shipped pieces)
  bool within_tolerance = true;  // every piece within it (by the decomposition's own check)
  int split_groups = 0, final_splits = 0, evaluations = 0;
  double seconds = 0.0;
};

CollisionBuild BuildCollision(const LoadedSource& loaded, const BundleCompilerOptions& options) {
  const auto t = Clock::now();
  CollisionBuild out;
  out.geometry = CollisionGeometry{loaded.mesh, loaded.convex_pieces};
  if (out.geometry.convex_pieces.empty()) {
    ShellPiecesOptions shell = options.collision;
    shell.seed = options.seed;
    shell.fit_to_max_pieces = true;
    ShellPiecesResult r = ShellConvexPieces(loaded.mesh, loaded.name, shell);
    out.geometry.convex_pieces = std::move(r.pieces);
    out.within_tolerance = r.within_tolerance;
    out.split_groups = r.split_groups;
    out.final_splits = r.final_splits;
    out.evaluations = r.hull_evaluations;
    out.split_tolerance = shell.split_tolerance;
  }
  out.fit = MeasurePieceFit(loaded.mesh, out.geometry.convex_pieces, options.collision_fit);
  out.seconds = Seconds(t, Clock::now());
  return out;
}

}  // namespace

BundleSource BundleSource::Kitchenware(const std::string& object,
                                       const std::filesystem::path& demos) {
  BundleSource s;
  s.object = object;
  s.demos = demos;
  return s;
}

BundleSource BundleSource::MeshFile(const std::filesystem::path& mesh,
                                    const MeshPreparationOptions& prepare,
                                    const std::filesystem::path& demos) {
  BundleSource s;
  s.mesh = mesh;
  s.prepare = prepare;
  s.demos = demos;
  return s;
}

bool BundleSource::IsValid(std::string* error) const {
  auto fail = [&](const char* why) {
    if (error) *error = why;
    return false;
  };
  if (object.empty() == mesh.empty())
    return fail("give exactly one of a shipped object name and a mesh file");
  if (demos.empty()) return fail("give the folder of reach demonstrations");
  return true;
}

bool BundleCompilerOptions::IsValid(std::string* error) const {
  std::string why;
  if (!ppf.IsValid(&why)) {
    if (error) *error = "ppf: " + why;
    return false;
  }
  if (!grasps.IsValid(&why)) {
    if (error) *error = "grasps: " + why;
    return false;
  }
  if (!yaw_robust.IsValid(&why)) {
    if (error) *error = "yaw_robust: " + why;
    return false;
  }
  if (!collision.IsValid(&why)) {
    if (error) *error = "collision: " + why;
    return false;
  }
  if (!collision_fit.IsValid(&why)) {
    if (error) *error = "collision_fit: " + why;
    return false;
  }
  if (!cds.IsValid(&why)) {
    if (error) *error = "cds: " + why;
    return false;
  }
  return true;
}

std::string BundleCompilerOptions::ToJson() const {
  nlohmann::json j;
  j["seed"] = seed;
  j["ppf"] = PpfOptionsJson(ppf);
  j["grasps"] = nlohmann::json::parse(grasps.ToJson());
  j["yaw_robust"] = {{"yaws", yaw_robust.yaws}, {"width_tolerance", yaw_robust.width_tolerance}};
  j["collision"] = {{"method", "shell"},
                    {"max_pieces", collision.max_pieces},
                    {"split_tolerance", collision.split_tolerance},
                    {"sample_spacing", collision.sample_spacing},
                    {"max_samples", collision.max_samples},
                    {"sheet_half_thickness", collision.sheet_half_thickness},
                    {"max_depth_rel", collision.max_depth_rel},
                    {"depth_per_width", collision.depth_per_width},
                    {"unsplit_above", collision.unsplit_above}};
  j["cds"] = {{"K_master", cds.master.num_components},
              {"K_slave", cds.slave.num_components},
              {"K_inference", cds.inference.num_components},
              {"objective_master", static_cast<int>(cds.master.objective)},
              {"objective_slave", static_cast<int>(cds.slave.objective)},
              {"alpha", cds.alpha},
              {"beta", cds.beta}};
  return j.dump();
}

std::string BundleBuildSummary::BriefReport() const {
  std::ostringstream s;
  s.precision(3);
  if (cached) {
    s << name << ": up to date (source hash " << source_hash << "), nothing rebuilt";
    return s.str();
  }
  s << name << " (symmetry " << ToString(symmetry) << ", " << triangles << " triangles, "
    << convex_pieces << " convex pieces), source hash " << source_hash << "\n";
  if (!preparation.empty()) {
    std::istringstream lines(preparation);
    for (std::string line; std::getline(lines, line);) s << "  " << line << "\n";
  }
  s << "  ppf     " << ppf.BriefReport() << "\n"
    << "  grasps  " << grasps.kept << " kept of " << grasps.hypotheses << " hypotheses ("
    << grasps.force_closure << " force closure), " << grasps_stored << " stored"
    << (symmetry == Symmetry::kContinuousZ ? " (those that hold at every yaw)" : "") << ", "
    << grasps_s << " s\n"
    << "  cds     " << demos << " demos, K master/slave/inference " << cds.master.num_components
    << "/" << cds.slave.num_components << "/" << cds.inference_components << ", |E[xi_A | 0]| "
    << cds.constraint_residual << " m, stable, " << cds_s << " s\n"
    << "  pieces  " << convex_pieces << ", surface within " << 1000 * collision_fit.coverage_max
    << " mm of a piece, pieces within " << 1000 * collision_fit.phantom_max << " mm of the object, "
    << collision_s << " s";
  if (collision_evaluations > 0) {
    s << " (" << collision_evaluations << " hulls; " << collision_split_groups
      << " groups merged to " << convex_pieces - collision_final_splits << ", then "
      << convex_pieces << " after the final check"
      << (collision_within_tolerance ? ""
                                     : "; the most pieces allowed cannot follow the surface "
                                       "to the split tolerance")
      << ")";
  }
  s << "\n"
    << "  time    " << total_s << " s (ppf " << ppf_s << ", grasps " << grasps_s << ", cds "
    << cds_s << ", collision " << collision_s << ")";
  return s.str();
}

std::string BundleSourceHash(const BundleSource& source, const BundleCompilerOptions& options) {
  std::string why;
  KG_CHECK_ARG(source.IsValid(&why), why);
  return HashOf(LoadSource(source), LoadDemos(source.demos), options);
}

BundleBuildSummary CompileBundle(const BundleSource& source, const BundleCompilerOptions& options,
                                 const std::filesystem::path& output,
                                 const BundleProgress& progress) {
  std::string why;
  KG_CHECK_ARG(source.IsValid(&why), why);
  KG_CHECK_ARG(options.IsValid(&why), "invalid options: ", why);
  auto report = [&](const std::string& stage, double f) {
    if (progress) progress(stage, f);
  };
  const auto t0 = Clock::now();
  report("source", 0.0);
  LoadedSource loaded = LoadSource(source);
  const LoadedDemos demos = LoadDemos(source.demos);
  BundleBuildSummary sum;
  sum.name = loaded.name;
  sum.symmetry = loaded.symmetry;
  sum.triangles = static_cast<int>(loaded.mesh.num_faces());
  sum.preparation = loaded.preparation;
  sum.demos = static_cast<int>(demos.demos.size());
  sum.source_hash = HashOf(loaded, demos, options);
  if (!options.force && UpToDate(output, loaded.name, sum.source_hash)) {
    sum.cached = true;
    sum.total_s = Seconds(t0, Clock::now());
    return sum;
  }

  // The collision pieces take longest: built on their own thread(s) while
  // the PPF model, the grasps and the dynamics are built here.
  std::future<CollisionBuild> collision =
      std::async(std::launch::async, BuildCollision, std::cref(loaded), std::cref(options));

  report("ppf", 0.0);
  auto t = Clock::now();
  PpfBuildOptions ppf_options = options.ppf;
  ppf_options.seed = options.seed;
  const PpfBuildResult ppf = BuildPpfModel(loaded.mesh, loaded.symmetry, loaded.name, ppf_options);
  sum.ppf = ppf.summary;
  sum.ppf_s = Seconds(t, Clock::now());

  report("grasps", 0.0);
  t = Clock::now();
  GraspDatabaseOptions grasp_options = options.grasps;
  grasp_options.seed = options.seed;
  const GraspDatabase grasps =
      BuildGraspDatabase(loaded.mesh, loaded.name, grasp_options,
                         [&](const std::string& stage, double f) { report("grasps " + stage, f); });
  if (grasps.grasps.empty()) {
    const Eigen::Vector3d size = BoundingBox(loaded.mesh).sizes();
    std::ostringstream msg;
    msg.precision(3);
    msg << loaded.name << ": the grasp database kept no grasp of " << grasps.summary.hypotheses
        << " hypotheses (object " << 1e3 * size.x() << " x " << 1e3 * size.y() << " x "
        << 1e3 * size.z() << " mm): a gripper opening of "
        << 1e3 * grasp_options.gripper.max_opening
        << " mm closes on no part of it; if that size is wrong, give --units or --scale";
    throw InputError(msg.str());
  }
  sum.grasps = grasps.summary;
  GraspSet stored = grasps.grasps;
  if (loaded.symmetry == Symmetry::kContinuousZ) {
    report("grasps yaw", 0.0);
    stored =
        KeepYawRobustGrasps(grasps.grasps, loaded.mesh, grasp_options.gripper, options.yaw_robust)
            .grasps;
    if (stored.empty()) {
      throw InputError(
          loaded.name + ": none of the " + std::to_string(grasps.grasps.size()) +
          " grasps holds at every yaw about the symmetry axis: the object is not symmetric "
          "enough for its grasps to be stored yaw-free; build it with --symmetry none");
    }
  }
  sum.grasps_stored = static_cast<int>(stored.size());
  sum.grasps_s = Seconds(t, Clock::now());

  report("cds", 0.0);
  t = Clock::now();
  CdsOptions cds_options = options.cds;
  cds_options.master.seed = options.seed;
  cds_options.slave.seed = options.seed;
  cds_options.inference.seed = options.seed;
  const CdsResult cds = LearnCds(demos.demos, cds_options);
  const CdsVerificationReport v = VerifyCds(cds.model, VerificationOptions());
  if (!v.passed()) {
    const std::string part = v.failed_part();
    throw InputError(source.demos.string() + ": the CDS " + part +
                     " learned from these demonstrations fails the stability verification:\n" +
                     v.part(part).Text());
  }
  sum.cds = cds.summary;
  sum.cds_s = Seconds(t, Clock::now());

  report("collision", 0.0);
  const CollisionBuild built = collision.get();
  sum.convex_pieces = static_cast<int>(built.geometry.convex_pieces.size());
  sum.collision_fit = built.fit;
  sum.collision_s = built.seconds;
  sum.collision_within_tolerance = built.within_tolerance;
  sum.collision_split_groups = built.split_groups;
  sum.collision_final_splits = built.final_splits;
  sum.collision_evaluations = built.evaluations;
  const bool decomposed = built.split_tolerance > 0;
  const double split_tolerance = built.split_tolerance;
  const CollisionGeometry& collision_geometry = built.geometry;

  report("write", 0.0);
  BundleMeta meta;
  meta.name = loaded.name;
  meta.symmetry = loaded.symmetry;
  meta.seed = options.seed;
  meta.source_hash = sum.source_hash;
  nlohmann::json params = nlohmann::json::parse(options.ToJson());
  params["source"] = nlohmann::json::parse(loaded.source_json);
  if (!loaded.preparation_json.empty())
    params["source"]["preparation"] = nlohmann::json::parse(loaded.preparation_json);
  meta.build_params = params.dump();
  BundleWriter writer(output, meta);
  {  // Sections are closed before the commit renames the file.
    h5::Group ppf_group = writer.CreateSection(kPpfSection);
    WritePpfModel(ppf_group, ppf.model);
    h5::Group grasp_group = writer.CreateSection(kGraspSection);
    WriteGraspSet(grasp_group, stored);
    h5::Group cds_group = writer.CreateSection(kCdsSection);
    WriteCdsModel(cds_group, cds.model);
    h5::Group collision_group = writer.CreateSection(kCollisionSection);
    WriteCollisionGeometry(collision_group, collision_geometry);
    collision_group.SetAttr("pieces_method", decomposed ? "shell" : "shipped");
    collision_group.SetAttr("pieces_count", static_cast<std::int64_t>(sum.convex_pieces));
    collision_group.SetAttr("pieces_coverage_max_m", sum.collision_fit.coverage_max);
    collision_group.SetAttr("pieces_phantom_max_m", sum.collision_fit.phantom_max);
    collision_group.SetAttr("pieces_phantom_bound_m", sum.collision_fit.phantom_bound);
    collision_group.SetAttr("pieces_split_tolerance_m", split_tolerance);
    collision_group.SetAttr("pieces_within_tolerance",
                            static_cast<std::int64_t>(sum.collision_within_tolerance));
    collision_group.SetAttr("pieces_surface_closed",
                            static_cast<std::int64_t>(sum.collision_fit.closed));
  }
  writer.Commit();
  sum.total_s = Seconds(t0, Clock::now());
  return sum;
}

}  // namespace kg
