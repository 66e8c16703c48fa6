// kgrasp bench kill: `kgrasp bundle build --force` over an existing bundle,
// killed at random moments and while it writes, and run under random
// file-size limits
// (bench/corruption/bundle_kill.h). Exits 1, writing no JSON, unless the
// bundle under the output name was intact after every trial.

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <memory>

#include "bench/corruption/bundle_kill.h"
#include "cli/command_registry.h"
#include "cli/progress_line.h"
#include "runtime/common/atomic_file.h"
#include "runtime/common/error.h"

namespace kg::cli {
namespace {

struct Options {
  BundleKillOptions bench;
  std::string json;
  std::string png;
};

int Run(Options opt) {
  for (const std::string& out : {opt.json, opt.png}) {
    if (!out.empty()) CheckOutputFolder(out);
  }
  std::error_code ec;
  if (opt.bench.kgrasp.empty())
    opt.bench.kgrasp = std::filesystem::read_symlink("/proc/self/exe", ec).parent_path() / "kgrasp";
  bool own_work = false;
  if (opt.bench.work.empty()) {
    char tmpl[] = "/tmp/kgrasp-bench-kill-XXXXXX";
    if (::mkdtemp(tmpl) == nullptr) throw InputError("/tmp: cannot create a work folder");
    opt.bench.work = tmpl;
    own_work = true;
  }
  ProgressLine progress;
  const BundleKillResult result = RunBundleKill(opt.bench, [&](int done, int total) {
    progress.Update("bench kill: " + std::to_string(done) + "/" + std::to_string(total));
  });
  progress.Finish();
  if (own_work) std::filesystem::remove_all(opt.bench.work, ec);
  for (const std::string& line : BundleKillReport(result)) std::printf("%s\n", line.c_str());
  if (!result.Clean()) return 1;
  if (!opt.json.empty()) {
    WriteFileAtomically(opt.json, BundleKillJson(result).dump(2) + "\n");
    std::printf("wrote %s\n", opt.json.c_str());
  }
  if (!opt.png.empty()) {
    WriteFileAtomically(opt.png, BundleKillFigurePng(result));
    std::printf("wrote %s\n", opt.png.c_str());
  }
  return 0;
}

const Registrar kReg(
    "bench kill",
    "Kill `kgrasp bundle build` at random moments and run it under file-size limits; check the "
    "bundle under the output name is never partial",
    [](CLI::App& app) -> RunFn {
      auto opt = std::make_shared<Options>();
      app.add_option("--object", opt->bench.object, "shipped object to build")
          ->capture_default_str();
      app.add_option("--demos", opt->bench.demos, "demonstrations folder of the build")
          ->capture_default_str();
      app.add_option("--kills", opt->bench.kills, "SIGKILL trials at a random moment")
          ->capture_default_str()
          ->check(CLI::NonNegativeNumber);
      app.add_option("--write-kills", opt->bench.write_kills,
                     "SIGKILL trials while the bundle is written")
          ->capture_default_str()
          ->check(CLI::NonNegativeNumber);
      app.add_option("--limits", opt->bench.limits, "file-size limit trials")
          ->capture_default_str()
          ->check(CLI::NonNegativeNumber);
      app.add_option("--seed", opt->bench.seed, "seed of kill moments and limits")
          ->capture_default_str();
      app.add_option("--work", opt->bench.work,
                     "new or empty folder for the bundle (default: a temporary one, removed)");
      app.add_option("--json", opt->json, "write figures as JSON here (only when clean)");
      app.add_option("--png", opt->png, "write the picture here (only when clean)");
      return [opt] { return Run(*opt); };
    });

}  // namespace
}  // namespace kg::cli
