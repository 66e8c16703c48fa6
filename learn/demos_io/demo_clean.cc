#include "learn/demos_io/demo_clean.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "learn/demos_io/differentiate.h"
#include "runtime/common/error.h"

namespace kg {

const char* ToString(ResampleMode mode) {
  switch (mode) {
    case ResampleMode::kTime:
      return "time";
    case ResampleMode::kArcLength:
      return "arc";
    default:
      return "none";
  }
}

ResampleMode ParseResampleMode(const std::string& text) {
  if (text == "none") return ResampleMode::kNone;
  if (text == "time") return ResampleMode::kTime;
  if (text == "arc") return ResampleMode::kArcLength;
  throw ArgumentError("expected none, time or arc, got '" + text + "'");
}

bool DemoCleanOptions::IsValid(std::string* error) const {
  std::string why;
  if (!(glitch_factor > 1))
    why = "glitch_factor must be > 1";
  else if (!(glitch_floor >= 0))
    why = "glitch_floor must be >= 0";
  else if (smooth_half_window < 0)
    why = "smooth_half_window must be >= 0";
  else if (derivative_half_window < 1)
    why = "derivative_half_window must be >= 1";
  else if (!(rest_fraction >= 0 && rest_fraction < 0.5))
    why = "rest_fraction must be in [0, 0.5)";
  else if (resample != ResampleMode::kNone && !(resample_step > 0 && std::isfinite(resample_step)))
    why = "resampling needs a finite resample_step > 0";
  if (error) *error = why;
  return why.empty();
}

int DemoCleanReport::num_glitches() const {
  int n = 0;
  for (const auto& d : demos) n += static_cast<int>(d.glitches.size());
  return n;
}

std::string DemoCleanReport::Text() const {
  std::ostringstream out;
  char buf[256];
  int inserted = 0, trimmed = 0, derived = 0;
  for (const auto& d : demos) {
    std::snprintf(buf, sizeof buf, "demo %d: %d -> %d samples, %.3f -> %.3f s", d.id, d.samples_in,
                  d.samples_out, d.duration_in, d.duration_out);
    out << buf;
    if (d.glitches.empty()) out << ", no glitch";
    for (const auto& g : d.glitches) {
      std::snprintf(buf, sizeof buf, ", %s at line %d (%.4g where %.3g expected%s)",
                    g.spike ? "spike" : "jump", g.line, g.jump, g.expected,
                    g.spike ? ", sample replaced" : "");
      out << buf;
      if (!g.spike) {
        std::snprintf(buf, sizeof buf, " refilled: %d samples over %.3f s", g.samples_inserted,
                      g.gap_seconds);
        out << buf;
      }
      inserted += g.samples_inserted;
    }
    if (d.smoothed) {
      std::snprintf(buf, sizeof buf, ", smoothed (largest move %.3g)", d.max_smoothing_change);
      out << buf;
    }
    if (d.velocities_derived) out << ", velocities derived";
    if (d.trimmed_start + d.trimmed_end > 0) {
      out << ", trimmed " << d.trimmed_start << " resting samples at the start and "
          << d.trimmed_end << " at the end";
    }
    trimmed += d.trimmed_start + d.trimmed_end;
    derived += d.velocities_derived ? 1 : 0;
    out << "\n";
  }
  out << "cleaned " << demos.size() << " demos: " << num_glitches() << " glitches repaired ("
      << inserted << " samples inserted), " << trimmed << " resting samples trimmed";
  if (derived > 0) out << ", velocities derived in " << derived;
  out << "\n";
  return out.str();
}

namespace {

struct Samples {
  std::vector<double> t;
  std::vector<Eigen::VectorXd> x, v;
  std::vector<int> line;
};

double Median(std::vector<double> v) {
  if (v.empty()) return 0;
  const size_t mid = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + static_cast<long>(mid), v.end());
  return v[mid];
}

// Cubic Hermite from (xa, va) to (xb, vb) over T at fraction s: position and velocity.
void Hermite(const Eigen::VectorXd& xa, const Eigen::VectorXd& va, const Eigen::VectorXd& xb,
             const Eigen::VectorXd& vb, double T, double s, Eigen::VectorXd* x,
             Eigen::VectorXd* v) {
  const double s2 = s * s, s3 = s2 * s;
  *x = (2 * s3 - 3 * s2 + 1) * xa + (s3 - 2 * s2 + s) * T * va + (-2 * s3 + 3 * s2) * xb +
       (s3 - s2) * T * vb;
  *v = ((6 * s2 - 6 * s) * xa + (3 * s2 - 4 * s + 1) * T * va + (-6 * s2 + 6 * s) * xb +
        (3 * s2 - 2 * s) * T * vb) /
       T;
}

// Steps 1 (glitches) on one demo; returns the repaired samples.
Samples RepairGlitches(const Demo& d, bool have_velocities, const DemoCleanOptions& o,
                       const std::string& source, DemoCleanEntry* entry) {
  const int N = static_cast<int>(d.t.size());
  Samples s;
  for (int i = 0; i < N; ++i) {
    s.t.push_back(d.t(i));
    s.x.push_back(d.x.col(i));
    s.v.push_back(d.xdot.col(i));
    s.line.push_back(d.first_line > 0 ? d.first_line + i : 0);
  }
  if (!o.repair_glitches || N < 4) return s;
  std::vector<double> step(N - 1), expected(N - 1), dt(N - 1);
  for (int i = 0; i + 1 < N; ++i) {
    step[i] = (d.x.col(i + 1) - d.x.col(i)).norm();
    dt[i] = d.t(i + 1) - d.t(i);
  }
  // The neighbours' median step: robust to a few bad samples.
  double robust_path = 0;
  for (int i = 0; i + 1 < N; ++i) {
    std::vector<double> around;
    for (int j = std::max(0, i - 5); j <= std::min(N - 2, i + 5); ++j) {
      if (j != i) around.push_back(step[j]);
    }
    expected[i] = Median(around);
    robust_path += expected[i];
  }
  if (have_velocities) {
    for (int i = 0; i < N; ++i) {
      if (d.xdot.col(i).norm() * (d.t(N - 1) - d.t(0)) > 10 * robust_path + 1e-300) {
        throw InputError(source + ":" + std::to_string(s.line[i]) + ": demo " +
                         std::to_string(d.id) +
                         ": the velocity is implausible (at this speed the whole demo would "
                         "cover ten times its path): a corrupt value; fix or remove the row");
      }
    }
    for (int i = 0; i + 1 < N; ++i) {
      expected[i] = 0.5 * (d.xdot.col(i).norm() + d.xdot.col(i + 1).norm()) * dt[i];
    }
  }
  double path = 0;
  for (double e : expected) path += e;
  const double floor = o.glitch_floor * path;
  auto bad = [&](int i) { return !(step[i] <= o.glitch_factor * expected[i] + floor); };
  const double nominal_dt = Median(dt);
  const double mean_speed = path / std::max(d.t(N - 1) - d.t(0), 1e-300);
  // Spikes first (sample i+1 out and back), then lasting jumps.
  std::vector<bool> spike_at(N, false);
  for (int i = 0; i + 2 < N; ++i) {
    if (!bad(i) || !bad(i + 1)) continue;
    const double across = (d.x.col(i + 2) - d.x.col(i)).norm();
    if (!(across <= o.glitch_factor * (expected[i] + expected[i + 1]) + floor)) continue;
    spike_at[i + 1] = true;
  }
  auto check_size = [&](int i, double jump) {
    if (!(jump <= path)) {
      char buf[200];
      std::snprintf(buf, sizeof buf,
                    ": demo %d: the position jumps by %.4g between two samples, more than the "
                    "demo's whole path (%.4g): a corrupt value, not a recording glitch; fix or "
                    "remove the row",
                    d.id, jump, path);
      throw InputError(source + ":" + std::to_string(s.line[i + 1]) + buf);
    }
  };
  for (int i = 1; i + 1 < N; ++i) {
    if (!spike_at[i]) continue;
    check_size(i - 1, step[i - 1]);
    DemoGlitch g;
    g.line = s.line[i];
    g.jump = step[i - 1];
    g.expected = expected[i - 1];
    g.spike = true;
    const double T = d.t(i + 1) - d.t(i - 1);
    Hermite(s.x[i - 1], s.v[i - 1], s.x[i + 1], s.v[i + 1], T, (d.t(i) - d.t(i - 1)) / T, &s.x[i],
            &s.v[i]);
    entry->glitches.push_back(g);
  }
  Samples out;
  double shift = 0;
  for (int i = 0; i < N; ++i) {
    if (i > 0 && !spike_at[i] && !spike_at[i - 1] && bad(i - 1)) {
      const int a = i - 1;
      check_size(a, step[a]);
      auto speed_at = [&](int k, int other) {
        if (have_velocities) return s.v[k];
        const int j = std::clamp(other, 0, N - 1);
        return Eigen::VectorXd((s.x[std::max(k, j)] - s.x[std::min(k, j)]) /
                               std::max(std::abs(d.t(j) - d.t(k)), 1e-300));
      };
      const Eigen::VectorXd va = speed_at(a, a - 1);
      const Eigen::VectorXd vb = speed_at(i, i + 1);
      const double sum = std::max(va.norm() + vb.norm(), 0.2 * mean_speed);
      const double T = std::max(2 * step[a] / std::max(sum, 1e-300), dt[a]);
      const int m = std::max(1, static_cast<int>(std::lround(T / nominal_dt)));
      DemoGlitch g;
      g.line = s.line[i];
      g.jump = step[a];
      g.expected = expected[a];
      g.gap_seconds = T;
      g.samples_inserted = m - 1;
      for (int k = 1; k < m; ++k) {
        Eigen::VectorXd x, v;
        Hermite(s.x[a], va, s.x[i], vb, T, static_cast<double>(k) / m, &x, &v);
        out.t.push_back(s.t[a] + shift + T * k / m);
        out.x.push_back(x);
        out.v.push_back(v);
        out.line.push_back(0);
      }
      shift += T - dt[a];
      entry->glitches.push_back(g);
    }
    out.t.push_back(s.t[i] + shift);
    out.x.push_back(s.x[i]);
    out.v.push_back(s.v[i]);
    out.line.push_back(s.line[i]);
  }
  return out;
}

Demo ToDemo(const Samples& s, const Demo& like) {
  const int N = static_cast<int>(s.t.size());
  const int D = static_cast<int>(like.x.rows());
  Demo d;
  d.id = like.id;
  d.first_line = like.first_line;
  d.t.resize(N);
  d.x.resize(D, N);
  d.xdot.resize(D, N);
  for (int i = 0; i < N; ++i) {
    d.t(i) = s.t[i];
    d.x.col(i) = s.x[i];
    d.xdot.col(i) = s.v[i];
  }
  return d;
}

// Linear interpolation of t, x, v at the increasing values `at` of the
// non-decreasing key (time or arc length) of d's samples.
Demo Interpolate(const Demo& d, const Eigen::VectorXd& key, const std::vector<double>& at) {
  const int N = static_cast<int>(key.size());
  Demo r;
  r.id = d.id;
  r.first_line = d.first_line;
  r.t.resize(static_cast<int>(at.size()));
  r.x.resize(d.x.rows(), static_cast<int>(at.size()));
  r.xdot.resize(d.x.rows(), static_cast<int>(at.size()));
  int j = 0;
  for (size_t k = 0; k < at.size(); ++k) {
    while (j + 2 < N && key(j + 1) < at[k]) ++j;
    const double span = key(j + 1) - key(j);
    const double w = span > 0 ? std::clamp((at[k] - key(j)) / span, 0.0, 1.0) : 1.0;
    const int c = static_cast<int>(k);
    r.t(c) = (1 - w) * d.t(j) + w * d.t(j + 1);
    r.x.col(c) = (1 - w) * d.x.col(j) + w * d.x.col(j + 1);
    r.xdot.col(c) = (1 - w) * d.xdot.col(j) + w * d.xdot.col(j + 1);
  }
  return r;
}

Demo Resample(const Demo& d, ResampleMode mode, double step) {
  const int N = static_cast<int>(d.t.size());
  Eigen::VectorXd key(N);
  if (mode == ResampleMode::kTime) {
    key = d.t;
  } else {
    key(0) = 0;
    for (int i = 1; i < N; ++i) key(i) = key(i - 1) + (d.x.col(i) - d.x.col(i - 1)).norm();
  }
  std::vector<double> at;
  for (double k = key(0); k < key(N - 1) - 1e-9 * step; k += step) at.push_back(k);
  at.push_back(key(N - 1));
  if (at.size() < 3) at = {key(0), 0.5 * (key(0) + key(N - 1)), key(N - 1)};
  Demo r = Interpolate(d, key, at);
  // Arc-length samples may share a time on a resting stretch: keep t increasing.
  for (int i = 1; i < r.t.size(); ++i) r.t(i) = std::max(r.t(i), r.t(i - 1) + 1e-9);
  return r;
}

}  // namespace

DemoSet CleanDemos(const DemoSet& set, const DemoCleanOptions& o, DemoCleanReport* report) {
  std::string error;
  KG_CHECK_ARG(o.IsValid(&error), "options: ", error);
  DemoSet out = set;
  DemoCleanReport rep;
  for (size_t m = 0; m < set.demos.size(); ++m) {
    const Demo& in = set.demos[m];
    DemoCleanEntry e;
    e.id = in.id;
    e.samples_in = static_cast<int>(in.t.size());
    e.duration_in = in.t(in.t.size() - 1) - in.t(0);
    Demo d = ToDemo(RepairGlitches(in, set.velocities_from_file, o, set.source, &e), in);
    const int N = static_cast<int>(d.t.size());
    if (o.smooth_half_window > 0 && N >= 3) {
      const Eigen::MatrixXd xs = SmoothPositions(d.t, d.x, o.smooth_half_window);
      e.max_smoothing_change = (xs - d.x).colwise().norm().maxCoeff();
      d.x = xs;
      e.smoothed = true;
    }
    if (!set.velocities_from_file && N >= 3) {
      d.xdot = SmoothDerivative(d.t, d.x, o.derivative_half_window);
      e.velocities_derived = true;
    }
    if (o.trim_rest && N >= 3) {
      double path = 0;
      for (int i = 1; i < N; ++i) path += (d.x.col(i) - d.x.col(i - 1)).norm();
      const double r = o.rest_fraction * path;
      int first = 0;
      while (first + 1 < N && (d.x.col(first + 1) - d.x.col(0)).norm() <= r) ++first;
      int last = N - 1;
      while (last - 1 > first && (d.x.col(last - 1) - d.x.col(N - 1)).norm() <= r) --last;
      if (last - first + 1 >= 3) {
        e.trimmed_start = first;
        e.trimmed_end = N - 1 - last;
        const int n = last - first + 1;
        Demo t;
        t.id = d.id;
        t.first_line = d.first_line;
        t.t = d.t.segment(first, n);
        t.x = d.x.middleCols(first, n);
        t.xdot = d.xdot.middleCols(first, n);
        d = std::move(t);
      }
    }
    if (o.resample != ResampleMode::kNone) d = Resample(d, o.resample, o.resample_step);
    d.extra.resize(0, d.t.size());
    e.samples_out = static_cast<int>(d.t.size());
    e.duration_out = d.t(d.t.size() - 1) - d.t(0);
    out.demos[m] = std::move(d);
    rep.demos.push_back(std::move(e));
  }
  out.extra_names.clear();
  if (report) *report = std::move(rep);
  return out;
}

}  // namespace kg
