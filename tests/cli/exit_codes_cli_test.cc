// The exit codes of the README, for every command `kgrasp --help` lists
// (walked down its groups): --help exits 0, an unknown option 2, a missing
// input file or an unwritable output 1 with a message naming the file, and a
// flag value the command does not accept 2.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "tests/testing/cli_run.h"
#include "tests/testing/test_paths.h"

namespace kg {
namespace {

namespace fs = std::filesystem;
using testing::CliResult;
using testing::RunCli;

// The subcommand names of CLI11's help text, after its "Subcommands:" line.
std::vector<std::string> Subcommands(const std::string& help) {
  std::vector<std::string> names;
  std::istringstream in(help);
  bool listing = false;
  for (std::string line; std::getline(in, line);) {
    if (line == "Subcommands:") {
      listing = true;
    } else if (listing && line.size() > 2 && line[0] == ' ' && line[2] != ' ') {
      names.push_back(line.substr(2, line.find(' ', 2) - 2));
    }
  }
  return names;
}

// Every leaf command, as "group sub" or "name".
std::set<std::string> AllCommands(const fs::path& dir) {
  std::set<std::string> leaves;
  std::vector<std::string> pending{""};
  while (!pending.empty()) {
    const std::string path = pending.back();
    pending.pop_back();
    const CliResult help = RunCli(path + " --help", dir);
    EXPECT_EQ(help.exit_code, 0) << "kgrasp " << path << " --help";
    const std::vector<std::string> subs = Subcommands(help.out);
    if (subs.empty()) {
      leaves.insert(path);
    } else {
      for (const std::string& s : subs) pending.push_back(path.empty() ? s : path + " " + s);
    }
  }
  return leaves;
}

// For each command, arguments that give it a missing input file or an output
// in a folder that does not exist (the path its message must name), chosen
// so that the command fails before any long work.
struct InputCase {
  std::string args;
  std::string named;
};

std::map<std::string, InputCase> InputCases(const fs::path& dir) {
  const std::string none = (dir / "none").string();
  const std::string csv = none + "/d.csv", h5 = none + "/m.h5", json = none + "/j.json";
  const std::string obj = none + "/m.obj";
  const std::string file = (dir / "a_file").string();
  std::ofstream(file) << "not a folder\n";
  return {
      {"bench bundles", {"bench bundles " + h5, h5}},
      {"bench cds", {"bench cds --demos " + csv, csv}},
      {"bench graspdb", {"bench graspdb --json " + json, json}},
      {"bench kill", {"bench kill --json " + json, json}},
      {"bench lasa", {"bench lasa --data " + none, none}},
      {"bench openset", {"bench openset --json " + json, json}},
      {"bench ppf", {"bench ppf --json " + json, json}},
      {"bench sim", {"bench sim --json " + json, json}},
      {"bundle build", {"bundle build --mesh " + obj + " -o " + (dir / "b.h5").string(), obj}},
      {"bundle inspect", {"bundle inspect " + h5, h5}},
      {"cds rollout", {"cds rollout " + h5 + " --from 0,0,0", h5}},
      {"demos clean", {"demos clean " + csv + " -o " + (dir / "c.csv").string(), csv}},
      {"demos reach", {"demos reach -o " + csv, csv}},
      {"detect", {"detect --bundles " + none + " --cloud " + none + "/c.pcd", none}},
      {"ds evaluate", {"ds evaluate " + h5 + " --demos " + csv, h5}},
      {"ds rollout", {"ds rollout " + h5 + " --from 0,0,0", h5}},
      {"experiment", {"experiment --objects mug --trials 1 --bundles " + none, none}},
      {"graspdb build", {"graspdb build --mesh " + obj + " -o " + (dir / "g.h5").string(), obj}},
      {"learn cds", {"learn cds --demos " + csv + " -o " + (dir / "c.h5").string(), csv}},
      {"learn seds", {"learn seds --demos " + csv + " -o " + (dir / "s.h5").string(), csv}},
      {"learn verify", {"learn verify " + h5, h5}},
      {"mesh info", {"mesh info " + obj, obj}},
      {"models", {"models --objects mug -o " + file + "/sub", file + "/sub"}},
      {"run", {"run --random --bundles " + none, none}},
      {"sim grasp", {"sim grasp --scene " + none + "/s.json --object mug --all", none + "/s.json"}},
      {"sim scene", {"sim scene --scene " + none + "/s.json", none + "/s.json"}},
      {"view", {"view " + h5 + " -o " + (dir / "v.html").string(), h5}},
  };
}

class ExitCodesCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new fs::path(testing::FreshTempDir("exit_codes"));
    commands_ = new std::set<std::string>(AllCommands(*dir_));
  }
  static fs::path* dir_;
  static std::set<std::string>* commands_;
};
fs::path* ExitCodesCli::dir_ = nullptr;
std::set<std::string>* ExitCodesCli::commands_ = nullptr;

TEST_F(ExitCodesCli, EveryCommandHasAnInputErrorCase) {
  ASSERT_GE(commands_->size(), 20u);
  const auto cases = InputCases(*dir_);
  for (const std::string& c : *commands_) EXPECT_TRUE(cases.count(c)) << "no case for " << c;
  for (const auto& [c, unused] : cases) EXPECT_TRUE(commands_->count(c)) << c << " is gone";
}

// An unknown option on an otherwise complete command line.
TEST_F(ExitCodesCli, AnUnknownOptionIsAUsageError) {
  for (const auto& [c, input] : InputCases(*dir_)) {
    const CliResult r = RunCli(input.args + " --no-such-option", *dir_);
    EXPECT_EQ(r.exit_code, 2) << c << ": " << r.err;
    EXPECT_NE(r.err.find("--no-such-option"), std::string::npos) << c << ": " << r.err;
  }
}

TEST_F(ExitCodesCli, AMissingInputOrOutputFolderIsAnErrorNamingTheFile) {
  for (const auto& [c, input] : InputCases(*dir_)) {
    const CliResult r = RunCli(input.args, *dir_);
    EXPECT_EQ(r.exit_code, 1) << "kgrasp " << input.args << ": " << r.err;
    EXPECT_NE(r.err.find(input.named), std::string::npos)
        << "kgrasp " << input.args << ": " << r.err;
    EXPECT_EQ(r.err.find("internal error"), std::string::npos) << r.err;
  }
}

TEST_F(ExitCodesCli, AValueTheCommandDoesNotAcceptIsAUsageError) {
  const std::string out = (*dir_ / "x.h5").string();
  for (const std::string& args : std::vector<std::string>{
           "bundle build --object mug --mesh m.obj -o " + out,  // exclusive flags
           "bundle build --object no_such_object -o " + out,    // library's name check
           "detect --bundles . --cloud c.pcd --viewpoint 1,2",  // malformed value
           "bench openset --json j.json --min-score 2",         // out of range
           "graspdb build -o " + out,                           // missing source
           "view --cloud c.pcd -o " + out,                      // --cloud without --bundles
       }) {
    const CliResult r = RunCli(args, *dir_);
    EXPECT_EQ(r.exit_code, 2) << "kgrasp " << args << ": " << r.err;
    // kgrasp's own checks say "usage error", CLI11's point to --help.
    EXPECT_TRUE(r.err.find("usage error") != std::string::npos ||
                r.err.find("Run with --help") != std::string::npos)
        << "kgrasp " << args << ": " << r.err;
    EXPECT_FALSE(fs::exists(out));
  }
}

}  // namespace
}  // namespace kg
