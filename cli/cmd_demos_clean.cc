// kgrasp demos clean F.csv -o G.csv: repair the glitches of raw recordings,
// smooth, derive missing velocities, trim the resting samples and optionally
// resample; every change reported per demo. The learners apply the same
// step (with the same defaults) unless told --no-clean.

#include <iostream>
#include <memory>

#include "cli/command_registry.h"
#include "learn/demos_io/demo_clean.h"
#include "learn/demos_io/demo_csv.h"
#include "runtime/common/error.h"

namespace kg::cli {
namespace {

struct Options {
  std::string in;
  std::string out;
  std::string resample = "none";
  bool no_glitches = false;
  bool no_trim = false;
  DemoCleanOptions clean;
};

int Run(Options opt) {
  opt.clean.resample = ParseResampleMode(opt.resample);
  opt.clean.repair_glitches = !opt.no_glitches;
  opt.clean.trim_rest = !opt.no_trim;
  std::string error;
  if (!opt.clean.IsValid(&error)) throw ArgumentError(error);
  DemoCsvOptions csv;
  csv.target_frame = TargetFrame::kNone;
  const DemoSet set = ReadDemoCsv(opt.in, csv);
  DemoCleanReport report;
  const DemoSet clean = CleanDemos(set, opt.clean, &report);
  std::cout << opt.in << (set.velocities_from_file ? "" : " (no velocity columns)") << ":\n"
            << report.Text();
  WriteDemoCsv(opt.out, clean);
  std::cout << "wrote " << opt.out << " (" << clean.num_samples() << " samples)\n";
  return 0;
}

const Registrar kReg(
    "demos clean",
    "Repair glitches, smooth, derive velocities, trim resting samples and resample demos",
    [](CLI::App& app) -> RunFn {
      auto opt = std::make_shared<Options>();
      DemoCleanOptions& c = opt->clean;
      app.add_option("demos", opt->in, "demonstration CSV demo,t,x,y[,z][,vx,vy[,vz]]")->required();
      app.add_option("-o,--out", opt->out, "cleaned CSV to write")->required();
      app.add_option("--glitch-factor", c.glitch_factor,
                     "a step is a glitch when longer than this x the expected step")
          ->capture_default_str();
      app.add_option("--glitch-floor", c.glitch_floor, "... plus this x the demo's path")
          ->capture_default_str();
      app.add_flag("--no-glitches", opt->no_glitches, "do not repair glitches");
      app.add_option("--smooth", c.smooth_half_window,
                     "Savitzky-Golay half window in samples (0: none)")
          ->capture_default_str();
      app.add_flag("--no-trim", opt->no_trim, "keep the resting samples at the start and end");
      app.add_option("--rest-fraction", c.rest_fraction,
                     "resting: within this x the path of the end point")
          ->capture_default_str();
      app.add_option("--resample", opt->resample, "none, time or arc")->capture_default_str();
      app.add_option("--resample-step", c.resample_step, "s (time) or position units (arc)");
      return [opt] { return Run(*opt); };
    });

}  // namespace
}  // namespace kg::cli
