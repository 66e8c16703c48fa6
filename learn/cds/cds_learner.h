#pragma once
// Learns a CDS model (Shukla & Billard 2012) from reach demonstrations in
// the grasp frame G (grasp point at the origin, approach axis z_G, the
// gripper coming from negative z_G):
//   1. split every demo into xi_T = (x, y) and xi_A = z;
//   2. fit the master P(xi_T, xidot_T) and the slave P(xi_A, xidot_A) by SEDS
//      (or LPV-DS);
//   3. fit the inference mixture P(|xi_T|, xi_A) by EM whose M-step is
//      followed by the least-norm shift of the xi_A means that makes
//      E[xi_A | |xi_T| = 0] = 0 (the shift of component k is proportional to
//      its gating weight at |xi_T| = 0, which does not depend on the means of xi_A).

#include <string>
#include <vector>

#include "learn/demos_io/demo_set.h"
#include "learn/gmm/gmm_em.h"
#include "learn/lpvds/lpvds_learner.h"
#include "learn/seds/seds_learner.h"
#include "runtime/dynamics/cds_model.h"

namespace kg {

struct CdsOptions {
  SedsOptions master;   // SEDS of xi_T (K = 0: by BIC)
  SedsOptions slave;    // SEDS of xi_A
  EmOptions inference;  // EM of (|xi_T|, xi_A); num_components = K of the inference
  double alpha = 1.0;   // stored slave speed factor (> 0)
  double beta = 1.0;    // stored coupling gain (> 0)
  // true: master and slave are LPV-DS (lpvds_learner.h), each with its
  // SedsOptions above as lpvds.seds and lpvds's other choices.
  bool lpv = false;
  LpvDsOptions lpvds;

  CdsOptions();
  bool IsValid(std::string* error) const;
};

struct CdsSplit {
  std::vector<Demo> tangent;   // xi_T demos, 2-D, m and m/s
  std::vector<Demo> approach;  // xi_A demos, 1-D
  Eigen::MatrixXd inference;   // (2 x N) samples of (|xi_T|, xi_A), m
};

// demos: 3-D positions (x, y, z) in frame G. Throws kg::ArgumentError when a
// demo is not 3-D.
CdsSplit SplitReachDemos(const std::vector<Demo>& demos);

// The constrained M-step: shifts the xi_A means so that E[xi_A | 0] = 0.
void ConstrainInference(GaussianMixture& inference);

struct CdsSummary {
  SedsSummary master;
  SedsSummary slave;
  int inference_components = 0;
  double inference_log_likelihood = 0;  // nats
  double constraint_residual = 0;       // m, |E[xi_A | 0]| of the result
  double seconds = 0;                   // wall time of LearnCds
};

struct CdsResult {
  CdsModel model;
  CdsSummary summary;
};

// Throws kg::ArgumentError for bad options or too little data.
CdsResult LearnCds(const std::vector<Demo>& demos, const CdsOptions& options);

}  // namespace kg
