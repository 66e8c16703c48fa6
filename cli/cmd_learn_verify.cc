// kgrasp learn verify MODEL: the stability verification of every learned
// dynamical system in a bundle (/seds; or /cds: its master, its slave and the
// coupled system's rollouts from the demo starts and a box around them);
// prints a report and exits 1 if any check fails.

#include <iostream>
#include <memory>

#include "cli/command_registry.h"
#include "runtime/bundle/bundle_reader.h"
#include "runtime/bundle/bundle_sections.h"
#include "runtime/common/error.h"
#include "runtime/dynamics/stability_verification.h"

namespace kg::cli {
namespace {

struct Options {
  std::string model;
  VerificationOptions verification;
};

int Run(const Options& opt) {
  std::string error;
  if (!opt.verification.IsValid(&error)) throw ArgumentError(error);
  const BundleReader reader(opt.model);
  if (!reader.HasSection(kSedsSection) && !reader.HasSection(kCdsSection)) {
    throw InputError(opt.model + ": no learned dynamics (neither a /seds nor a /cds section)");
  }
  bool all = true;
  if (reader.HasSection(kSedsSection)) {
    const SedsModel model =
        ReadSedsModel(reader.Section(kSedsSection), /*require_certified=*/false);
    std::cerr << "verifying /seds ...\n";
    const VerificationReport report = VerifyStability(model, opt.verification);
    std::cout << opt.model << ":/seds  (D = " << model.dim() << ", K = " << model.num_components()
              << ", objective " << model.objective << (model.verified ? "" : ", marked UNVERIFIED")
              << ")\n"
              << report.Text() << "\n";
    all = all && report.passed();
  }
  if (reader.HasSection(kCdsSection)) {
    const CdsModel model = ReadCdsModel(reader.Section(kCdsSection), /*require_certified=*/false);
    std::cerr << "verifying /cds (master, slave, coupled) ...\n";
    const CdsVerificationReport report = VerifyCds(model, opt.verification);
    std::cout << opt.model << ":/cds  (master K = " << model.master.num_components()
              << ", slave K = " << model.slave.num_components()
              << (model.verified ? "" : ", marked UNVERIFIED") << ")\n"
              << report.Text() << "\n";
    all = all && report.passed();
  }
  std::cout << (all ? "all models verified" : "VERIFICATION FAILED") << "\n";
  return all ? 0 : 1;
}

const Registrar kReg(
    "learn verify",
    "Verify the stability of a bundle's learned dynamics: eigenvalues, f(x*) = 0, Lyapunov "
    "derivative on a grid, rollouts",
    [](CLI::App& app) -> RunFn {
      auto opt = std::make_shared<Options>();
      VerificationOptions& v = opt->verification;
      app.add_option("model", opt->model, "model bundle (.h5)")->required();
      app.add_option("--grid", v.grid_points, "dense-grid points of check (c)")
          ->capture_default_str();
      app.add_option("--random", v.random_points, "random points of check (c)")
          ->capture_default_str();
      app.add_option("--range-factor", v.range_factor, "check (c) out to this x the data range")
          ->capture_default_str();
      app.add_option("--starts", v.random_starts, "random rollout starts of check (d)")
          ->capture_default_str();
      app.add_option("--max-time", v.max_time,
                     "rollout time limit (SEDS rollouts and coupled CDS rollouts), s")
          ->capture_default_str();
      app.add_option("--tolerance", v.tolerance,
                     "convergence radius in model units (default 1e-3 x the data range)");
      app.add_option("--seed", v.seed, "seed of the random points and starts")
          ->capture_default_str();
      return [opt] { return Run(*opt); };
    });

}  // namespace
}  // namespace kg::cli
