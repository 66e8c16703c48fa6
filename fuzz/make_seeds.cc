// Seed corpora for the fuzzers, written by the project's own writers: a small
// cloud in every PCD and PLY encoding (organised and not, with and without
// normals), a scene file, demonstration CSVs cut from the shipped reach demos,
// a small sealed bundle, a cube as OBJ, PLY and STL, a depth PNG and its
// intrinsics.
//
//   make_seeds <source dir> <seeds dir>   -> <seeds dir>/<fuzzer>/<seed files>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "learn/demos_io/demo_csv.h"
#include "models/mesh_export.h"
#include "runtime/bundle/bundle_sections.h"
#include "runtime/bundle/bundle_writer.h"
#include "runtime/cloud_io/depth_image.h"
#include "runtime/cloud_io/pcd_format.h"
#include "runtime/cloud_io/ply_format.h"
#include "runtime/common/atomic_file.h"
#include "runtime/common/file_bytes.h"
#include "runtime/geometry/pose.h"
#include "sim/scene/scene_io.h"

namespace fs = std::filesystem;

namespace {

kg::PointCloud SmallCloud(bool organised, bool normals) {
  kg::PointCloud c;
  const int w = 6, h = organised ? 4 : 1, n = organised ? w * h : 10;
  c.points.resize(3, n);
  for (int i = 0; i < n; ++i) {
    c.points.col(i) << 0.01f * static_cast<float>(i % w), 0.01f * static_cast<float>(i / w),
        0.8f + 0.001f * static_cast<float>(i);
  }
  if (organised) c.points.col(3).setConstant(NAN);
  if (normals) {
    c.normals.resize(3, n);
    c.normals.colwise() = Eigen::Vector3f(0, 0, -1);
  }
  c.width = organised ? w : n;
  c.height = h;
  return c;
}

void Write(const fs::path& dir, const std::string& name, const std::string& bytes) {
  fs::create_directories(dir);
  kg::WriteFileAtomically(dir / name, bytes);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: make_seeds <source dir> <seeds dir>\n");
    return 2;
  }
  const fs::path source = argv[1], seeds = argv[2];
  int k = 0;
  for (bool organised : {false, true}) {
    for (bool normals : {false, true}) {
      const kg::PointCloud c = SmallCloud(organised, normals);
      for (auto e : {kg::PcdEncoding::kAscii, kg::PcdEncoding::kBinary,
                     kg::PcdEncoding::kBinaryCompressed}) {
        Write(seeds / "pcd_fuzzer", "seed" + std::to_string(k++) + ".pcd",
              kg::EncodePcd(c, 1.0f, e, {}, "seed.pcd"));
      }
      for (auto e : {kg::PlyEncoding::kAscii, kg::PlyEncoding::kBinaryLittleEndian,
                     kg::PlyEncoding::kBinaryBigEndian}) {
        Write(seeds / "ply_fuzzer", "seed" + std::to_string(k++) + ".ply",
              kg::EncodePly(c, 1.0f, e));
      }
    }
  }
  kg::Scene scene;
  kg::SceneObject mug;
  mug.name = "mug";
  mug.X_WO = kg::Translation(Eigen::Vector3d(0.6, 0.1, 0.75));
  scene.objects.push_back(mug);
  Write(seeds / "scene_fuzzer", "scene.json", kg::SceneToJson(scene));

  kg::DemoSet demos = kg::ReadDemoCsv(source / "demos" / "reach_demos.csv");
  demos.demos.resize(2);
  for (kg::Demo& d : demos.demos) {
    const Eigen::Index n = std::min<Eigen::Index>(8, d.x.cols());
    d.t = d.t.head(n).eval();
    d.x = d.x.leftCols(n).eval();
    d.xdot = d.xdot.leftCols(n).eval();
    if (d.extra.cols() > 0) d.extra = d.extra.leftCols(n).eval();
  }
  fs::create_directories(seeds / "demo_csv_fuzzer");
  kg::WriteDemoCsv(seeds / "demo_csv_fuzzer" / "demos.csv", demos);

  fs::create_directories(seeds / "bundle_fuzzer");
  kg::BundleMeta meta;
  meta.name = "seed";
  meta.source_hash = "0123456789abcdef";
  kg::BundleWriter w(seeds / "bundle_fuzzer" / "seed.h5", meta);
  w.CreateSection(kg::kGraspSection).WriteVector<double>("score", {0.9, 0.5});
  w.Commit();
  // Meshes: the first byte picks the extension (mesh_fuzzer.cc).
  kg::TriangleMesh cube;  // a closed 6 cm cube, outward faces
  cube.vertices.resize(3, 8);
  for (int i = 0; i < 8; ++i)
    cube.vertices.col(i) << 0.06 * (i & 1), 0.06 * ((i >> 1) & 1), 0.06 * ((i >> 2) & 1);
  cube.faces.resize(3, 12);
  cube.faces << 0, 0, 4, 4, 0, 0, 2, 2, 0, 0, 1, 1,  //
      2, 3, 5, 7, 1, 5, 6, 7, 4, 6, 3, 7,            //
      3, 1, 7, 6, 5, 4, 7, 3, 6, 2, 7, 5;
  const fs::path tmp = seeds / "mesh.tmp";
  fs::create_directories(tmp);
  const struct {
    char selector;
    const char* file;
    kg::MeshFileFormat format;
  } kMeshes[] = {{0, "m.obj", kg::MeshFileFormat::kObj},
                 {1, "m.ply", kg::MeshFileFormat::kPlyAscii},
                 {1, "b.ply", kg::MeshFileFormat::kPlyBinary},
                 {2, "m.stl", kg::MeshFileFormat::kStl}};
  for (const auto& m : kMeshes) {
    kg::WriteMeshFile(tmp / m.file, cube, m.format);
    Write(seeds / "mesh_fuzzer", std::string("seed_") + m.file,
          std::string(1, m.selector) + kg::ReadFileBytes(tmp / m.file));
  }
  fs::remove_all(tmp);

  kg::DepthImage depth;
  depth.width = 8;
  depth.height = 6;
  for (int i = 0; i < depth.width * depth.height; ++i)
    depth.depth.push_back(static_cast<std::uint16_t>(i % 5 == 0 ? 0 : 700 + 3 * i));
  fs::create_directories(seeds / "depth_png_fuzzer");
  kg::WriteDepthPng(seeds / "depth_png_fuzzer" / "depth.png", depth);
  Write(seeds / "intrinsics_fuzzer", "k.json",
        R"({"fx": 570.3, "fy": 570.3, "cx": 319.5, "cy": 239.5, "width": 640, "height": 480,)"
        R"( "depth_scale": 0.001})"
        "\n");

  std::printf("seeds written to %s\n", seeds.c_str());
  return 0;
}
