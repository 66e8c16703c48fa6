#include "runtime/dynamics/seds_model.h"

#include <Eigen/Eigenvalues>
#include <cmath>

#include "runtime/common/error.h"

namespace kg {

double MaxEigenvalueOfSymmetricPart(const Eigen::MatrixXd& A) {
  KG_CHECK_ARG(A.rows() == A.cols() && A.rows() > 0, "A must be square, got ", A.rows(), " x ",
               A.cols());
  const Eigen::MatrixXd S = A + A.transpose();
  return Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(S, Eigen::EigenvaluesOnly)
      .eigenvalues()
      .maxCoeff();
}

double MaxLyapunovEigenvalue(const Eigen::MatrixXd& A, const Eigen::MatrixXd& P) {
  KG_CHECK_ARG(A.rows() == A.cols() && A.rows() > 0, "A must be square, got ", A.rows(), " x ",
               A.cols());
  KG_CHECK_ARG(P.rows() == A.rows() && P.cols() == A.rows(), "P must be ", A.rows(), " x ",
               A.rows(), ", got ", P.rows(), " x ", P.cols());
  const Eigen::MatrixXd S = A.transpose() * P + P * A;
  return Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(0.5 * (S + S.transpose()),
                                                        Eigen::EigenvaluesOnly)
      .eigenvalues()
      .maxCoeff();
}

Eigen::MatrixXd SedsModel::LyapunovMatrix() const {
  return lyapunov.size() == 0 ? Eigen::MatrixXd::Identity(dim(), dim()) : lyapunov;
}

bool IsValid(const SedsModel& m, std::string* error) {
  auto fail = [&](const std::string& why) {
    if (error) *error = why;
    return false;
  };
  std::string why;
  if (!IsValid(m.gating, &why)) return fail("gating mixture: " + why);
  const int D = m.dim();
  const int K = m.num_components();
  if (static_cast<int>(m.A.size()) != K) {
    return fail(internal::Concat(m.A.size(), " A matrices, expected K = ", K));
  }
  for (int k = 0; k < K; ++k) {
    if (m.A[k].rows() != D || m.A[k].cols() != D || !m.A[k].allFinite()) {
      return fail(internal::Concat("A_", k, " must be a finite ", D, " x ", D, " matrix"));
    }
  }
  if (m.target.size() != D || !m.target.allFinite()) {
    return fail(internal::Concat("target must be a finite vector of size ", D));
  }
  if (!(m.margin > 0) || !std::isfinite(m.margin)) {
    return fail(internal::Concat("margin must be > 0, got ", m.margin));
  }
  if (m.data_min.size() != D || m.data_max.size() != D || !m.data_min.allFinite() ||
      !m.data_max.allFinite() || (m.data_max - m.data_min).minCoeff() < 0) {
    return fail("data_min/data_max must be finite vectors of size D with data_min <= data_max");
  }
  if (m.demo_starts.rows() != D || !m.demo_starts.allFinite()) {
    return fail(internal::Concat("demo_starts must be finite with ", D, " rows"));
  }
  if (m.kind != "seds" && m.kind != "lpvds") {
    return fail("kind must be \"seds\" or \"lpvds\", got \"" + m.kind + "\"");
  }
  if (m.lyapunov.size() != 0) {
    const Eigen::MatrixXd& P = m.lyapunov;
    if (P.rows() != D || P.cols() != D || !P.allFinite()) {
      return fail(internal::Concat("P must be a finite ", D, " x ", D, " matrix"));
    }
    if ((P - P.transpose()).cwiseAbs().maxCoeff() > 1e-12 * P.cwiseAbs().maxCoeff()) {
      return fail("P must be symmetric");
    }
    const double lmin = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(P, Eigen::EigenvaluesOnly)
                            .eigenvalues()
                            .minCoeff();
    if (!(lmin > 0))
      return fail(internal::Concat("P must be positive definite, eigenvalue ", lmin));
    if (m.kind == "seds" && !P.isIdentity(0)) return fail("a SEDS model has P = I");
  }
  return true;
}

bool PassesEigenvalueCheck(const SedsModel& m, std::string* error) {
  const Eigen::MatrixXd P = m.LyapunovMatrix();
  for (int k = 0; k < m.num_components(); ++k) {
    const double lambda = MaxLyapunovEigenvalue(m.A[k], P);
    if (!(lambda < -m.margin)) {
      if (error) {
        *error = internal::Concat("component ", k, ": largest eigenvalue of A^T P + P A is ",
                                  lambda, ", not below -margin = ", -m.margin);
      }
      return false;
    }
  }
  return true;
}

void WriteSedsModel(h5::Group& group, const SedsModel& m) {
  std::string error;
  KG_CHECK_ARG(IsValid(m, &error), "invalid SEDS model: ", error);
  KG_CHECK_ARG(PassesEigenvalueCheck(m, &error), "SEDS model is not certified stable: ", error);
  const int D = m.dim();
  const int K = m.num_components();
  group.SetAttr("kind", m.kind);
  if (m.kind == "lpvds") group.SetAttr("lpvds_version", static_cast<std::int64_t>(kLpvDsVersion));
  group.SetAttr("dim", static_cast<std::int64_t>(D));
  group.SetAttr("num_components", static_cast<std::int64_t>(K));
  group.SetAttr("margin", m.margin);
  group.SetAttr("objective", m.objective);
  group.SetAttr("verified", static_cast<std::int64_t>(m.verified ? 1 : 0));
  WriteGaussianMixture(group, m.gating);
  Eigen::MatrixXd A(K * D, D);
  for (int k = 0; k < K; ++k) A.middleRows(k * D, D) = m.A[k];
  group.WriteMatrix<double>("A", A);
  auto vec = [](const Eigen::VectorXd& v) {
    return std::vector<double>(v.data(), v.data() + v.size());
  };
  group.WriteVector<double>("target", vec(m.target));
  group.WriteVector<double>("data_min", vec(m.data_min));
  group.WriteVector<double>("data_max", vec(m.data_max));
  group.WriteMatrix<double>("demo_starts", m.demo_starts.transpose());
  if (m.kind == "lpvds") group.WriteMatrix<double>("P", m.LyapunovMatrix());
}

SedsModel ReadSedsModel(const h5::Group& group, bool require_certified) {
  const std::string kind = group.HasAttr("kind") ? group.GetString("kind") : "";
  if (kind != "seds" && kind != "lpvds") {
    throw InputError(group.Where() +
                     ": not a SEDS or LPV-DS model group (attribute kind is neither \"seds\" "
                     "nor \"lpvds\")");
  }
  if (kind == "lpvds" &&
      (!group.HasAttr("lpvds_version") || group.GetInt("lpvds_version") != kLpvDsVersion)) {
    throw InputError(group.Where() + ": LPV-DS group of an unknown layout (@lpvds_version " +
                     (group.HasAttr("lpvds_version") ? std::to_string(group.GetInt("lpvds_version"))
                                                     : std::string("missing")) +
                     ", this reader knows " + std::to_string(kLpvDsVersion) + ")");
  }
  SedsModel m;
  m.kind = kind;
  m.gating = ReadGaussianMixture(group);
  const int D = m.dim();
  const int K = m.num_components();
  if (group.GetInt("dim") != D || group.GetInt("num_components") != K) {
    throw InputError(group.Where() + ": attributes dim/num_components disagree with the datasets");
  }
  m.margin = group.GetDouble("margin");
  m.objective = group.GetString("objective");
  m.verified = !group.HasAttr("verified") || group.GetInt("verified") != 0;
  const Eigen::MatrixXd A = group.ReadMatrix<double>("A", static_cast<std::int64_t>(K) * D, D);
  for (int k = 0; k < K; ++k) m.A.push_back(A.middleRows(k * D, D));
  auto vec = [&](const std::string& name) {
    const std::vector<double> v = group.ReadVector<double>(name, D);
    return Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(v.data(), D));
  };
  m.target = vec("target");
  m.data_min = vec("data_min");
  m.data_max = vec("data_max");
  m.demo_starts = group.ReadMatrix<double>("demo_starts", -1, D).transpose();
  if (kind == "lpvds") m.lyapunov = group.ReadMatrix<double>("P", D, D);
  std::string error;
  if (!IsValid(m, &error)) throw InputError(group.Where() + ": " + error);
  if (require_certified && !PassesEigenvalueCheck(m, &error)) {
    throw InputError(group.Where() + ": refusing a model that fails the stability check: " + error);
  }
  if (require_certified && !m.verified) {
    throw InputError(group.Where() +
                     ": refusing a model written unverified (learned with --allow-unverified); "
                     "'kgrasp learn verify' shows which check fails");
  }
  return m;
}

}  // namespace kg
