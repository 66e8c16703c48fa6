// The layering of the house, written once and checked against the code:
//   1. which top-level folders a folder's files may include (kAllowed);
//   2. that only the simulator and the offline tools include the Embree ray
//      caster (runtime/raycast), so the online runtime never needs it;
//   3. that every project header a library's file includes belongs to a
//      target that library's CMake target links, directly or through others
//      (build/kg_targets.txt, written by kg_write_target_manifest);
//   4. that no runtime library links, even indirectly, an optimiser, a
//      renderer, a simulator, a mesh importer or PCL's VTK-based io;
//   5. that no file outside ros/ (and its tests, tests/ros) includes a ROS
//      header: the core builds and tests without ROS.
// A forbidden #include or link fails one of these tests, naming the file and
// line or the chain of targets.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace kg {
namespace {

namespace fs = std::filesystem;

// Top-level folder -> the top-level folders its files may include.
const std::map<std::string, std::set<std::string>> kAllowed = {
    {"viz", {"viz"}},
    {"runtime", {"runtime"}},
    {"models", {"models", "runtime"}},
    {"grasp_db", {"grasp_db", "runtime", "viz"}},
    {"learn", {"learn", "runtime", "grasp_db", "models", "viz"}},
    {"sim", {"sim", "runtime"}},
    {"view", {"view", "runtime", "sim"}},
    {"bench", {"bench", "runtime", "sim", "learn", "grasp_db", "models", "viz"}},
    {"cli", {"cli", "runtime", "sim", "bench", "learn", "grasp_db", "models", "viz", "view"}},
    {"ros", {"ros", "runtime", "sim", "bench"}},
    {"tests",
     {"tests", "cli", "ros", "runtime", "sim", "bench", "learn", "grasp_db", "models", "viz",
      "view"}},
};

// Libraries no runtime target may link, directly or through another target.
const std::vector<std::string> kForbiddenInRuntime = {
    "NLopt::nlopt",     "Ceres::ceres",  "mujoco::mujoco", "embree", "assimp::assimp",
    "PkgConfig::CAIRO", "kg_opencv_ppf", "kg_pcl_io",      "pcl_io", "fcl",
    "kg_viz",           "kg_raycast",    "kg_view"};

struct Include {
  std::string file;  // relative to the source root
  int line = 0;
  std::string path;  // as written between the quotes
};

std::string TopFolder(const std::string& rel) { return rel.substr(0, rel.find('/')); }

std::string Folder(const std::string& rel) { return fs::path(rel).parent_path().string(); }

// Every #include "..." of a project folder's .h and .cc files.
std::vector<Include> ProjectIncludes() {
  const fs::path root = KG_SOURCE_DIR;
  std::vector<Include> out;
  const std::regex include_re(R"(^\s*#\s*include\s*"([^"]+)\")");
  for (const auto& [top, allowed] : kAllowed) {
    if (!fs::is_directory(root / top)) continue;
    for (const auto& entry : fs::recursive_directory_iterator(root / top)) {
      const std::string ext = entry.path().extension().string();
      if (!entry.is_regular_file() || (ext != ".h" && ext != ".cc")) continue;
      const std::string rel = fs::relative(entry.path(), root).string();
      std::ifstream in(entry.path());
      std::string text;
      int line = 0;
      while (std::getline(in, text)) {
        ++line;
        std::smatch m;
        if (std::regex_search(text, m, include_re)) out.push_back({rel, line, m[1]});
      }
    }
  }
  return out;
}

bool IsProjectPath(const std::string& include) { return kAllowed.count(TopFolder(include)) > 0; }

struct Target {
  std::string folder;
  std::vector<std::string> links;
  std::vector<std::string> sources;  // relative to the source root
};

std::map<std::string, Target> ReadManifest() {
  std::map<std::string, Target> targets;
  std::ifstream in(KG_TARGET_MANIFEST);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream words(line);
    std::string kind, name;
    words >> kind >> name;
    Target& t = targets[name];
    if (kind == "target") {
      words >> t.folder;
      for (std::string w; words >> w;) t.links.push_back(w);
    } else if (kind == "source") {
      std::string file;
      words >> file;
      t.sources.push_back(file);
    }
  }
  return targets;
}

// Every target reachable from `start` through links, with the chain that
// reaches it ("a -> b -> c").
std::map<std::string, std::string> Closure(const std::map<std::string, Target>& targets,
                                           const std::string& start) {
  std::map<std::string, std::string> chain = {{start, start}};
  std::vector<std::string> todo = {start};
  while (!todo.empty()) {
    const std::string t = todo.back();
    todo.pop_back();
    const auto it = targets.find(t);
    if (it == targets.end()) continue;
    for (const std::string& l : it->second.links) {
      if (chain.emplace(l, chain[t] + " -> " + l).second) todo.push_back(l);
    }
  }
  return chain;
}

// The targets a file belongs to: those that compile it (a .cc), or the one
// library of its folder (a header, or a .cc no target names).
class TargetsOfFiles {
 public:
  explicit TargetsOfFiles(const std::map<std::string, Target>& targets) {
    std::map<std::string, std::vector<std::string>> libraries_of_folder;
    for (const auto& [name, t] : targets) {
      for (const std::string& s : t.sources) compiled_by_[s].push_back(name);
      if (name.rfind("kg_", 0) == 0 && t.folder != "." && TopFolder(t.folder) != "tests") {
        libraries_of_folder[t.folder].push_back(name);
      }
    }
    for (const auto& [folder, names] : libraries_of_folder) {
      if (names.size() == 1) library_of_folder_[folder] = names.front();
    }
  }

  std::vector<std::string> Of(const std::string& file) const {
    const auto c = compiled_by_.find(file);
    if (c != compiled_by_.end()) return c->second;
    const auto l = library_of_folder_.find(Folder(file));
    if (l != library_of_folder_.end()) return {l->second};
    return {};
  }

 private:
  std::map<std::string, std::vector<std::string>> compiled_by_;
  std::map<std::string, std::string> library_of_folder_;
};

TEST(LayeringTest, ReadsTheTreeAndTheManifest) {
  // The checks below are only as good as what they read.
  EXPECT_GT(ProjectIncludes().size(), 800u);
  const auto targets = ReadManifest();
  EXPECT_GT(targets.size(), 30u);
  EXPECT_TRUE(targets.count("kg_ppf")) << KG_TARGET_MANIFEST;
  EXPECT_TRUE(targets.count("kgrasp")) << KG_TARGET_MANIFEST;
}

TEST(LayeringTest, FoldersIncludeOnlyWhatTheTableAllows) {
  for (const Include& inc : ProjectIncludes()) {
    if (!IsProjectPath(inc.path)) continue;
    const std::set<std::string>& allowed = kAllowed.at(TopFolder(inc.file));
    EXPECT_TRUE(allowed.count(TopFolder(inc.path)))
        << inc.file << ":" << inc.line << ": " << TopFolder(inc.file) << "/ may not include \""
        << inc.path << "\"";
  }
}

TEST(LayeringTest, IncludedProjectHeadersExist) {
  for (const Include& inc : ProjectIncludes()) {
    if (!IsProjectPath(inc.path)) continue;
    EXPECT_TRUE(fs::exists(fs::path(KG_SOURCE_DIR) / inc.path))
        << inc.file << ":" << inc.line << ": \"" << inc.path << "\" does not exist";
  }
}

TEST(LayeringTest, OnlyTheSimulatorAndOfflineToolsIncludeTheRayCaster) {
  for (const Include& inc : ProjectIncludes()) {
    if (Folder(inc.path) != "runtime/raycast" || TopFolder(inc.file) != "runtime") continue;
    EXPECT_EQ(Folder(inc.file), "runtime/raycast")
        << inc.file << ":" << inc.line << ": the online runtime may not include \"" << inc.path
        << "\" (Embree belongs to the simulator and the offline tools)";
  }
}

TEST(LayeringTest, EveryIncludedHeaderIsALinkedTarget) {
  const auto targets = ReadManifest();
  const TargetsOfFiles targets_of(targets);
  std::map<std::string, std::map<std::string, std::string>> closures;
  int checked = 0;
  for (const Include& inc : ProjectIncludes()) {
    if (!IsProjectPath(inc.path) || TopFolder(inc.file) == "tests") continue;
    const std::vector<std::string> to = targets_of.Of(inc.path);
    if (to.size() != 1) continue;  // a header of no library (or of several)
    for (const std::string& from : targets_of.Of(inc.file)) {
      if (from == to.front()) continue;
      auto& closure = closures[from];
      if (closure.empty()) closure = Closure(targets, from);
      ++checked;
      EXPECT_TRUE(closure.count(to.front()))
          << inc.file << ":" << inc.line << ": includes \"" << inc.path << "\" of " << to.front()
          << ", but " << from << " does not link it (name it in " << Folder(inc.file)
          << "/CMakeLists.txt)";
    }
  }
  EXPECT_GT(checked, 400);
}

TEST(LayeringTest, OnlyRosIncludesRos) {
  const fs::path root = KG_SOURCE_DIR;
  const std::regex ros_re(
      R"(^\s*#\s*include\s*<(ros|rosbag|tf2|tf2_ros|actionlib|actionlib_msgs|std_msgs|)"
      R"(geometry_msgs|sensor_msgs|trajectory_msgs|visualization_msgs|kgrasp_msgs)/)");
  int files = 0;
  for (const auto& [top, allowed] : kAllowed) {
    if (top == "ros" || !fs::is_directory(root / top)) continue;
    for (const auto& entry : fs::recursive_directory_iterator(root / top)) {
      const std::string ext = entry.path().extension().string();
      if (!entry.is_regular_file() || (ext != ".h" && ext != ".cc")) continue;
      const std::string rel = fs::relative(entry.path(), root).string();
      if (rel.rfind("tests/ros/", 0) == 0) continue;
      ++files;
      std::ifstream in(entry.path());
      std::string text;
      for (int line = 1; std::getline(in, text); ++line) {
        EXPECT_FALSE(std::regex_search(text, ros_re))
            << rel << ":" << line << ": only ros/ may include ROS: " << text;
      }
    }
  }
  EXPECT_GT(files, 500);
}

TEST(LayeringTest, RuntimeLibrariesLinkNoHeavyLibrary) {
  const auto targets = ReadManifest();
  int checked = 0;
  for (const auto& [name, t] : targets) {
    if (TopFolder(t.folder) != "runtime" || name == "kg_raycast") continue;
    ++checked;
    const auto closure = Closure(targets, name);
    for (const std::string& bad : kForbiddenInRuntime) {
      const auto it = closure.find(bad);
      EXPECT_TRUE(it == closure.end()) << name << " links " << bad << ": " << it->second;
    }
    for (const auto& [linked, chain] : closure) {
      EXPECT_NE(linked.rfind("VTK::", 0), 0u) << name << " links VTK: " << chain;
    }
  }
  EXPECT_GE(checked, 10);
}

TEST(LayeringTest, TheLeanExecutableLinksOnlyTheRuntime) {
  const auto targets = ReadManifest();
  for (const auto& [linked, chain] : Closure(targets, "kgrasp")) {
    const auto it = targets.find(linked);
    if (it == targets.end() || linked.rfind("kg_", 0) != 0) continue;
    const std::string top = TopFolder(it->second.folder);
    EXPECT_TRUE(top == "runtime" || top == "cli" || top == ".") << "kgrasp links " << chain;
    EXPECT_NE(linked, "kg_raycast") << "kgrasp links " << chain;
  }
}

}  // namespace
}  // namespace kg
