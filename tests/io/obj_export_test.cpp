#include "io/obj_export.h"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <string>
#include <tiny_obj_loader.h>
#include <vector>

#include "test_paths.h"
#include "util/error.h"

namespace synopsis {
namespace {

namespace fs = std::filesystem;

TriangleMesh tetrahedron(const Eigen::Vector3f& at) {
  TriangleMesh m;
  m.positions = {at + Eigen::Vector3f(0, 0, 0), at + Eigen::Vector3f(1, 0, 0), at + Eigen::Vector3f(0, 1, 0),
                 at + Eigen::Vector3f(0, 0, 1)};
  m.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  for (const Eigen::Vector3f& p : m.positions)
    m.normals.push_back((p - at - Eigen::Vector3f::Constant(0.25f)).normalized());
  return m;
}

struct ReadBack {
  tinyobj::attrib_t attrib;
  std::vector<tinyobj::shape_t> shapes;
  std::vector<tinyobj::material_t> materials;
};

ReadBack read_back(const fs::path& path) {
  tinyobj::ObjReaderConfig config;
  config.triangulate = false;
  config.mtl_search_path = path.parent_path().string();
  tinyobj::ObjReader reader;
  EXPECT_TRUE(reader.ParseFromFile(path.string(), config)) << reader.Error();
  EXPECT_TRUE(reader.Warning().empty()) << reader.Warning();
  return {reader.GetAttrib(), reader.GetShapes(), reader.GetMaterials()};
}

TEST(ObjExport, ReadsBackWithTheSameGeometryAndMaterials) {
  const fs::path dir = testing::scratch_dir("obj_roundtrip");
  const TriangleMesh a = tetrahedron({0.1f, -2.5f, 3.33333f});
  TriangleMesh b = tetrahedron({-7, 1e-6f, 12345.678f});
  b.triangles.pop_back();
  const std::vector<ObjGroup> groups = {{"pose 1", &a, {0.8f, 0.2f, 0.1f}, 1.0f, 0.5f},
                                        {"ghost#2", &b, {0.1f, 0.3f, 0.9f}, 0.35f, 0.0f}};
  write_obj(dir / "poses.obj", groups);

  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(dir)) files.push_back(e.path().filename().string());
  std::sort(files.begin(), files.end());
  EXPECT_EQ(files, (std::vector<std::string>{"poses.mtl", "poses.obj"}));  // no temporaries left

  const ReadBack r = read_back(dir / "poses.obj");
  ASSERT_EQ(r.shapes.size(), 2u);
  EXPECT_EQ(r.shapes[0].name, "pose_1");
  EXPECT_EQ(r.shapes[1].name, "ghost_2");
  ASSERT_EQ(r.attrib.vertices.size(), 3u * 8);
  ASSERT_EQ(r.attrib.normals.size(), 3u * 8);
  const TriangleMesh* meshes[] = {&a, &b};
  int base = 0;
  for (int s = 0; s < 2; ++s) {
    const TriangleMesh& m = *meshes[s];
    for (int v = 0; v < m.vertex_count(); ++v)
      for (int k = 0; k < 3; ++k) {
        EXPECT_EQ(r.attrib.vertices[3 * (base + v) + k], m.positions[v][k]);  // bit for bit
        EXPECT_EQ(r.attrib.normals[3 * (base + v) + k], m.normals[v][k]);
      }
    const tinyobj::mesh_t& read = r.shapes[s].mesh;
    ASSERT_EQ(read.num_face_vertices.size(), m.triangles.size());
    for (int t = 0; t < m.triangle_count(); ++t) {
      EXPECT_EQ(read.num_face_vertices[t], 3);
      for (int k = 0; k < 3; ++k) {
        EXPECT_EQ(read.indices[3 * t + k].vertex_index, base + m.triangles[t][k]);
        EXPECT_EQ(read.indices[3 * t + k].normal_index, base + m.triangles[t][k]);
      }
    }
    ASSERT_FALSE(read.material_ids.empty());
    for (int id : read.material_ids) EXPECT_EQ(id, s);
    base += m.vertex_count();
  }

  ASSERT_EQ(r.materials.size(), 2u);
  EXPECT_EQ(r.materials[0].name, "pose_1");
  EXPECT_EQ(r.materials[1].name, "ghost_2");
  for (int s = 0; s < 2; ++s)
    for (int k = 0; k < 3; ++k) EXPECT_FLOAT_EQ(r.materials[s].diffuse[k], groups[s].base_colour[k]);
  EXPECT_FLOAT_EQ(r.materials[0].dissolve, 1.0f);
  EXPECT_FLOAT_EQ(r.materials[1].dissolve, 0.35f);
  EXPECT_FLOAT_EQ(r.materials[0].shininess, 250.0f);   // roughness 0.5
  EXPECT_FLOAT_EQ(r.materials[1].shininess, 1000.0f);  // roughness 0
}

TEST(ObjExport, UnitsScaleThePositionsAndSaySoInBothHeaders) {
  const fs::path dir = testing::scratch_dir("obj_units");
  const TriangleMesh a = tetrahedron({10, 20, 30});
  write_obj(dir / "m.obj", {{"pose", &a}}, {0.01, "units: metres (clip units x 0.01)"});
  const ReadBack r = read_back(dir / "m.obj");
  ASSERT_EQ(r.attrib.vertices.size(), 12u);
  for (size_t i = 0; i < 12; ++i) EXPECT_FLOAT_EQ(r.attrib.vertices[i], 0.01f * a.positions[i / 3][i % 3]);
  for (const char* file : {"m.obj", "m.mtl"}) {
    std::ifstream in(dir / file);
    std::string first, second;
    std::getline(in, first), std::getline(in, second);
    EXPECT_EQ(second, "# units: metres (clip units x 0.01)") << file;
  }
}

TEST(ObjExport, AMeshWithoutTrianglesIsAnEmptyGroup) {
  const fs::path dir = testing::scratch_dir("obj_empty");
  const TriangleMesh a = tetrahedron({0, 0, 0});
  const TriangleMesh none;
  write_obj(dir / "x.obj", {{"empty", &none}, {"tet", &a}});
  const ReadBack r = read_back(dir / "x.obj");
  EXPECT_EQ(r.attrib.vertices.size(), 3u * 4);
  ASSERT_FALSE(r.shapes.empty());
  EXPECT_EQ(r.shapes.back().name, "tet");
  EXPECT_EQ(r.shapes.back().mesh.indices.front().vertex_index, 0);
}

TEST(ObjExport, RejectsGroupsSynopsisShouldNeverMake) {
  const fs::path dir = testing::scratch_dir("obj_bad");
  const TriangleMesh a = tetrahedron({0, 0, 0});
  TriangleMesh broken = a;
  broken.triangles.push_back({0, 1, 4});
  EXPECT_THROW(write_obj(dir / "x.obj", {}), InternalError);
  EXPECT_THROW(write_obj(dir / "x.obj", {{"a", &a}, {"a", &a}}), InternalError);      // names clash
  EXPECT_THROW(write_obj(dir / "x.obj", {{"a b", &a}, {"a_b", &a}}), InternalError);  // after cleaning
  EXPECT_THROW(write_obj(dir / "x.obj", {{"a", &broken}}), InternalError);
  EXPECT_THROW(write_obj(dir / "x.obj", {{"a", &a, {1.5f, 0, 0}}}), InternalError);
  EXPECT_THROW(write_obj(dir / "x.obj", {{"a", nullptr}}), InternalError);
  EXPECT_FALSE(fs::exists(dir / "x.obj"));
  EXPECT_FALSE(fs::exists(dir / "x.mtl"));
}

TEST(ObjExport, AnUnwritablePathIsTheUsersError) {
  const fs::path dir = testing::scratch_dir("obj_unwritable");
  std::ofstream(dir / "file") << "not a folder";
  const TriangleMesh a = tetrahedron({0, 0, 0});
  EXPECT_THROW(write_obj(dir / "file" / "x.obj", {{"a", &a}}), InputError);
}

}  // namespace
}  // namespace synopsis
