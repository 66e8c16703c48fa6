#include "grasp_db/database/grasp_database.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <nlohmann/json.hpp>
#include <optional>
#include <random>
#include <sstream>

#include "grasp_db/database/grasp_mesh_check.h"
#include "runtime/common/error.h"

namespace kg {
namespace {

using Clock = std::chrono::steady_clock;

constexpr double kDuplicateDistance = 0.001;  // m: kept grasps closer than this (and
constexpr double kDuplicateAngle = 0.0175;    // rad: turned by less than this, same opening)
                                              // count once

double Seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

}  // namespace

bool GraspDatabaseOptions::IsValid(std::string* error) const {
  if (!(support_clearance >= 0.0) || !std::isfinite(support_clearance)) {
    if (error) *error = "support_clearance must be finite and >= 0";
    return false;
  }
  if (!(max_contact_angle > 0.0 && max_contact_angle <= M_PI)) {
    if (error) *error = "max_contact_angle must be in (0, pi]";
    return false;
  }
  return boxes.IsValid(error) && hypotheses.IsValid(error) && check.IsValid(error) &&
         quality.IsValid(error) && gripper.IsValid(error);
}

std::string GraspDatabaseOptions::ToJson() const {
  nlohmann::json j;
  j["seed"] = seed;
  j["boxes"] = {{"num_points", boxes.num_points},
                {"max_gain", boxes.max_gain},
                {"min_points", boxes.min_points},
                {"grid_cells", boxes.cut.grid_cells},
                {"max_boxes", boxes.max_boxes}};
  j["hypotheses"] = {{"clearance", hypotheses.clearance},
                     {"min_clearance", hypotheses.min_clearance},
                     {"depths", hypotheses.depths},
                     {"offsets", hypotheses.offsets},
                     {"offset_spread", hypotheses.offset_spread},
                     {"rim_openings", hypotheses.rim_openings},
                     {"rim_tilts", hypotheses.rim_tilts}};
  j["check"] = {{"standoff", check.standoff},
                {"shift_rule", check.shift_rule},
                {"shift_step", check.shift_step},
                {"rim_retreat", check.rim_retreat},
                {"retreat_step", check.retreat_step}};
  j["support"] = {{"on_support", on_support}, {"clearance", support_clearance}};
  j["max_contact_angle"] = max_contact_angle;
  j["quality"] = {{"friction", quality.friction},
                  {"noise_samples", quality.noise_samples},
                  {"sigma_position", quality.sigma_position},
                  {"sigma_angle", quality.sigma_angle}};
  j["gripper"] = {
      {"model", "wsg50"},
      {"max_opening", gripper.max_opening},
      {"finger_length", gripper.finger_length},
      {"finger_width", gripper.finger_width},
      {"finger_thickness", gripper.finger_thickness},
      {"pad_length", gripper.pad_length},
      {"palm_size", {gripper.palm_size.x(), gripper.palm_size.y(), gripper.palm_size.z()}}};
  return j.dump();
}

std::string GraspDatabaseSummary::BriefReport() const {
  std::ostringstream s;
  s.precision(3);
  s << "boxes " << boxes << ", hypotheses " << hypotheses << ", kept " << kept << " (" << shifted
    << " by the shift rule, " << retreated << " rims by backing off), force closure "
    << force_closure << "\n"
    << "dropped: duplicates " << duplicates << ", too wide " << too_wide << ", palm "
    << palm_collides << ", both fingers " << both_fingers << ", one finger " << one_finger
    << ", no contact " << no_contact << ", steep contact " << steep_contact << "\n"
    << "time " << total_s << " s (decompose " << decompose_s << ", hierarchies " << bvh_s
    << ", checks " << check_s << ", quality " << quality_s << "), "
    << static_cast<long long>(hypotheses_per_s()) << " hypotheses/s";
  return s.str();
}

GraspDatabase BuildGraspDatabase(const TriangleMesh& mesh_O, const std::string& name,
                                 const GraspDatabaseOptions& options,
                                 const GraspDatabaseProgress& progress) {
  std::string why;
  KG_CHECK_ARG(options.IsValid(&why), "invalid options: ", why);
  CheckGraspMesh(mesh_O, name);
  auto report = [&](const char* stage, double f) {
    if (progress) progress(stage, f);
  };
  GraspDatabaseSummary sum;
  sum.triangles = static_cast<int>(mesh_O.num_faces());
  const auto t0 = Clock::now();

  report("decompose", 0.0);
  std::mt19937 rng(options.seed);
  BoxDecomposition decomposition = DecomposeIntoBoxes(mesh_O, options.boxes, rng);
  sum.boxes = static_cast<int>(decomposition.boxes.size());
  const auto t1 = Clock::now();

  report("hierarchies", 0.0);
  const ObjectRayCaster rays(mesh_O);
  std::optional<double> support_z_O;
  if (options.on_support)
    support_z_O = mesh_O.vertices.row(2).minCoeff() + options.support_clearance;
  const GripperCollisionChecker checker(mesh_O, rays, options.gripper, support_z_O);
  const auto t2 = Clock::now();

  report("check", 0.0);
  const HypothesisSet hyps =
      GenerateHypotheses(decomposition.boxes, options.hypotheses, options.gripper.max_opening);
  sum.hypotheses = static_cast<int>(hyps.hypotheses.size());
  std::vector<std::pair<const GraspHypothesis*, HypothesisCheck>> kept;
  for (size_t i = 0; i < hyps.hypotheses.size(); ++i) {
    const GraspHypothesis& h = hyps.hypotheses[i];
    const HypothesisCheck c = CheckHypothesis(h, checker, rays, options.check);
    sum.placements += c.placements;
    switch (c.verdict) {
      case HypothesisVerdict::kKept:
        break;
      case HypothesisVerdict::kKeptShifted:
        ++sum.shifted;
        break;
      case HypothesisVerdict::kKeptRetreated:
        ++sum.retreated;
        break;
      case HypothesisVerdict::kTooWide:
        ++sum.too_wide;
        break;
      case HypothesisVerdict::kPalmCollides:
        ++sum.palm_collides;
        break;
      case HypothesisVerdict::kBothFingersCollide:
        ++sum.both_fingers;
        break;
      case HypothesisVerdict::kOneFingerCollides:
        ++sum.one_finger;
        break;
    }
    if (c.kept()) {
      // Depths clamped to a thin box, and rims backed off to the same free
      // placement, give the same grasp more than once: keep it once.
      const bool duplicate = std::any_of(kept.begin(), kept.end(), [&](const auto& k) {
        return std::abs(k.first->opening - h.opening) < 1e-9 &&
               (k.second.X_OG.translation() - c.X_OG.translation()).norm() < kDuplicateDistance &&
               RotationAngle(k.second.X_OG.linear(), c.X_OG.linear()) < kDuplicateAngle;
      });
      if (duplicate) {
        ++sum.duplicates;
      } else {
        kept.emplace_back(&h, c);
      }
    }
    if (i % 64 == 0) report("check", static_cast<double>(i) / hyps.hypotheses.size());
  }
  const auto t3 = Clock::now();

  report("quality", 0.0);
  std::vector<Grasp> grasps;
  for (size_t i = 0; i < kept.size(); ++i) {
    const auto& [h, c] = kept[i];
    const GraspQuality q =
        EvaluateGrasp(rays, options.gripper, c.X_OG, h->opening, options.quality, rng);
    if (i % 64 == 0) report("quality", static_cast<double>(i) / kept.size());
    if (!q.contacts) {
      ++sum.no_contact;
      continue;
    }
    if (std::max(q.nominal.angle_a, q.nominal.angle_b) > options.max_contact_angle) {
      ++sum.steep_contact;
      continue;
    }
    Grasp g;
    g.X_OG = c.X_OG;
    g.standoff = options.check.standoff;
    g.opening = h->opening;
    g.width = q.contacts->width;
    g.contact_a_O = q.contacts->a.p_O;
    g.contact_b_O = q.contacts->b.p_O;
    g.normal_a_O = q.contacts->a.n_O;
    g.normal_b_O = q.contacts->b.n_O;
    g.score = q.score;
    g.force_closure = q.nominal.force_closure;
    g.box = h->box;
    g.face = h->face;
    g.shift = c.shift;
    grasps.push_back(g);
  }
  const auto t4 = Clock::now();

  GraspSetInfo info;
  info.max_opening = options.gripper.max_opening;
  info.friction = options.quality.friction;
  info.score_kind = ScoreDescription(options.quality);
  GraspDatabase out{
      GraspSet(std::move(grasps), decomposition.boxes, info), std::move(decomposition), {}};
  sum.kept = static_cast<int>(out.grasps.size());
  sum.force_closure = static_cast<int>(out.grasps.CountForceClosure());
  sum.decompose_s = Seconds(t0, t1);
  sum.bvh_s = Seconds(t1, t2);
  sum.check_s = Seconds(t2, t3);
  sum.quality_s = Seconds(t3, t4);
  sum.total_s = Seconds(t0, Clock::now());
  out.summary = sum;
  return out;
}

}  // namespace kg
