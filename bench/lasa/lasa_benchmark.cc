#include "bench/lasa/lasa_benchmark.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <mutex>
#include <sstream>
#include <thread>

#include "bench/stats/sample_stats.h"
#include "learn/demos_io/demo_csv.h"
#include "learn/seds/ds_metrics.h"
#include "learn/seds/seds_plot.h"
#include "runtime/common/error.h"
#include "runtime/dynamics/ds_rollout.h"

namespace kg {

SedsOptions LasaBenchSedsOptions() {
  SedsOptions o;
  o.num_components = 10;
  o.subsample.mode = SubsampleMode::kTime;
  o.subsample.points_per_demo = 125;
  o.max_evaluations = 600;
  return o;
}

bool LasaBenchmarkOptions::IsValid(std::string* error) const {
  std::string why;
  if (!seds.IsValid(&why))
    why = "seds: " + why;
  else if (!verification.IsValid(&why))
    why = "verification: " + why;
  else if (threads < 1)
    why = "threads must be >= 1";
  else if (!(convergence_tolerance > 0))
    why = "convergence_tolerance must be > 0";
  else if (!(rollout_max_time > 0))
    why = "rollout_max_time must be > 0";
  if (error) *error = why;
  return why.empty();
}

namespace {

using Clock = std::chrono::steady_clock;

std::vector<Demo> EverySecond(const std::vector<Demo>& demos) {
  std::vector<Demo> out;
  for (const auto& d : demos) {
    Demo s = d;
    const int n = static_cast<int>((d.t.size() + 1) / 2);
    s.t.resize(n);
    s.x.resize(d.x.rows(), n);
    s.xdot.resize(d.x.rows(), n);
    for (int i = 0; i < n; ++i) {
      s.t(i) = d.t(2 * i);
      s.x.col(i) = d.x.col(2 * i);
      s.xdot.col(i) = d.xdot.col(2 * i);
    }
    s.extra.resize(0, 0);
    out.push_back(std::move(s));
  }
  return out;
}

double MeanDtw(const SedsDs& ds, const std::vector<Demo>& demos) {
  RolloutOptions ro;
  ro.dt = 0.01;
  ro.max_time = 30.0;  // at most 3000 Euler steps
  ro.tolerance = 1e-3;
  double sum = 0;
  for (const auto& d : demos) {
    const int start = std::min<int>(19, static_cast<int>(d.x.cols()) - 1);
    const Rollout r = RolloutDs(ds, d.x.col(start), ro);
    sum += DtwDistance(r.positions, d.x);
  }
  return sum / demos.size();
}

LasaShapeResult RunShape(const std::filesystem::path& file, const LasaBenchmarkOptions& options) {
  LasaShapeResult r;
  r.name = file.stem().string();
  r.single_pattern = r.name.rfind("Multi_Models", 0) != 0;
  DemoCsvOptions csv;
  csv.target_frame = TargetFrame::kNone;  // the target is at the origin already
  const DemoSet set = ReadDemoCsv(file, csv);
  if (set.demos.size() < 7 || set.dim() != 2) {
    throw InputError(file.string() + ": expected 7 two-dimensional demos, got " +
                     std::to_string(set.demos.size()) + " of dimension " +
                     std::to_string(set.dim()));
  }
  r.demos = set.demos;
  const std::vector<Demo> train = EverySecond(SelectDemos(set.demos, {0, 1, 2, 3}));
  const std::vector<Demo> test = EverySecond(SelectDemos(set.demos, {4, 5, 6}));
  const Eigen::VectorXd target = Eigen::VectorXd::Zero(2);
  const auto t0 = Clock::now();
  SedsResult learned;
  if (options.lpv) {
    LpvDsOptions lo = options.lpvds;
    lo.seds = options.seds;
    const LpvDsResult lpv = LearnLpvDs(train, target, lo);
    learned.model = lpv.model;
    learned.summary = lpv.summary.AsSedsSummary();
  } else {
    learned = LearnSeds(train, target, options.seds);
  }
  r.train_seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  r.summary = learned.summary;
  r.num_components = learned.summary.num_components;
  // Verification and the demo-start rollouts cover all 7 demos.
  for (int i = 0; i < static_cast<int>(test.size()); ++i) {
    const int m = static_cast<int>(learned.model.demo_starts.cols());
    learned.model.demo_starts.conservativeResize(2, m + 1);
    learned.model.demo_starts.col(m) = test[i].x.col(0);
  }
  r.model = learned.model;
  const SedsDs ds(r.model);
  Eigen::MatrixXd X, V;
  StackSamples(train, 1, &X, &V);
  r.rmse_train = VelocityRmse(ds, X, V);
  r.edot_train = EdotError(ds, X, V);
  StackSamples(test, 1, &X, &V);
  r.rmse_test = VelocityRmse(ds, X, V);
  r.edot_test = EdotError(ds, X, V);
  if (options.compute_dtw) {
    r.dtw_train = MeanDtw(ds, train);
    r.dtw_test = MeanDtw(ds, test);
  }
  const VerificationReport report = VerifyStability(r.model, options.verification);
  r.verified = report.passed();
  r.verification_text = report.Text();
  RolloutOptions ro;
  ro.dt = 0.01;
  ro.max_time = options.rollout_max_time;
  ro.tolerance = options.convergence_tolerance;
  ro.record_every = 1 << 30;
  for (const auto& d : set.demos) {
    const Rollout roll = RolloutDs(ds, d.x.col(0), ro);
    r.starts_converged += roll.converged ? 1 : 0;
    r.max_final_distance = std::max(r.max_final_distance, roll.final_distance);
  }
  return r;
}

}  // namespace

LasaSummary Summarise(const std::vector<const LasaShapeResult*>& shapes) {
  LasaSummary s;
  s.shapes = static_cast<int>(shapes.size());
  if (shapes.empty()) return s;
  std::vector<double> rmse, edot, train, cpu;
  int verified = 0, converged = 0, starts = 0;
  for (const auto* r : shapes) {
    s.mean_rmse_train += r->rmse_train;
    s.mean_rmse_test += r->rmse_test;
    s.mean_edot_train += r->edot_train;
    s.mean_edot_test += r->edot_test;
    s.mean_dtw_test += r->dtw_test;
    s.mean_k += r->num_components;
    rmse.push_back(r->rmse_test);
    edot.push_back(r->edot_test);
    train.push_back(r->train_seconds);
    cpu.push_back(r->summary.cpu_seconds);
    s.max_train_cpu_s = std::max(s.max_train_cpu_s, r->summary.cpu_seconds);
    verified += r->verified ? 1 : 0;
    converged += r->starts_converged;
    starts += static_cast<int>(r->demos.size());
    s.max_train_s = std::max(s.max_train_s, r->train_seconds);
  }
  const double n = static_cast<double>(shapes.size());
  s.mean_rmse_train /= n;
  s.mean_rmse_test /= n;
  s.mean_edot_train /= n;
  s.mean_edot_test /= n;
  s.mean_dtw_test /= n;
  s.mean_k /= n;
  s.median_rmse_test = Median(rmse);
  s.median_edot_test = Median(edot);
  s.median_train_s = Median(train);
  s.median_train_cpu_s = Median(cpu);
  s.verified_fraction = verified / n;
  s.converged_fraction = starts > 0 ? static_cast<double>(converged) / starts : 0.0;
  return s;
}

LasaBenchmarkResult RunLasaBenchmark(
    const LasaBenchmarkOptions& options,
    const std::function<void(int, int, const std::string&)>& progress) {
  std::string error;
  KG_CHECK_ARG(options.IsValid(&error), "options: ", error);
  const auto t0 = Clock::now();
  if (!std::filesystem::is_directory(options.data_dir)) {
    throw InputError(options.data_dir.string() + ": LASA data folder not found");
  }
  std::vector<std::filesystem::path> files;
  if (options.shapes.empty()) {
    for (const auto& e : std::filesystem::directory_iterator(options.data_dir)) {
      if (e.path().extension() == ".csv" && e.path().stem() != "anchors_seds")
        files.push_back(e.path());
    }
    std::sort(files.begin(), files.end(), [](const auto& a, const auto& b) {
      std::string x = a.stem().string(), y = b.stem().string();
      std::transform(x.begin(), x.end(), x.begin(), ::tolower);
      std::transform(y.begin(), y.end(), y.begin(), ::tolower);
      return x < y;
    });
  } else {
    for (const auto& s : options.shapes) files.push_back(options.data_dir / (s + ".csv"));
  }
  if (files.empty()) throw InputError(options.data_dir.string() + ": no shape CSV files");
  for (const auto& f : files) {
    if (!std::filesystem::exists(f)) throw InputError(f.string() + ": shape file not found");
  }
  LasaBenchmarkResult result;
  result.options = options;
  const std::filesystem::path anchor_file = options.data_dir / "anchors_seds.csv";
  if (std::filesystem::exists(anchor_file)) result.anchors = ReadLasaAnchors(anchor_file);
  result.shapes.resize(files.size());
  std::vector<std::string> errors(files.size());
  std::atomic<int> next{0};
  std::atomic<int> done{0};
  std::mutex mutex;
  auto worker = [&] {
    for (int i = next++; i < static_cast<int>(files.size()); i = next++) {
      try {
        result.shapes[i] = RunShape(files[i], options);
      } catch (const std::exception& e) {
        errors[i] = e.what();
      }
      const int d = ++done;
      if (progress) {
        std::lock_guard<std::mutex> lock(mutex);
        progress(d, static_cast<int>(files.size()), files[i].stem().string());
      }
    }
  };
  const int nthreads = std::min<int>(options.threads, static_cast<int>(files.size()));
  std::vector<std::thread> pool;
  for (int t = 1; t < nthreads; ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  for (const auto& e : errors) {
    if (!e.empty()) throw InputError(e);
  }
  std::vector<const LasaShapeResult*> single, all;
  for (const auto& r : result.shapes) {
    all.push_back(&r);
    if (r.single_pattern) single.push_back(&r);
  }
  result.single_pattern = Summarise(single);
  result.all = Summarise(all);
  result.total_seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  return result;
}

LasaAnchors ReadLasaAnchors(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw InputError(file.string() + ": cannot open the anchors file");
  std::string line;
  std::vector<std::string> header;
  LasaAnchors out;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) f.push_back(cell);
    if (header.empty()) {
      header = f;
      if (header.empty() || header[0] != "shape") {
        throw InputError(file.string() + ":1: expected a header starting with 'shape'");
      }
      continue;
    }
    if (f.size() != header.size()) {
      throw InputError(file.string() + ":" + std::to_string(line_no) + ": expected " +
                       std::to_string(header.size()) + " fields, got " + std::to_string(f.size()));
    }
    for (size_t i = 1; i < f.size(); ++i) {
      char* end = nullptr;
      const double v = std::strtod(f[i].c_str(), &end);
      if (end == f[i].c_str() || *end != '\0') {
        throw InputError(file.string() + ":" + std::to_string(line_no) + ": column '" + header[i] +
                         "': '" + f[i] + "' is not a number");
      }
      out[f[0]][header[i]] = v;
    }
  }
  return out;
}

namespace {

template <typename... Args>
std::string Format(const char* format, Args... args) {
  char text[512];
  std::snprintf(text, sizeof(text), format, args...);
  return text;
}

nlohmann::json SummaryJson(const LasaSummary& s, double total_s) {
  return {{"shapes", s.shapes},
          {"mean_rmse_train", s.mean_rmse_train},
          {"mean_rmse_test", s.mean_rmse_test},
          {"median_rmse_test", s.median_rmse_test},
          {"mean_edot_train", s.mean_edot_train},
          {"mean_edot_test", s.mean_edot_test},
          {"median_edot_test", s.median_edot_test},
          {"mean_dtw_test", s.mean_dtw_test},
          {"mean_k", s.mean_k},
          {"verified_fraction", s.verified_fraction},
          {"converged_fraction", s.converged_fraction},
          {"median_train_s", s.median_train_s},
          {"median_train_cpu_s", s.median_train_cpu_s},
          {"max_train_cpu_s", s.max_train_cpu_s},
          {"max_train_s", s.max_train_s},
          {"total_s", total_s}};
}

}  // namespace

nlohmann::json LasaBenchJson(const LasaBenchmarkResult& res) {
  nlohmann::json shapes = nlohmann::json::array();
  for (const LasaShapeResult& r : res.shapes) {
    nlohmann::json j = {{"name", r.name},
                        {"single_pattern", r.single_pattern},
                        {"K", r.num_components},
                        {"rmse_train", r.rmse_train},
                        {"rmse_test", r.rmse_test},
                        {"edot_train", r.edot_train},
                        {"edot_test", r.edot_test},
                        {"dtw_train", r.dtw_train},
                        {"dtw_test", r.dtw_test},
                        {"train_s", r.train_seconds},
                        {"train_cpu_s", r.summary.cpu_seconds},
                        {"em_s", r.summary.em_seconds},
                        {"lbfgs_s", r.summary.optimisation_seconds},
                        {"evaluations", r.summary.evaluations},
                        {"termination", ToString(r.summary.termination)},
                        {"verified", r.verified},
                        {"starts_converged", r.starts_converged},
                        {"max_final_distance", r.max_final_distance}};
    const auto a = res.anchors.find(r.name);
    if (a != res.anchors.end()) j["anchor"] = a->second;
    if (!r.verified) j["verification"] = r.verification_text;
    shapes.push_back(j);
  }
  nlohmann::json j;
  j["summary"] = SummaryJson(res.single_pattern, res.total_seconds);
  j["summary"]["median_train_s"] = res.all.median_train_s;
  j["summary"]["max_train_s"] = res.all.max_train_s;
  j["summary"]["median_train_cpu_s"] = res.all.median_train_cpu_s;
  j["summary"]["max_train_cpu_s"] = res.all.max_train_cpu_s;
  j["summary"]["all_shapes"] = SummaryJson(res.all, res.total_seconds);
  j["summary"]["threads"] = res.options.threads;
  j["summary"]["objective"] = ToString(res.options.seds.objective);
  j["summary"]["method"] = res.options.lpv ? "lpv" : "seds";
  j["shapes"] = shapes;
  return j;
}

std::vector<std::string> LasaBenchReport(const LasaBenchmarkResult& res) {
  const SedsOptions& seds = res.options.seds;
  const std::string k =
      seds.num_components > 0
          ? std::to_string(seds.num_components)
          : "by cross-validation " + std::to_string(seds.k_min) + ":" + std::to_string(seds.k_max);
  std::string text =
      res.options.lpv
          ? Format("LASA benchmark: LPV-DS, K %s, train demos 0-3, test 4-6, every 2nd sample\n",
                   k.c_str())
          : Format("LASA benchmark: SEDS-%s, K %s, train demos 0-3, test 4-6, every 2nd sample\n",
                   ToString(seds.objective), k.c_str());
  text += Format("%-17s %3s %8s %8s %7s %7s %9s %9s %7s %6s %5s | %6s %8s %7s\n", "shape", "K",
                 "rmse_tr", "rmse_te", "edot_tr", "edot_te", "dtw_tr", "dtw_te", "train_s", "verif",
                 "conv", "ref_K", "ref_rmse", "ref_edot");
  for (const LasaShapeResult& r : res.shapes) {
    const auto a = res.anchors.find(r.name);
    const bool has = a != res.anchors.end();
    auto ref = [&](const char* key) { return has ? a->second.at(key) : std::nan(""); };
    text += Format(
        "%-17s %3d %8.3f %8.3f %7.4f %7.4f %9.1f %9.1f %7.3f %6s %3d/7 | %6.1f %8.3f %7.4f\n",
        r.name.c_str(), r.num_components, r.rmse_train, r.rmse_test, r.edot_train, r.edot_test,
        r.dtw_train, r.dtw_test, r.train_seconds, r.verified ? "yes" : "NO", r.starts_converged,
        ref("dsopt_seds_K_mean"), ref("dsopt_seds_rmse_test"), ref("dsopt_seds_edot_test"));
  }
  for (const LasaShapeResult& r : res.shapes) {
    if (!r.verified) text += "\n" + r.name + " failed verification:\n" + r.verification_text;
  }
  const LasaSummary& s = res.single_pattern;
  double ref_rmse_tr = 0, ref_rmse = 0, ref_edot = 0, py_rmse = 0;
  int nref = 0;
  for (const LasaShapeResult& r : res.shapes) {
    const auto a = res.anchors.find(r.name);
    if (!r.single_pattern || a == res.anchors.end()) continue;
    ref_rmse_tr += a->second.at("dsopt_seds_rmse_train");
    ref_rmse += a->second.at("dsopt_seds_rmse_test");
    ref_edot += a->second.at("dsopt_seds_edot_test");
    py_rmse += a->second.at("pyref_K5_rmse_test");
    ++nref;
  }
  text += Format(
      "\nOver the %d single-pattern shapes            this run   stored SEDS (ds-opt)   Python "
      "K=5\n",
      s.shapes);
  if (nref > 0) {
    text += Format("  mean velocity RMSE, train             %8.3f   %8.3f\n", s.mean_rmse_train,
                   ref_rmse_tr / nref);
    text += Format("  mean velocity RMSE, test              %8.3f   %8.3f               %8.3f\n",
                   s.mean_rmse_test, ref_rmse / nref, py_rmse / nref);
    text += Format("  mean edot, test                       %8.4f   %8.4f\n", s.mean_edot_test,
                   ref_edot / nref);
  } else {
    text += Format(
        "  mean velocity RMSE train/test %.3f / %.3f, mean edot test %.4f (no anchors file)\n",
        s.mean_rmse_train, s.mean_rmse_test, s.mean_edot_test);
  }
  text +=
      Format("  median RMSE test %.3f, median edot test %.4f, mean K %.2f, mean DTW test %.1f\n",
             s.median_rmse_test, s.median_edot_test, s.mean_k, s.mean_dtw_test);
  text += Format("  verified %.0f%%, demo-start rollouts within %.2g of the target %.0f%%\n",
                 100 * s.verified_fraction, res.options.convergence_tolerance,
                 100 * s.converged_fraction);
  text += Format(
      "All %d shapes: verified %.0f%%, converged %.0f%%; training per shape: median %.3f s, max "
      "%.3f s wall (CPU "
      "median %.3f s, max %.3f s); benchmark wall time %.1f s (%d threads)\n",
      res.all.shapes, 100 * res.all.verified_fraction, 100 * res.all.converged_fraction,
      res.all.median_train_s, res.all.max_train_s, res.all.median_train_cpu_s,
      res.all.max_train_cpu_s, res.total_seconds, res.options.threads);
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

viz::Figure LasaBenchFigure(const LasaBenchmarkResult& res) {
  const int cols = 6;
  const int rows = static_cast<int>((res.shapes.size() + cols - 1) / cols);
  viz::Figure fig(cols * 300, rows * 300, rows, cols);
  fig.SetTitle("SEDS on LASA: streamlines (blue) and demonstrations (black)");
  for (size_t i = 0; i < res.shapes.size(); ++i) {
    const LasaShapeResult& r = res.shapes[i];
    SedsPlotOptions po;
    po.seeds_per_side = 10;
    po.title = r.name + " (K=" + std::to_string(r.num_components) + ")";
    PlotSedsModel(fig.panel(static_cast<int>(i) / cols, static_cast<int>(i) % cols),
                  SedsDs(r.model), r.demos, po);
  }
  return fig;
}

}  // namespace kg
