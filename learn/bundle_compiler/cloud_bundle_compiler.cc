#include "learn/bundle_compiler/cloud_bundle_compiler.h"

#include <chrono>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>

#include "learn/ppf/surflet_sampling.h"
#include "runtime/bundle/bundle_sections.h"
#include "runtime/bundle/bundle_writer.h"
#include "runtime/common/error.h"
#include "runtime/common/hash.h"
#include "runtime/ppf/ppf_model_io.h"

namespace kg {
namespace {

Surflets ToSurflets(const SceneSurflets& s) {
  Surflets out;
  out.resize(s.size());
  for (int i = 0; i < s.size(); ++i) {
    out.points.col(i) = s.point(i).cast<double>();
    out.normals.col(i) = s.normal(i).cast<double>().normalized();
  }
  return out;
}

}  // namespace

bool CloudBundleOptions::IsValid(std::string* error) const {
  auto fail = [&](const std::string& why) {
    if (error) *error = why;
    return false;
  };
  std::string why;
  if (!ppf.IsValid(&why)) return fail("ppf: " + why);
  if (ppf.mode && *ppf.mode == PpfMode::kSymmetric)
    return fail("ppf: a cloud bundle has no symmetry axis: use the Drost mode");
  if (!(normal_radius > 0.0)) return fail("normal_radius must be > 0");
  if (min_normal_neighbours < 3) return fail("min_normal_neighbours must be >= 3");
  if (min_points < 2) return fail("min_points must be >= 2");
  if (!(min_size > 0.0 && max_size > min_size)) return fail("need 0 < min_size < max_size");
  return true;
}

std::string CloudBundleSummary::BriefReport() const {
  std::ostringstream s;
  s.precision(3);
  s << name << " (detection only: no grasps, no reach dynamics, no collision geometry)\n"
    << "  cloud   " << points_read << " points, " << points_used << " with "
    << (normals_estimated ? "estimated" : "the file's") << " normals, diameter " << 1e3 * diameter
    << " mm\n"
    << "  ppf     " << ppf.BriefReport() << "\n"
    << "  time    " << seconds << " s";
  return s.str();
}

CloudBundleSummary CompileCloudBundle(const std::filesystem::path& cloud_path,
                                      const CloudBundleOptions& options,
                                      const std::filesystem::path& output) {
  std::string why;
  KG_CHECK_ARG(options.IsValid(&why), "invalid options: ", why);
  const auto t0 = std::chrono::steady_clock::now();
  const std::string file = cloud_path.string();
  Pose X_CS = Pose::Identity();  // the sensor in the cloud's frame (PCD VIEWPOINT)
  const PointCloud cloud = ReadPointCloud(cloud_path, options.unit, &X_CS);

  CloudBundleSummary sum;
  sum.name = options.name.empty() ? cloud_path.stem().string() : options.name;
  sum.points_read = CountValid(cloud);
  sum.normals_estimated = !cloud.has_normals();
  if (sum.points_read < options.min_points) {
    throw InputError(file + ": " + std::to_string(sum.points_read) +
                     " finite points, a PPF model needs at least " +
                     std::to_string(options.min_points));
  }
  Eigen::AlignedBox3f box;
  for (Eigen::Index i = 0; i < cloud.size(); ++i)
    if (cloud.valid(i)) box.extend(cloud.points.col(i));
  sum.diameter = static_cast<double>(box.diagonal().norm());
  if (sum.diameter < options.min_size || sum.diameter > options.max_size) {
    std::ostringstream msg;
    msg.precision(4);
    msg << file << ": the cloud is " << 100.0 * sum.diameter << " cm across read in "
        << (options.unit == LengthUnit::kMetres ? "m" : "mm") << "; one kitchenware object is "
        << 100.0 * options.min_size << " to " << 100.0 * options.max_size << " cm: ";
    if (options.unit == LengthUnit::kMetres && sum.diameter * 1e-3 >= options.min_size &&
        sum.diameter * 1e-3 <= options.max_size) {
      msg << "the file looks like it is in millimetres (--units mm)";
    } else if (options.unit == LengthUnit::kMillimetres && sum.diameter * 1e3 >= options.min_size &&
               sum.diameter * 1e3 <= options.max_size) {
      msg << "the file looks like it is in metres (--units m)";
    } else {
      msg << "is it one object, cut out of its scene?";
    }
    throw InputError(msg.str());
  }

  // Every point with its normal (the file's, or PCA over the radius, towards the sensor).
  ScenePrepOptions prep;
  prep.sampling_step = 0.0;
  prep.max_points = static_cast<int>(std::max<Eigen::Index>(cloud.size(), 1));
  prep.normal_radius = options.normal_radius;
  prep.min_normal_neighbours = options.min_normal_neighbours;
  prep.viewpoint = X_CS.translation().cast<float>();
  ScenePrepWorkspace ws;
  SceneSurflets all;
  PrepareSceneSurflets(cloud, nullptr, prep, ws, &all);
  sum.points_used = all.size();
  if (sum.points_used < options.min_points) {
    throw InputError(
        file + ": only " + std::to_string(sum.points_used) + " of " +
        std::to_string(sum.points_read) + " points have " +
        std::to_string(options.min_normal_neighbours) + " neighbours within the normal radius (" +
        std::to_string(1e3 * options.normal_radius) + " mm): the cloud is too sparse for normals");
  }
  const Surflets dense = ToSurflets(all);
  std::mt19937 rng(options.seed);
  const Surflets model = ThinSurflets(dense, options.ppf.sampling_step_rel * sum.diameter,
                                      options.ppf.normal_angle, rng);
  const Surflets refine = ThinSurflets(dense, options.ppf.refine_step_rel * sum.diameter,
                                       options.ppf.normal_angle, rng);
  PpfBuildOptions ppf_options = options.ppf;
  ppf_options.seed = options.seed;
  const PpfBuildResult ppf = BuildPpfModelFromSurflets(model, refine, sum.diameter, Symmetry::kNone,
                                                       sum.name, ppf_options);
  sum.ppf = ppf.summary;

  BundleMeta meta;
  meta.name = sum.name;
  meta.symmetry = Symmetry::kNone;
  meta.seed = options.seed;
  meta.source_hash = HashFile(cloud_path);
  nlohmann::json params;
  params["source"] = {{"kind", "cloud"},
                      {"file", cloud_path.filename().string()},
                      {"file_hash", meta.source_hash},
                      {"units", options.unit == LengthUnit::kMetres ? "m" : "mm"},
                      {"points_read", sum.points_read},
                      {"points_used", sum.points_used},
                      {"normals_estimated", sum.normals_estimated},
                      {"normal_radius_m", options.normal_radius},
                      {"viewpoint", {prep.viewpoint.x(), prep.viewpoint.y(), prep.viewpoint.z()}}};
  params["detection_only"] = true;
  params["seed"] = options.seed;
  params["ppf"] = {{"sampling_step_rel", options.ppf.sampling_step_rel},
                   {"distance_step_rel", options.ppf.distance_step_rel},
                   {"num_angle_bins", options.ppf.num_angle_bins},
                   {"num_alpha_bins", options.ppf.num_alpha_bins},
                   {"refine_step_rel", options.ppf.refine_step_rel},
                   {"normal_angle", options.ppf.normal_angle}};
  meta.build_params = params.dump();
  BundleWriter writer(output, meta);
  {
    h5::Group group = writer.CreateSection(kPpfSection);
    WritePpfModel(group, ppf.model);
  }
  writer.Commit();
  sum.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return sum;
}

}  // namespace kg
