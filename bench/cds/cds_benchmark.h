#pragma once
// `kgrasp bench cds`: CDS learned on reach demonstrations in the grasp frame
// G, then measured: rollouts from random starts in a 0.6 m box around the
// grasp point (the half behind the object, z > 0, and the 5 cm ball around
// the grasp left out), the same starts with one 5-10 cm push mid-motion, the
// worst approach angle over the last 5 cm, and the time of one controller
// step.

#include <Eigen/Core>
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "learn/demos_io/demo_set.h"
#include "viz/figure.h"

namespace kg {

struct CdsBenchOptions {
  std::filesystem::path demos = "demos/reach_demos.csv";  // reach demos CSV, 3-D positions in G
  int starts = 1000;          // random starts (>= 1), each rolled out unpushed and pushed
  int timing_steps = 200000;  // controller steps timed (>= 1)
  unsigned seed = 1;          // of the starts and the pushes
  int shown_rollouts = 12;    // unpushed rollouts kept for the figure (>= 0), the first ones

  bool IsValid(std::string* error) const;
};

struct CdsBenchResult {
  CdsBenchOptions options;
  std::vector<Demo> demos;            // as read, positions in G (m)
  double learn_s = 0;                 // wall time of LearnCds
  double constraint_residual_m = 0;   // |E[xi_A | 0]| of the learned inference model
  int converged = 0;                  // unpushed rollouts ending within 1 mm of the grasp
  double max_final_error_m = 0;       // worst final distance of the unpushed rollouts
  double max_approach_angle_deg = 0;  // worst over the last 5 cm, unpushed
  int pushed_converged = 0;           // the same, pushed
  double pushed_max_approach_angle_deg = 0;
  double step_us = 0;                  // mean wall time of one CdsController::Step
  double step_checksum = 0;            // sum of the commands' q_GE.w() (keeps the loop honest)
  std::vector<Eigen::MatrixXd> shown;  // (3 x N) m, G: the first shown_rollouts unpushed rollouts

  double converged_fraction() const { return static_cast<double>(converged) / options.starts; }
  double pushed_converged_fraction() const {
    return static_cast<double>(pushed_converged) / options.starts;
  }
};

// Called after each start with the count done so far.
using CdsBenchProgress = std::function<void(int done, int total)>;

// Runs the benchmark. Throws kg::ArgumentError for invalid options,
// kg::InputError for an unreadable demos file.
CdsBenchResult RunCdsBenchmark(const CdsBenchOptions& options,
                               const CdsBenchProgress& progress = nullptr);

// {"summary": {starts, converged_fraction, max_final_error_m, max_approach_angle_deg,
// perturbed_converged_fraction, perturbed_max_approach_angle_deg, step_us, learn_s,
// constraint_residual_m}}.
nlohmann::json CdsBenchJson(const CdsBenchResult& result);

// The summary lines the CLI prints.
std::vector<std::string> CdsBenchReport(const CdsBenchResult& result);

// The demos and the shown rollouts in the four projections of
// learn/cds/cds_plot.h (1000 x 900 pixels).
viz::Figure CdsBenchFigure(const CdsBenchResult& result);

}  // namespace kg
