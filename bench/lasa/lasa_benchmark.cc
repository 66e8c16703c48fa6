#include "bench/lasa/lasa_benchmark.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <fstream>
#include <mutex>
#include <sstream>
#include <thread>

#include "learn/demos_io/demo_csv.h"
#include "learn/seds/ds_metrics.h"
#include "runtime/common/error.h"
#include "runtime/dynamics/ds_rollout.h"

namespace kg {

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
  SedsResult learned = LearnSeds(train, target, options.seds);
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

double Median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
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

std::map<std::string, std::map<std::string, double>> ReadLasaAnchors(
    const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw InputError(file.string() + ": cannot open the anchors file");
  std::string line;
  std::vector<std::string> header;
  std::map<std::string, std::map<std::string, double>> out;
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

}  // namespace kg
