#include "bench/experiment/distractor_figure.h"

#include <algorithm>
#include <string>
#include <vector>

#include "runtime/common/atomic_file.h"
#include "runtime/common/error.h"
#include "viz/figure.h"

namespace kg {
namespace {

// Three bars per row (counts), a row label under each group.
void GroupedBars(viz::Panel& p, const std::vector<std::string>& rows,
                 const std::vector<std::vector<int>>& counts,
                 const std::vector<std::string>& legend) {
  int top = 1;
  for (const auto& c : counts) top = std::max(top, *std::max_element(c.begin(), c.end()));
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const double x = static_cast<double>(r);
    for (std::size_t k = 0; k < legend.size(); ++k) {
      const double dx = (static_cast<double>(k) - 1.0) * 0.27;
      p.Bars({x + dx}, {static_cast<double>(counts[r][k])}, 0.25,
             viz::Palette(static_cast<int>(k == 2 ? 3 : k)), r == 0 ? legend[k] : "");
      p.Text(x + dx - 0.08, counts[r][k] + 0.02 * top, std::to_string(counts[r][k]), viz::kBlack,
             9.0);
    }
    p.Text(x - 0.4, -0.07 * top, rows[r], viz::kBlack, 10.0);
  }
  p.SetLimits(-0.6, static_cast<double>(rows.size()) - 0.4, -0.12 * top, 1.15 * top);
}

}  // namespace

void WriteDistractorFigure(const ExperimentSummary& summary, const std::filesystem::path& png) {
  KG_CHECK_ARG(summary.with_distractors.episodes > 0,
               "WriteDistractorFigure: no episode with distractors");
  std::map<std::string, std::vector<int>> per_target;  // episodes, successes, distractor grasps
  for (const EpisodeRecord& e : summary.episodes) {
    if (e.distractors.empty()) continue;
    std::vector<int>& c = per_target[e.object];
    c.resize(3);
    ++c[0];
    c[1] += e.success;
    c[2] += e.grasped_distractor;
  }
  std::vector<std::string> rows;
  std::vector<std::vector<int>> counts;
  for (const auto& [name, c] : per_target) {
    rows.push_back(name);
    counts.push_back(c);
  }
  viz::Figure fig(1400, 500, 1, 2);
  fig.SetTitle("mixed scenes: " + std::to_string(summary.with_distractors.episodes) +
               " episodes with unknown objects beside the target; grasps of a distractor: " +
               std::to_string(summary.distractor_grasps));
  viz::Panel& left = fig.panel(0, 0);
  GroupedBars(left, rows, counts, {"episodes", "successes", "grasps of a distractor"});
  left.SetTitle("per target object");
  left.SetLabels("target", "episodes");
  rows.clear();
  counts.clear();
  for (const auto& [name, c] : summary.per_distractor) {
    rows.push_back(name);
    counts.push_back({c.placed, c.named, c.grasped});
  }
  viz::Panel& right = fig.panel(0, 1);
  GroupedBars(right, rows, counts, {"on the table", "named as a known object", "grasped"});
  right.SetTitle("per distractor (procedural variants no model knows)");
  right.SetLabels("distractor", "episodes");
  WriteFileAtomically(png, fig.EncodePng());
}

}  // namespace kg
