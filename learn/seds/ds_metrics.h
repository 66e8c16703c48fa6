#pragma once
// Accuracy figures of a learned dynamical system against demonstrations, as
// defined in ../shared/data/lasa/README.md (after ds-opt's evaluation code).

#include <Eigen/Core>

#include "runtime/dynamics/seds_ds.h"

namespace kg {

// Mean over points of sqrt(mean over dims of (f(x_n) - xdot_n)^2); units/s.
// X, Xdot: (D x N) positions (model frame) and demonstrated velocities.
double VelocityRmse(const SedsDs& ds, const Eigen::MatrixXd& X, const Eigen::MatrixXd& Xdot);

// Mean over points of |1 - cos(angle between f(x_n) and xdot_n)|, over the
// points where both vectors are non-zero (the direction is undefined at rest).
double EdotError(const SedsDs& ds, const Eigen::MatrixXd& X, const Eigen::MatrixXd& Xdot);

// The optimal dynamic time warping alignment of the columns of a (D x Na)
// and b (D x Nb), steps (1,0), (0,1), (1,1) (MATLAB's dtw): its cost, the
// smallest sum of Euclidean distances, and its number of aligned pairs
// (between cost-equal predecessors the diagonal one, then the one from a's
// previous column, is kept).
struct DtwAlignment {
  double cost = 0;
  int pairs = 0;
};
DtwAlignment AlignDtw(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b);

// Dynamic time warping distance: AlignDtw(a, b).cost.
double DtwDistance(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b);

}  // namespace kg
