// kgrasp ds rollout MODEL --from x,y,z: integrate a learned SEDS model from a
// start point (model frame) until it reaches its attractor or a time limit;
// prints the trajectory and writes a three-projection PNG with streamlines.

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>

#include "cli/command_registry.h"
#include "learn/seds/ds_projection_plot.h"
#include "runtime/bundle/bundle_reader.h"
#include "runtime/bundle/bundle_sections.h"
#include "runtime/common/atomic_file.h"
#include "runtime/common/error.h"
#include "runtime/dynamics/ds_rollout.h"
#include "runtime/dynamics/seds_ds.h"

namespace kg::cli {
namespace {

struct Options {
  std::string model;
  std::string from;
  std::string png;
  std::string units = "m";
  RolloutOptions rollout;
  int print_every = 50;
};

int Run(const Options& opt) {
  std::string error;
  if (!opt.rollout.IsValid(&error)) throw ArgumentError(error);
  const BundleReader bundle(opt.model);
  if (!bundle.HasSection(kSedsSection)) {
    throw InputError(opt.model + ": no /seds section (CDS models: kgrasp cds rollout)");
  }
  auto ds = std::make_shared<SedsDs>(ReadSedsModel(bundle.Section(kSedsSection)));
  std::vector<double> v;
  std::stringstream ss(opt.from);
  for (std::string cell; std::getline(ss, cell, ',');) {
    char* end = nullptr;
    const double x = std::strtod(cell.c_str(), &end);
    if (cell.empty() || *end != '\0' || !std::isfinite(x)) {
      throw ArgumentError("--from: '" + opt.from + "' is not a comma-separated list of numbers");
    }
    v.push_back(x);
  }
  if (static_cast<int>(v.size()) != ds->dim()) {
    throw ArgumentError("--from has " + std::to_string(v.size()) + " values, the model has " +
                        std::to_string(ds->dim()) + " dimensions");
  }
  const Eigen::VectorXd x0 = Eigen::Map<const Eigen::VectorXd>(v.data(), ds->dim());
  const Rollout r = RolloutDs(*ds, x0, opt.rollout);
  for (int i = 0; i < r.positions.cols(); ++i) {
    if (i % opt.print_every != 0 && i + 1 != r.positions.cols()) continue;
    std::printf("t %8.3f s  x", i * opt.rollout.dt * opt.rollout.record_every);
    for (int k = 0; k < ds->dim(); ++k) std::printf(" %10.5f", r.positions(k, i));
    std::printf("  |x - x*| %.5f\n", (r.positions.col(i) - ds->model().target).norm());
  }
  std::printf("%s after %.3f s (%d steps of %.4f s): final distance %.3g\n",
              r.converged ? "converged" : "NOT converged", r.duration, r.steps, opt.rollout.dt,
              r.final_distance);
  if (ds->dim() >= 2) {
    const std::string png =
        opt.png.empty()
            ? std::filesystem::path(opt.model).replace_extension(".rollout.png").string()
            : opt.png;
    ProjectionPlotOptions po;
    po.units = opt.units;
    po.stream_time = std::max(r.duration, 10 * opt.rollout.dt);
    po.title = "SEDS rollout from " + opt.from;
    const Eigen::MatrixXd shifted = r.positions.colwise() - ds->model().target;
    auto field = [ds](const Eigen::VectorXd& x) {
      return ds->Velocity(Eigen::VectorXd(x + ds->model().target));
    };
    WriteFileAtomically(png, ProjectionFigure(field, {}, {shifted}, po).EncodePng());
    std::cout << "wrote " << png << "\n";
  }
  return r.converged ? 0 : 1;
}

const Registrar kReg(
    "ds rollout", "Run a learned SEDS model from a start point (exit 1 if it does not converge)",
    [](CLI::App& app) -> RunFn {
      auto opt = std::make_shared<Options>();
      RolloutOptions& r = opt->rollout;
      app.add_option("model", opt->model, "bundle with a /seds section")->required();
      app.add_option("--from", opt->from, "start x,y[,z...] in the model frame")->required();
      app.add_option("--png", opt->png, "picture (default: MODEL.rollout.png)");
      app.add_option("--units", opt->units, "axis unit label")->capture_default_str();
      app.add_option("--dt", r.dt, "Euler step, s")->capture_default_str();
      app.add_option("--max-time", r.max_time, "time limit, s")->capture_default_str();
      app.add_option("--tolerance", r.tolerance, "convergence radius, model units")
          ->capture_default_str();
      app.add_option("--print-every", opt->print_every, "print every n-th step")
          ->capture_default_str();
      return [opt] { return Run(*opt); };
    });

}  // namespace
}  // namespace kg::cli
