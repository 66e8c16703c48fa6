#include "bench/ppf/open_set.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <map>
#include <sstream>

#include "bench/ppf/bench_scene.h"
#include "bench/ppf/pose_error.h"
#include "models/kitchenware_variants.h"
#include "runtime/common/atomic_file.h"
#include "runtime/common/error.h"
#include "viz/figure.h"

namespace kg {
namespace {

constexpr double kRocStep = 0.05;

double Rate(int k, int n) { return n > 0 ? static_cast<double>(k) / n : 0.0; }

}  // namespace

bool OpenSetOptions::IsValid(std::string* error) const {
  std::ostringstream why;
  std::string sub;
  if (scenes_per_object < 1)
    why << "scenes_per_object must be >= 1, got " << scenes_per_object;
  else if (!(noise_level >= 0) || noise_level > 10)
    why << "noise_level must be in [0, 10], got " << noise_level;
  else if (!(max_occlusion >= 0) || max_occlusion >= 1)
    why << "max_occlusion must be in [0, 1), got " << max_occlusion;
  else if (!detector.IsValid(&sub))
    why << "detector: " << sub;
  else if (!interpretation.IsValid(&sub))
    why << "interpretation: " << sub;
  if (why.tellp() == 0) return true;
  if (error) *error = why.str();
  return false;
}

OpenSetResult RunOpenSet(const std::vector<std::shared_ptr<const PpfModel>>& models,
                         const std::vector<BenchObject>& known, const OpenSetOptions& options,
                         const std::function<void(const std::string&)>& progress) {
  std::string why;
  KG_CHECK_ARG(options.IsValid(&why), "OpenSetOptions: ", why);
  KG_CHECK_ARG(!models.empty(), "RunOpenSet: no models");
  const auto start = std::chrono::steady_clock::now();
  std::map<std::string, int> model_of;
  for (std::size_t m = 0; m < models.size(); ++m) model_of[models[m]->name()] = static_cast<int>(m);
  std::vector<std::pair<BenchObject, bool>> objects;
  for (const BenchObject& b : known) {
    KG_CHECK_ARG(model_of.count(b.name) > 0, "RunOpenSet: no model of the known object '", b.name,
                 "'");
    objects.emplace_back(b, true);
  }
  for (const std::string& name : KitchenwareVariantNames()) {
    KitchenObject k = MakeKitchenwareVariant(name);
    objects.emplace_back(BenchObject{name, std::move(k.mesh), k.symmetry}, false);
  }
  DetectorOptions detector_options = options.detector;
  detector_options.suppress_overlaps = false;
  const Detector detector(models, detector_options);
  DetectorWorkspace ws;
  OpenSetResult result;
  result.options = options;
  for (std::size_t oi = 0; oi < objects.size(); ++oi) {
    const auto& [object, is_known] = objects[oi];
    for (int k = 0; k < options.scenes_per_object; ++k) {
      if (progress) {
        char msg[160];
        std::snprintf(msg, sizeof(msg), "open set: %s (%s) scene %d/%d, object %zu/%zu",
                      object.name.c_str(), is_known ? "known" : "unknown", k + 1,
                      options.scenes_per_object, oi + 1, objects.size());
        progress(msg);
      }
      BenchSceneOptions so;
      so.noise_level = options.noise_level;
      so.max_occlusion = options.max_occlusion;
      so.seed = options.seed * 7919u + static_cast<unsigned>(oi) * 1009u + static_cast<unsigned>(k);
      const BenchScene bs = MakeBenchScene(object, so);
      OpenSetTrial t;
      t.object = object.name;
      t.known = is_known;
      t.segmented = !bs.cluster.empty() && bs.status != TableTopStatus::kNoPlane;
      if (t.segmented) {
        const DetectionResult r = detector.Detect(bs.cloud_C, &bs.cluster, ws);
        const Eigen::Hyperplane<float, 3> table(bs.table_normal, bs.table_offset);
        const ClusterInterpretation ci =
            InterpretCluster(detector, r, bs.cloud_C, bs.cluster, Eigen::Vector3f::Zero(), table,
                             options.interpretation, ws);
        if (ci.has_candidate) {
          t.candidate = ci.candidate;
          t.score = ci.verification.score;
          t.fit = ci.verification;
          t.tilt = AngleBetween(ci.X_SO.linear().col(2), table.normal().cast<double>());
          t.snapped = ci.snapped;
          if (is_known && ci.candidate == object.name) {
            const PpfModel& m = *models[model_of.at(object.name)];
            t.pose_correct =
                EvaluatePose(ci.X_SO, bs.X_CO, object.symmetry, m.diameter(), m.refine_points())
                    .recognised;
          }
        }
      }
      result.trials.push_back(t);
    }
  }
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

OpenSetRates RatesAt(const OpenSetResult& result, double threshold) {
  OpenSetRates r;
  r.threshold = threshold;
  int known_correct = 0, known_rejected = 0, unknown_correct = 0, wrong = 0;
  for (const OpenSetTrial& t : result.trials) {
    if (!t.segmented) continue;
    const bool named = !t.candidate.empty() && t.score >= threshold;
    if (t.known) {
      ++r.known;
      known_correct += named && t.pose_correct ? 1 : 0;
      known_rejected += named ? 0 : 1;
      wrong += named && t.candidate != t.object ? 1 : 0;
    } else {
      ++r.unknown;
      unknown_correct += named ? 0 : 1;
      wrong += named ? 1 : 0;
    }
  }
  r.known_correct_rate = Rate(known_correct, r.known);
  r.known_rejected_rate = Rate(known_rejected, r.known);
  r.unknown_correct_rate = Rate(unknown_correct, r.unknown);
  r.wrong_name_rate = Rate(wrong, r.known + r.unknown);
  return r;
}

namespace {

nlohmann::json RatesJson(const OpenSetRates& r) {
  return {{"threshold", r.threshold},
          {"known", r.known},
          {"unknown", r.unknown},
          {"known_correct_rate", r.known_correct_rate},
          {"known_rejected_rate", r.known_rejected_rate},
          {"unknown_correct_rate", r.unknown_correct_rate},
          {"wrong_name_rate", r.wrong_name_rate}};
}

}  // namespace

nlohmann::json OpenSetJson(const OpenSetResult& result) {
  const OpenSetOptions& o = result.options;
  nlohmann::json j;
  j["options"] = {{"scenes_per_object", o.scenes_per_object},
                  {"noise_level", o.noise_level},
                  {"max_occlusion", o.max_occlusion},
                  {"seed", o.seed},
                  {"min_score", o.interpretation.min_score},
                  {"tolerance", o.interpretation.verification.tolerance}};
  j["operating_point"] = RatesJson(RatesAt(result, o.interpretation.min_score));
  j["roc"] = nlohmann::json::array();
  for (int i = 0; i * kRocStep <= 1.0 + 1e-9; ++i)
    j["roc"].push_back(RatesJson(RatesAt(result, i * kRocStep)));
  j["trials"] = nlohmann::json::array();
  for (const OpenSetTrial& t : result.trials) {
    j["trials"].push_back(
        {{"object", t.object},
         {"known", t.known},
         {"segmented", t.segmented},
         {"candidate", t.candidate},
         {"score", t.score},
         {"pose_correct", t.pose_correct},
         {"tilt_deg", t.tilt * 180 / M_PI},
         {"snapped", t.snapped},
         {"support", t.fit.support},
         {"explained", t.fit.explained},
         {"violation", t.fit.violation},
         {"size_ok", t.fit.size_ok},
         {"extent_ok", t.fit.extent_ok},
         {"model_extent_m", {t.fit.model_extent.x(), t.fit.model_extent.y()}},
         {"cluster_extent_m", {t.fit.cluster_extent.x(), t.fit.cluster_extent.y()}},
         {"model_top_m", t.fit.model_top},
         {"cluster_top_m", t.fit.cluster_top},
         {"model_bottom_m", t.fit.model_bottom},
         {"cluster_bottom_m", t.fit.cluster_bottom}});
  }
  j["seconds"] = result.seconds;
  return j;
}

void SaveOpenSetFigure(const OpenSetResult& result, const std::string& png_path) {
  viz::Figure fig(1100, 450, 1, 2);
  fig.SetTitle(
      "open set: the shipped objects' models against procedural variants they do not know");
  viz::Panel& roc = fig.panel(0, 0);
  roc.SetTitle("rates against the verification threshold");
  roc.SetLabels("min_score", "rate");
  roc.SetLimits(0, 1, 0, 1);
  std::vector<double> x, known, unknown, wrong;
  for (int i = 0; i * kRocStep <= 1.0 + 1e-9; ++i) {
    const OpenSetRates r = RatesAt(result, i * kRocStep);
    x.push_back(r.threshold);
    known.push_back(r.known_correct_rate);
    unknown.push_back(r.unknown_correct_rate);
    wrong.push_back(r.wrong_name_rate);
  }
  roc.Line(x, known, viz::Palette(0), 2.0, "known named right");
  roc.Line(x, unknown, viz::Palette(1), 2.0, "unknown answered unknown");
  roc.Line(x, wrong, viz::Palette(3), 2.0, "wrong names");
  const double t = result.options.interpretation.min_score;
  roc.Line({t, t}, {0, 1}, viz::kBlack, 1.0, "min_score");
  viz::Panel& scores = fig.panel(0, 1);
  scores.SetTitle("best candidate's score per scene");
  scores.SetLabels("score", "scene (known below, unknown above)");
  std::vector<double> ks, ky, us, uy;
  for (const OpenSetTrial& tr : result.trials) {
    if (!tr.segmented) continue;
    if (tr.known) {
      ks.push_back(tr.score);
      ky.push_back(static_cast<double>(ks.size()));
    } else {
      us.push_back(tr.score);
      uy.push_back(static_cast<double>(ks.size() + us.size()) + 10.0);
    }
  }
  for (double& y : uy) y += static_cast<double>(ks.size());
  scores.SetLimits(0, 1, 0, static_cast<double>(ks.size() * 2 + us.size() + 20));
  scores.Scatter(ks, ky, viz::Palette(0), 2.0, "known");
  scores.Scatter(us, uy, viz::Palette(1), 2.0, "unknown");
  scores.Line({t, t}, {0, static_cast<double>(ks.size() * 2 + us.size() + 20)}, viz::kBlack, 1.0);
  WriteFileAtomically(png_path, fig.EncodePng());
}

std::vector<std::string> OpenSetReport(const OpenSetResult& result) {
  std::vector<std::string> out;
  char line[256];
  const OpenSetRates op = RatesAt(result, result.options.interpretation.min_score);
  std::snprintf(line, sizeof(line),
                "open set at min_score %.2f: known named right %.1f%% (%d), unknown answered "
                "unknown %.1f%% (%d), wrong names %.1f%%, known rejected %.1f%%",
                op.threshold, 100 * op.known_correct_rate, op.known, 100 * op.unknown_correct_rate,
                op.unknown, 100 * op.wrong_name_rate, 100 * op.known_rejected_rate);
  out.emplace_back(line);
  out.emplace_back("threshold  known_right  unknown_right  wrong_name  known_rejected");
  for (int i = 0; i * kRocStep <= 1.0 + 1e-9; ++i) {
    const OpenSetRates r = RatesAt(result, i * kRocStep);
    std::snprintf(line, sizeof(line), "  %.2f      %6.1f%%      %6.1f%%       %5.1f%%      %6.1f%%",
                  r.threshold, 100 * r.known_correct_rate, 100 * r.unknown_correct_rate,
                  100 * r.wrong_name_rate, 100 * r.known_rejected_rate);
    out.emplace_back(line);
  }
  std::map<std::string, std::pair<int, int>> per;  // object -> (right, segmented)
  std::map<std::string, bool> is_known;
  for (const OpenSetTrial& t : result.trials) {
    if (!t.segmented) continue;
    const bool named = !t.candidate.empty() && t.score >= op.threshold;
    const bool right = t.known ? named && t.pose_correct : !named;
    per[t.object].first += right ? 1 : 0;
    per[t.object].second += 1;
    is_known[t.object] = t.known;
  }
  for (const auto& [name, c] : per) {
    std::snprintf(line, sizeof(line), "  %-13s %-8s %d/%d right", name.c_str(),
                  is_known[name] ? "known" : "unknown", c.first, c.second);
    out.emplace_back(line);
  }
  return out;
}

}  // namespace kg
