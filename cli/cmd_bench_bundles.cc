// kgrasp bench bundles: corrupted copies of model bundles (one byte changed,
// the file cut short) loaded by the runtime, each in a child process
// (bench/corruption/bundle_corruption.h). Exits 1, writing no JSON, unless
// every copy was refused cleanly.

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "bench/corruption/bundle_corruption.h"
#include "cli/command_registry.h"
#include "cli/progress_line.h"
#include "runtime/common/atomic_file.h"
#include "runtime/common/error.h"

namespace kg::cli {
namespace {

struct Options {
  BundleCorruptionOptions bench;
  std::vector<std::string> inputs = {"out/bundles"};
  std::string json;
};

std::vector<std::filesystem::path> BundleFiles(const std::vector<std::string>& inputs) {
  std::vector<std::filesystem::path> files;
  for (const std::string& in : inputs) {
    if (!std::filesystem::is_directory(in)) {
      files.emplace_back(in);
      continue;
    }
    std::vector<std::filesystem::path> found;
    for (const auto& e : std::filesystem::directory_iterator(in)) {
      if (e.path().extension() == ".h5") found.push_back(e.path());
    }
    if (found.empty()) throw InputError(in + ": no *.h5 bundles in this folder");
    std::sort(found.begin(), found.end());
    files.insert(files.end(), found.begin(), found.end());
  }
  return files;
}

int Run(Options opt) {
  opt.bench.bundles = BundleFiles(opt.inputs);
  ProgressLine progress;
  const BundleCorruptionResult result = RunBundleCorruption(opt.bench, [&](int done, int total) {
    if (done % 50 == 0 || done == total)
      progress.Update("bench bundles: " + std::to_string(done) + "/" + std::to_string(total));
  });
  progress.Finish();
  for (const std::string& line : BundleCorruptionReport(result)) std::printf("%s\n", line.c_str());
  if (!result.Clean()) return 1;
  if (!opt.json.empty()) {
    WriteFileAtomically(opt.json, BundleCorruptionJson(result).dump(2) + "\n");
    std::printf("wrote %s\n", opt.json.c_str());
  }
  return 0;
}

const Registrar kReg(
    "bench bundles",
    "Corrupt model bundles (a byte changed, the file cut short) and check the runtime refuses "
    "every copy",
    [](CLI::App& app) -> RunFn {
      auto opt = std::make_shared<Options>();
      app.add_option("bundles", opt->inputs, "bundle files or folders of *.h5")
          ->capture_default_str();
      app.add_option("--flips", opt->bench.flips, "one-byte changes per bundle")
          ->capture_default_str()
          ->check(CLI::NonNegativeNumber);
      app.add_option("--truncations", opt->bench.truncations, "cuts per bundle")
          ->capture_default_str()
          ->check(CLI::NonNegativeNumber);
      app.add_option("--seed", opt->bench.seed, "seed of offsets, values and lengths")
          ->capture_default_str();
      app.add_option("--timeout", opt->bench.timeout_s, "seconds before a load counts as hung")
          ->capture_default_str()
          ->check(CLI::PositiveNumber);
      app.add_option("--json", opt->json, "write figures as JSON here (only when clean)");
      return [opt] { return Run(*opt); };
    });

}  // namespace
}  // namespace kg::cli
