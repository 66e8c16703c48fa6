#include "runtime/dynamics/cds_model.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "runtime/common/error.h"

namespace kg {
namespace {

bool Fail(std::string* error, const std::string& what) {
  if (error) *error = what;
  return false;
}

}  // namespace

bool IsValid(const CdsModel& m, std::string* error) {
  std::string why;
  if (!IsValid(m.master, &why)) return Fail(error, "master: " + why);
  if (!IsValid(m.slave, &why)) return Fail(error, "slave: " + why);
  if (!IsValid(m.inference, &why)) return Fail(error, "inference: " + why);
  if (m.master.dim() != 2) return Fail(error, "master must be 2-D (xi_T)");
  if (m.slave.dim() != 1) return Fail(error, "slave must be 1-D (xi_A)");
  if (m.inference.dim() != 2) return Fail(error, "inference must be 2-D (|xi_T|, xi_A)");
  if (m.master.target.norm() != 0 || m.slave.target.norm() != 0) {
    return Fail(error, "master and slave targets must be the origin (the grasp point)");
  }
  if (!(m.alpha > 0) || !(m.beta > 0) || !std::isfinite(m.alpha) || !std::isfinite(m.beta)) {
    return Fail(error, "alpha and beta must be finite and > 0");
  }
  return true;
}

double ConditionalApproach(const GaussianMixture& g, double psi) {
  const int K = g.num_components();
  double max_log = -INFINITY;
  std::vector<double> log_w(K), value(K);
  for (int k = 0; k < K; ++k) {
    const double srr = g.covariances[k](0, 0);
    const double d = psi - g.means(0, k);
    log_w[k] = std::log(g.priors(k)) - 0.5 * std::log(srr) - 0.5 * d * d / srr;
    value[k] = g.means(1, k) + g.covariances[k](1, 0) / srr * d;
    max_log = std::max(max_log, log_w[k]);
  }
  double sum = 0, acc = 0;
  for (int k = 0; k < K; ++k) {
    const double w = std::exp(log_w[k] - max_log);
    sum += w;
    acc += w * value[k];
  }
  return acc / sum;
}

void WriteCdsModel(h5::Group& group, const CdsModel& m) {
  std::string error;
  if (!IsValid(m, &error)) throw ArgumentError("WriteCdsModel: " + error);
  group.SetAttr("kind", "cds");
  group.SetAttr("psi", "norm");
  group.SetAttr("alpha", m.alpha);
  group.SetAttr("beta", m.beta);
  group.SetAttr("verified", static_cast<std::int64_t>(m.verified ? 1 : 0));
  h5::Group master = group.CreateGroup("master");
  WriteSedsModel(master, m.master);
  h5::Group slave = group.CreateGroup("slave");
  WriteSedsModel(slave, m.slave);
  h5::Group inference = group.CreateGroup("inference");
  WriteGaussianMixture(inference, m.inference);
}

CdsModel ReadCdsModel(const h5::Group& group, bool require_certified) {
  if (!group.HasAttr("kind") || group.GetString("kind") != "cds") {
    throw InputError(group.Where() + ": not a CDS model group (attribute kind != \"cds\")");
  }
  if (!group.HasAttr("psi") || group.GetString("psi") != "norm") {
    throw InputError(group.Where() + ": unsupported Psi (attribute psi must be \"norm\")");
  }
  for (const char* name : {"master", "slave", "inference"}) {
    if (!group.Has(name) || !group.IsGroup(name)) {
      throw InputError(group.Where() + ": missing group '" + name + "'");
    }
  }
  CdsModel m;
  m.alpha = group.GetDouble("alpha");
  m.beta = group.GetDouble("beta");
  m.verified = !group.HasAttr("verified") || group.GetInt("verified") != 0;
  if (require_certified && !m.verified) {
    throw InputError(group.Where() +
                     ": refusing a CDS model written unverified (learned with "
                     "--allow-unverified); 'kgrasp learn verify' shows which check fails");
  }
  m.master = ReadSedsModel(group.OpenGroup("master"), require_certified);
  m.slave = ReadSedsModel(group.OpenGroup("slave"), require_certified);
  m.inference = ReadGaussianMixture(group.OpenGroup("inference"));
  std::string error;
  if (!IsValid(m, &error)) throw InputError(group.Where() + ": " + error);
  return m;
}

}  // namespace kg
