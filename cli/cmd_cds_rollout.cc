// kgrasp cds rollout: run a CDS model from a start point (grasp frame), with
// an optional push, print the trajectory summary and plot it.

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>

#include "cli/command_registry.h"
#include "learn/cds/cds_plot.h"
#include "runtime/bundle/bundle_reader.h"
#include "runtime/bundle/bundle_sections.h"
#include "runtime/common/atomic_file.h"
#include "runtime/common/error.h"
#include "runtime/dynamics/cds_controller.h"

namespace kg::cli {
namespace {

struct Options {
  std::string model;
  std::string from;
  std::string perturb;
  std::string png;
  double dt = 0.001;
  int print_every = 100;
};

std::vector<double> ParseList(const std::string& text, const std::string& flag, size_t n) {
  std::vector<double> v;
  std::stringstream ss(text);
  for (std::string cell; std::getline(ss, cell, ',');) {
    char* end = nullptr;
    const double x = std::strtod(cell.c_str(), &end);
    if (cell.empty() || *end != '\0' || !std::isfinite(x)) break;
    v.push_back(x);
  }
  if (v.size() != n) {
    throw ArgumentError(flag + ": expected " + std::to_string(n) +
                        " comma-separated numbers, got '" + text + "'");
  }
  return v;
}

int Run(const Options& opt) {
  const BundleReader bundle(opt.model);
  if (!bundle.HasSection(kCdsSection)) throw InputError(opt.model + ": no /cds section");
  CdsControllerOptions co;
  co.dt = opt.dt;
  const CdsController controller(ReadCdsModel(bundle.Section(kCdsSection)), co);
  const std::vector<double> f = ParseList(opt.from, "--from", 3);
  CdsRolloutOptions ro;
  ro.record_every = 1;
  if (!opt.perturb.empty()) {
    const std::vector<double> p = ParseList(opt.perturb, "--perturb", 4);
    ro.pushes = {{p[0], Eigen::Vector3d(p[1], p[2], p[3])}};
  }
  const CdsRollout r =
      RolloutCds(controller, Eigen::Vector3d(f[0], f[1], f[2]), Eigen::Quaterniond::Identity(), ro);
  std::printf("%8s %10s %10s %10s %9s\n", "t_s", "x_m", "y_m", "z_m", "dist_m");
  for (int i = 0; i < r.positions.cols(); ++i) {
    if (i % opt.print_every != 0 && i + 1 != r.positions.cols()) continue;
    std::printf("%8.3f %10.5f %10.5f %10.5f %9.5f\n", r.times(i), r.positions(0, i),
                r.positions(1, i), r.positions(2, i), r.positions.col(i).norm());
  }
  std::printf(
      "%s after %.3f s (%d steps of %.4f s): final distance %.2e m, max angle to the "
      "approach axis over the last 5 cm %.2f deg\n",
      r.converged ? "converged" : "NOT converged", r.duration, r.steps, opt.dt, r.final_distance,
      r.max_approach_angle_deg);
  const std::string png =
      opt.png.empty() ? std::filesystem::path(opt.model).replace_extension(".rollout.png").string()
                      : opt.png;
  const viz::Figure figure = CdsReachFigure(
      {}, {r.positions},
      "CDS rollout from " + opt.from + (opt.perturb.empty() ? "" : ", push " + opt.perturb));
  WriteFileAtomically(png, figure.EncodePng());
  std::cout << "wrote " << png << "\n";
  return r.converged ? 0 : 1;
}

const Registrar kReg(
    "cds rollout", "Run a CDS model from a start point (grasp frame), optionally pushed",
    [](CLI::App& app) -> RunFn {
      auto opt = std::make_shared<Options>();
      app.add_option("model", opt->model, "bundle with a /cds section")->required();
      app.add_option("--from", opt->from, "start x,y,z (m, grasp frame)")->required();
      app.add_option("--perturb", opt->perturb, "push t,dx,dy,dz (s, m): added to the position");
      app.add_option("--png", opt->png, "picture (default: MODEL.rollout.png)");
      app.add_option("--dt", opt->dt, "control period (s)")->capture_default_str();
      app.add_option("--print-every", opt->print_every, "print every n-th step")
          ->capture_default_str();
      return [opt] { return Run(*opt); };
    });

}  // namespace
}  // namespace kg::cli
