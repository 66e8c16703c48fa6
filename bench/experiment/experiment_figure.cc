#include "bench/experiment/experiment_figure.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "runtime/common/atomic_file.h"
#include "runtime/common/error.h"
#include "viz/figure.h"

namespace kg {
namespace {

constexpr double kLatencyGoalMs = 50.0;  // issue goal: perception-to-first-motion latency per frame

std::string Percent(double rate) {
  char text[16];
  std::snprintf(text, sizeof(text), "%.1f%%", 100.0 * rate);
  return text;
}

void SuccessPanel(viz::Panel& p, const ExperimentSummary& s) {
  std::vector<std::pair<std::string, SuccessCount>> rows(s.per_object.begin(), s.per_object.end());
  rows.emplace_back("all", s.total);
  for (size_t i = 0; i < rows.size(); ++i) {
    const double x = static_cast<double>(i);
    const SuccessCount& c = rows[i].second;
    const Interval ci = c.wilson();
    p.Bars({x}, {100.0 * c.rate()}, 0.6, viz::Palette(static_cast<int>(i)));
    p.Line({x, x}, {100.0 * ci.low, 100.0 * ci.high}, viz::kBlack, 2.0);
    for (const double end : {ci.low, ci.high}) {
      p.Line({x - 0.12, x + 0.12}, {100.0 * end, 100.0 * end}, viz::kBlack, 2.0);
    }
    p.Text(x - 0.3, 4.0, rows[i].first, viz::Color{1, 1, 1, 1}, 10.0);
    p.Text(x - 0.3, 104.0,
           std::to_string(c.successes) + "/" + std::to_string(c.episodes) + " " + Percent(c.rate()),
           viz::kBlack, 10.0);
  }
  p.SetTitle("success rate, 95% Wilson interval");
  p.SetLabels("object", "%");
  p.SetLimits(-0.6, static_cast<double>(rows.size()) - 0.4, 0.0, 112.0);
}

// Horizontal bars, one row per cause, its name left of the axis.
void CausePanel(viz::Panel& p, const ExperimentSummary& s) {
  int most = 1;
  for (const auto& [cause, count] : s.failure_causes) most = std::max(most, count);
  double y = static_cast<double>(s.failure_causes.size()) - 1.0;
  for (const auto& [cause, count] : s.failure_causes) {
    if (count > 0) {
      p.Polygon({0.0, 1.0 * count, 1.0 * count, 0.0}, {y - 0.3, y - 0.3, y + 0.3, y + 0.3},
                viz::Palette(3), viz::Palette(3));
    }
    p.Text(-0.75 * most, y - 0.1, cause, viz::kBlack, 10.0);
    p.Text(count + 0.02 * most, y - 0.1, std::to_string(count), viz::kBlack, 10.0);
    y -= 1.0;
  }
  p.SetTitle("failures by cause (" + std::to_string(s.total.episodes - s.total.successes) + " of " +
             std::to_string(s.total.episodes) + " episodes)");
  p.SetLabels("episodes", "");
  p.SetLimits(-0.8 * most, 1.15 * most, -0.7, static_cast<double>(s.failure_causes.size()) - 0.3);
}

void LatencyPanel(viz::Panel& p, const ExperimentSummary& s) {
  int colour = 0;
  double top = kLatencyGoalMs;
  for (const auto& [name, count] : s.per_object) {
    std::vector<double> x, y;
    for (const EpisodeRecord& e : s.episodes) {
      if (e.object != name || e.perception_cpu_ms <= 0.0) continue;
      x.push_back(e.index);
      y.push_back(e.perception_cpu_ms);
      top = std::max(top, e.perception_cpu_ms);
    }
    p.Scatter(x, y, viz::Palette(colour++), 2.5, name);
  }
  const double last = static_cast<double>(std::max<size_t>(s.episodes.size(), 2) - 1);
  p.Line({0.0, last}, {kLatencyGoalMs, kLatencyGoalMs}, viz::kGrey, 1.5, "50 ms goal");
  p.SetTitle("perception-to-first-motion latency (thread CPU), median " +
             std::to_string(static_cast<int>(s.perception_cpu_ms.median + 0.5)) + " ms");
  p.SetLabels("episode", "ms");
  p.SetLimits(-0.5, last + 0.5, 0.0, 1.1 * top);
}

void StagePanel(viz::Panel& p, const ExperimentSummary& s) {
  const std::pair<const char*, const Spread*> stages[] = {{"segmentation", &s.segmentation_ms},
                                                          {"detection", &s.detection_ms},
                                                          {"selection", &s.selection_ms},
                                                          {"latency", &s.perception_ms}};
  double top = 1.0;
  for (size_t i = 0; i < std::size(stages); ++i) {
    const double x = static_cast<double>(i);
    const Spread& sp = *stages[i].second;
    p.Bars({x - 0.18}, {sp.median}, 0.34, viz::Palette(0), i == 0 ? "median" : "");
    p.Bars({x + 0.18}, {sp.p95}, 0.34, viz::Palette(1), i == 0 ? "p95" : "");
    p.Text(x - 0.4, -0.05 * std::max(top, s.perception_ms.p95), stages[i].first, viz::kBlack, 10.0);
    top = std::max(top, sp.p95);
  }
  p.SetTitle("perception stages (wall clock)");
  p.SetLabels("stage", "ms");
  p.SetLimits(-0.6, static_cast<double>(std::size(stages)) - 0.4, -0.09 * top, 1.1 * top);
}

// With --faults: per fault kind, the share of the episodes it took effect in
// that still succeeded (recovered) and that failed with the arm at rest and
// no safety violation (safe end).
void FaultPanel(viz::Panel& p, const ExperimentSummary& s) {
  double x = 0.0;
  for (const auto& [name, t] : s.faults) {
    const double fired = std::max(t.fired, 1);
    p.Bars({x - 0.18}, {100.0 * t.recovered / fired}, 0.34, viz::Palette(2),
           x == 0.0 ? "recovered" : "");
    p.Bars({x + 0.18}, {100.0 * t.safe_ends / fired}, 0.34, viz::Palette(1),
           x == 0.0 ? "failed, safe end" : "");
    p.Text(x - 0.45, x == std::floor(x / 2.0) * 2.0 ? -5.0 : -10.0, name, viz::kBlack, 9.0);
    p.Text(x - 0.4, 104.0, std::to_string(t.recovered) + "/" + std::to_string(t.fired), viz::kBlack,
           10.0);
    x += 1.0;
  }
  p.SetTitle("faults: recovered / took effect");
  p.SetLabels("fault", "%");
  p.SetLimits(-0.6, std::max(x, 1.0) - 0.4, -14.0, 112.0);
}

// The safety invariants' violations over every control step of the run.
void SafetyPanel(viz::Panel& p, const ExperimentSummary& s) {
  int most = 1;
  for (const int v : s.safety_violations) most = std::max(most, v);
  for (int i = 0; i < kNumSafetyInvariants; ++i) {
    const double y = kNumSafetyInvariants - 1.0 - i;
    const int v = s.safety_violations[i];
    if (v > 0) {
      p.Polygon({0.0, 1.0 * v, 1.0 * v, 0.0}, {y - 0.3, y - 0.3, y + 0.3, y + 0.3}, viz::Palette(3),
                viz::Palette(3));
    }
    p.Text(-0.75 * most, y - 0.1, ToString(static_cast<SafetyInvariant>(i)), viz::kBlack, 10.0);
    p.Text(v + 0.02 * most, y - 0.1, std::to_string(v), viz::kBlack, 10.0);
  }
  p.SetTitle("safety violations: " + std::to_string(s.total_safety_violations()) + " in " +
             std::to_string(s.safety_checks) + " checks; arm at rest after " +
             std::to_string(s.episodes_at_rest) + "/" + std::to_string(s.total.episodes));
  p.SetLabels("violations", "");
  p.SetLimits(-0.8 * most, 1.15 * most, -0.7, kNumSafetyInvariants - 0.3);
}

}  // namespace

void WriteExperimentFigure(const ExperimentSummary& summary, const std::filesystem::path& png) {
  KG_CHECK_ARG(!summary.episodes.empty() && summary.total.episodes > 0,
               "WriteExperimentFigure: no episodes");
  const bool faults = !summary.faults.empty();
  viz::Figure fig(1400, faults ? 1350 : 900, faults ? 3 : 2, 2);
  fig.SetTitle("kgrasp experiment: " + std::to_string(summary.total.successes) + " of " +
               std::to_string(summary.total.episodes) + " episodes succeeded (" +
               Percent(summary.total.rate()) + ")");
  SuccessPanel(fig.panel(0, 0), summary);
  CausePanel(fig.panel(0, 1), summary);
  LatencyPanel(fig.panel(1, 0), summary);
  StagePanel(fig.panel(1, 1), summary);
  if (faults) {
    FaultPanel(fig.panel(2, 0), summary);
    SafetyPanel(fig.panel(2, 1), summary);
  }
  WriteFileAtomically(png, fig.EncodePng());
}

}  // namespace kg
