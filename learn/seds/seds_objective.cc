#include "learn/seds/seds_objective.h"

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <vector>

#include "runtime/common/error.h"

namespace kg {

struct SedsObjectiveFunction::Kernel {
  virtual ~Kernel() = default;
  virtual double Evaluate(const double* theta, double* grad) = 0;
};

namespace {

template <int D>
class KernelD final : public SedsObjectiveFunction::Kernel {
 public:
  using Vec = Eigen::Matrix<double, D, 1>;
  using Mat = Eigen::Matrix<double, D, D>;

  KernelD(const Eigen::MatrixXd& X, const Eigen::MatrixXd& Xdot, const SedsLayout& layout,
          double eps, const SedsParameters& gating, const Eigen::MatrixXd& lyapunov,
          const Eigen::VectorXd& weights)
      : w_(weights.size() == 0 ? Eigen::VectorXd::Ones(X.cols()) : weights),
        Q_(lyapunov.size() == 0 ? Mat(Mat::Identity()) : Mat(lyapunov.inverse())),
        K_(layout.num_components),
        eps_(eps),
        lik_(layout.objective == SedsObjective::kLikelihood),
        free_gating_(layout.optimize_gating),
        block_(layout.BlockSize()),
        comp_(K_),
        acc_(K_),
        l_(K_),
        z_(K_),
        y_(K_) {
    const int N = static_cast<int>(X.cols());
    for (int n = 0; n < N; ++n) {
      x_.emplace_back(X.col(n));
      v_.emplace_back(Xdot.col(n));
    }
    if (!free_gating_) {
      // log N(x_n; mu_k, L_k L_k^T), point-major.
      log_density_.resize(static_cast<size_t>(N) * K_);
      for (int k = 0; k < K_; ++k) {
        const Mat L = gating.L[k];
        const Vec mu = gating.means.col(k);
        const double log_norm = -L.diagonal().array().log().sum() - 0.5 * D * std::log(2.0 * M_PI);
        for (int n = 0; n < N; ++n) {
          const Vec z = L.template triangularView<Eigen::Lower>().solve(x_[n] - mu);
          log_density_[static_cast<size_t>(n) * K_ + k] = log_norm - 0.5 * z.squaredNorm();
        }
      }
    }
  }

  double Evaluate(const double* theta, double* grad) override {
    Unpack(theta);
    const bool want_grad = grad != nullptr;
    if (want_grad) {
      for (Acc& a : acc_) a.Zero();
    }
    const int N = static_cast<int>(x_.size());
    double J = 0;
    for (int n = 0; n < N; ++n) {
      const Vec& x = x_[n];
      const Vec& v = v_[n];
      const double* ld = free_gating_ ? nullptr : &log_density_[static_cast<size_t>(n) * K_];
      double lmax = -std::numeric_limits<double>::infinity();
      for (int k = 0; k < K_; ++k) {
        const Comp& c = comp_[k];
        double l;
        if (free_gating_) {
          z_[k].noalias() = c.Linv.template triangularView<Eigen::Lower>() * (x - c.mu);
          l = c.log_w - 0.5 * z_[k].squaredNorm();
        } else {
          l = c.log_w + ld[k];
        }
        if (lik_) {
          y_[k].noalias() = c.Minv.template triangularView<Eigen::Lower>() * (v - c.A * x);
          l -= 0.5 * y_[k].squaredNorm();
        } else {
          y_[k].noalias() = c.A * x;
        }
        l_[k] = l;
        if (l > lmax) lmax = l;
      }
      double sum = 0;
      for (int k = 0; k < K_; ++k) {
        l_[k] = std::exp(l_[k] - lmax);
        sum += l_[k];
      }
      const double inv = 1.0 / sum;
      for (int k = 0; k < K_; ++k) l_[k] *= inv;  // now h_k (gating or joint posterior)
      if (lik_) {
        J -= lmax + std::log(sum);
        if (!want_grad) continue;
        for (int k = 0; k < K_; ++k) Accumulate(k, l_[k], (l_[k] * y_[k]) * x.transpose());
      } else {
        Vec f = Vec::Zero();
        for (int k = 0; k < K_; ++k) f.noalias() += l_[k] * y_[k];
        const Vec r = f - v;
        J += 0.5 * w_(n) * r.squaredNorm();
        if (!want_grad) continue;
        const Vec rw = w_(n) * r;  // dJ/df at this point, up to 1/N
        const double rf = rw.dot(f);
        for (int k = 0; k < K_; ++k) {
          Accumulate(k, l_[k] * (rw.dot(y_[k]) - rf), (l_[k] * rw) * x.transpose());
        }
      }
    }
    const double s = (lik_ ? -1.0 : 1.0) / N;
    if (want_grad) {
      for (int k = 0; k < K_; ++k) Gradient(k, s, grad + k * block_);
    }
    return J / N;
  }

 private:
  struct Comp {
    double log_w = 0;  // log pi_k [- log det L_k - D/2 log 2 pi] [- log det M_k - D/2 log 2 pi]
    double prior = 0;
    Vec mu;
    Mat L, Linv, B, A, M, Minv;
  };
  struct Acc {
    double w;  // sum of the per-point weights g_nk (dJ/dl_nk up to the factor s)
    Vec z;     // sum g z
    Mat zz;    // sum g z z^T
    Mat G;     // MSE: sum h r x^T; likelihood: sum g u x^T
    Mat uu;    // likelihood: sum g u u^T
    void Zero() {
      w = 0;
      z.setZero();
      zz.setZero();
      G.setZero();
      uu.setZero();
    }
  };

  template <typename GTerm>
  void Accumulate(int k, double g, const GTerm& G_term) {
    Acc& a = acc_[k];
    a.w += g;
    if (free_gating_) {
      a.z.noalias() += g * z_[k];
      a.zz.noalias() += (g * z_[k]) * z_[k].transpose();
    }
    a.G.noalias() += G_term;
    if (lik_) a.uu.noalias() += (g * y_[k]) * y_[k].transpose();
  }

  static Mat LowerLogDiag(const double*& in) {
    Mat L = Mat::Zero();
    for (int i = 0; i < D; ++i) {
      for (int j = 0; j <= i; ++j) L(i, j) = i == j ? std::exp(*in++) : *in++;
    }
    return L;
  }

  void Unpack(const double* theta) {
    double amax = -std::numeric_limits<double>::infinity();
    for (int k = 0; k < K_; ++k) amax = std::max(amax, theta[k * block_]);
    double asum = 0;
    for (int k = 0; k < K_; ++k) asum += std::exp(theta[k * block_] - amax);
    const double log_norm = amax + std::log(asum);
    const double log_2pi = std::log(2.0 * M_PI);
    for (int k = 0; k < K_; ++k) {
      const double* in = theta + k * block_;
      Comp& c = comp_[k];
      const double a = *in++;
      c.prior = std::exp(a - log_norm);
      c.log_w = a - log_norm;
      if (free_gating_) {
        for (int i = 0; i < D; ++i) c.mu(i) = *in++;
        c.L = LowerLogDiag(in);
        c.Linv = c.L.template triangularView<Eigen::Lower>().solve(Mat::Identity());
        c.log_w -= c.L.diagonal().array().log().sum() + 0.5 * D * log_2pi;
      }
      for (int i = 0; i < D; ++i) {
        for (int j = 0; j < D; ++j) c.B(i, j) = *in++;
      }
      Mat S = Mat::Zero();
      for (int i = 1; i < D; ++i) {
        for (int j = 0; j < i; ++j) {
          S(i, j) = *in;
          S(j, i) = -*in++;
        }
      }
      c.A = Q_ * (-(c.B * c.B.transpose()) - eps_ * Mat::Identity() + S);
      if (lik_) {
        c.M = LowerLogDiag(in);
        c.Minv = c.M.template triangularView<Eigen::Lower>().solve(Mat::Identity());
        c.log_w -= c.M.diagonal().array().log().sum() + 0.5 * D * log_2pi;
      }
    }
  }

  // Chain rule from the accumulated sums to component k's parameters.
  void Gradient(int k, double s, double* out) const {
    const Comp& c = comp_[k];
    const Acc& a = acc_[k];
    *out++ = lik_ ? s * a.w + c.prior : s * a.w;
    if (free_gating_) {
      const Vec dmu = s * (c.Linv.transpose() * a.z);
      for (int i = 0; i < D; ++i) *out++ = dmu(i);
      const Mat dL = s * (c.Linv.transpose() * a.zz);
      for (int i = 0; i < D; ++i) {
        for (int j = 0; j <= i; ++j) {
          *out++ = i == j ? (dL(i, i) - s * a.w / c.L(i, i)) * c.L(i, i) : dL(i, j);
        }
      }
    }
    // dJ/dA_k, then through A_k = P^-1 S_k to dJ/dS_k.
    const Mat dA = Q_.transpose() * (lik_ ? Mat(s * (c.Minv.transpose() * a.G)) : Mat(s * a.G));
    const Mat dB = -(dA + dA.transpose()) * c.B;
    for (int i = 0; i < D; ++i) {
      for (int j = 0; j < D; ++j) *out++ = dB(i, j);
    }
    for (int i = 1; i < D; ++i) {
      for (int j = 0; j < i; ++j) *out++ = dA(i, j) - dA(j, i);
    }
    if (lik_) {
      const Mat dM = s * (c.Minv.transpose() * a.uu);
      for (int i = 0; i < D; ++i) {
        for (int j = 0; j <= i; ++j) {
          *out++ = i == j ? (dM(i, i) - s * a.w / c.M(i, i)) * c.M(i, i) : dM(i, j);
        }
      }
    }
  }

  Eigen::VectorXd w_;  // (N) MSE weight of each point
  Mat Q_;              // P^-1
  int K_;
  double eps_;
  bool lik_;
  bool free_gating_;
  int block_;
  std::vector<Vec, Eigen::aligned_allocator<Vec>> x_, v_;
  std::vector<double> log_density_;  // (N x K) with a fixed gating
  std::vector<Comp, Eigen::aligned_allocator<Comp>> comp_;
  std::vector<Acc, Eigen::aligned_allocator<Acc>> acc_;
  std::vector<double> l_;
  std::vector<Vec, Eigen::aligned_allocator<Vec>> z_, y_;
};

template <int D>
std::unique_ptr<SedsObjectiveFunction::Kernel> Make(
    const Eigen::MatrixXd& X, const Eigen::MatrixXd& Xdot, const SedsLayout& layout, double eps,
    const SedsParameters& gating, const Eigen::MatrixXd& lyapunov, const Eigen::VectorXd& weights) {
  return std::make_unique<KernelD<D>>(X, Xdot, layout, eps, gating, lyapunov, weights);
}

}  // namespace

SedsObjectiveFunction::SedsObjectiveFunction(const Eigen::MatrixXd& X, const Eigen::MatrixXd& Xdot,
                                             const SedsLayout& layout, double eps,
                                             const SedsParameters& gating,
                                             const Eigen::MatrixXd& lyapunov,
                                             const Eigen::VectorXd& weights)
    : layout_(layout) {
  const int D = layout.dim;
  const int K = layout.num_components;
  KG_CHECK_ARG(D >= 1 && D <= 6, "dimension ", D, " outside [1, 6]");
  KG_CHECK_ARG(X.rows() == D && Xdot.rows() == D && Xdot.cols() == X.cols(), "X and Xdot must be ",
               D, " x N");
  KG_CHECK_ARG(X.cols() >= 1, "no data points");
  KG_CHECK_ARG(X.allFinite() && Xdot.allFinite(), "data must be finite");
  KG_CHECK_ARG(K >= 1, "num_components must be >= 1, got ", K);
  KG_CHECK_ARG(eps > 0, "eps must be > 0, got ", eps);
  KG_CHECK_ARG(layout.optimize_gating || (gating.means.rows() == D && gating.means.cols() == K &&
                                          static_cast<int>(gating.L.size()) == K),
               "a fixed gating needs K means and Cholesky factors");
  if (lyapunov.size() != 0) {
    KG_CHECK_ARG(lyapunov.rows() == D && lyapunov.cols() == D && lyapunov.allFinite(),
                 "lyapunov must be a finite ", D, " x ", D, " matrix");
    KG_CHECK_ARG(Eigen::LLT<Eigen::MatrixXd>(lyapunov).info() == Eigen::Success,
                 "lyapunov must be symmetric positive definite");
  }
  KG_CHECK_ARG(weights.size() == 0 || (weights.size() == X.cols() && weights.allFinite() &&
                                       (weights.array() >= 0).all()),
               "weights must be empty or N finite values >= 0");
  KG_CHECK_ARG(weights.size() == 0 || layout.objective == SedsObjective::kMse,
               "point weights are for the MSE objective");
  switch (D) {
    case 1:
      kernel_ = Make<1>(X, Xdot, layout, eps, gating, lyapunov, weights);
      break;
    case 2:
      kernel_ = Make<2>(X, Xdot, layout, eps, gating, lyapunov, weights);
      break;
    case 3:
      kernel_ = Make<3>(X, Xdot, layout, eps, gating, lyapunov, weights);
      break;
    case 4:
      kernel_ = Make<4>(X, Xdot, layout, eps, gating, lyapunov, weights);
      break;
    case 5:
      kernel_ = Make<5>(X, Xdot, layout, eps, gating, lyapunov, weights);
      break;
    default:
      kernel_ = Make<6>(X, Xdot, layout, eps, gating, lyapunov, weights);
      break;
  }
}

SedsObjectiveFunction::~SedsObjectiveFunction() = default;

double SedsObjectiveFunction::Evaluate(const double* theta, double* grad) {
  return kernel_->Evaluate(theta, grad);
}

}  // namespace kg
