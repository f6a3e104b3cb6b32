#include "mesh_io/mesh_io.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <assimp/Exporter.hpp>
#include <assimp/Importer.hpp>
#include <cctype>
#include <cmath>
#include <map>
#include <memory>
#include <string>
#include <tuple>

#include "common/error.h"
#include "common/file_io.h"
#include "geometry/polygon_ops.h"

namespace kittwin::geometry {
namespace {

std::string LowerExtension(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

void AppendNode(const aiScene* scene, const aiNode* node, const aiMatrix4x4& parent, double scale,
                TriangleMesh& out) {
  const aiMatrix4x4 M = parent * node->mTransformation;
  for (unsigned m = 0; m < node->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[node->mMeshes[m]];
    const int offset = static_cast<int>(out.vertices.size());
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      aiVector3D p = M * mesh->mVertices[v];
      out.vertices.emplace_back(p.x * scale, p.y * scale, p.z * scale);
    }
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines
      out.triangles.emplace_back(offset + static_cast<int>(face.mIndices[0]),
                                 offset + static_cast<int>(face.mIndices[1]),
                                 offset + static_cast<int>(face.mIndices[2]));
    }
  }
  for (unsigned c = 0; c < node->mNumChildren; ++c)
    AppendNode(scene, node->mChildren[c], M, scale, out);
}

}  // namespace

TriangleMesh LoadMesh(const std::filesystem::path& path, double metres_per_unit) {
  if (!std::filesystem::is_regular_file(path)) {
    throw InputError(path.string() + ": mesh file not found");
  }
  if (!(metres_per_unit > 0) || !std::isfinite(metres_per_unit)) {
    throw InputError(path.string() + ": mesh unit must be positive");
  }
  Assimp::Importer importer;
  const aiScene* scene =
      importer.ReadFile(path.string(), aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                                           aiProcess_SortByPType | aiProcess_DropNormals);
  if (scene == nullptr || scene->mRootNode == nullptr) {
    throw InputError(path.string() + ": cannot read mesh: " + importer.GetErrorString());
  }
  TriangleMesh mesh;
  AppendNode(scene, scene->mRootNode, aiMatrix4x4(), metres_per_unit, mesh);
  if (mesh.triangles.empty()) throw InputError(path.string() + ": mesh holds no triangles");
  // STL has no shared vertices; assimp's JoinIdenticalVertices works per mesh. Weld exact
  // duplicates across meshes too, so closed meshes stay closed.
  std::map<std::tuple<double, double, double>, int> id;
  std::vector<Eigen::Vector3d> vertices;
  std::vector<int> remap(mesh.vertices.size());
  for (size_t i = 0; i < mesh.vertices.size(); ++i) {
    const auto& v = mesh.vertices[i];
    auto [it, inserted] =
        id.emplace(std::make_tuple(v.x(), v.y(), v.z()), static_cast<int>(vertices.size()));
    if (inserted) vertices.push_back(v);
    remap[i] = it->second;
  }
  TriangleMesh welded;
  welded.vertices = std::move(vertices);
  for (const auto& t : mesh.triangles) {
    Eigen::Vector3i w(remap[t[0]], remap[t[1]], remap[t[2]]);
    if (w[0] == w[1] || w[1] == w[2] || w[0] == w[2]) continue;
    welded.triangles.push_back(w);
  }
  return welded;
}

void SaveMesh(const TriangleMesh& mesh, const std::filesystem::path& path, double units_per_metre) {
  const std::string ext = LowerExtension(path);
  std::string format;
  if (ext == ".stl")
    format = "stlb";
  else if (ext == ".obj")
    format = "obj";
  else if (ext == ".ply")
    format = "plyb";
  else
    throw InputError(path.string() + ": unknown mesh extension '" + ext +
                     "' (use .stl, .obj, .ply)");
  if (path.has_parent_path()) EnsureDirectory(path.parent_path());

  auto scene = std::make_unique<aiScene>();
  scene->mRootNode = new aiNode();
  scene->mMaterials = new aiMaterial*[1];
  scene->mMaterials[0] = new aiMaterial();
  scene->mNumMaterials = 1;
  scene->mMeshes = new aiMesh*[1];
  scene->mNumMeshes = 1;
  aiMesh* m = new aiMesh();
  scene->mMeshes[0] = m;
  m->mMaterialIndex = 0;
  m->mPrimitiveTypes = aiPrimitiveType_TRIANGLE;
  m->mNumVertices = static_cast<unsigned>(mesh.vertices.size());
  m->mVertices = new aiVector3D[m->mNumVertices];
  for (size_t i = 0; i < mesh.vertices.size(); ++i) {
    const auto& v = mesh.vertices[i] * units_per_metre;
    m->mVertices[i] = aiVector3D(static_cast<ai_real>(v.x()), static_cast<ai_real>(v.y()),
                                 static_cast<ai_real>(v.z()));
  }
  // Per-vertex normals would be wrong on sharp edges; STL gets face normals from the exporter.
  m->mNumFaces = static_cast<unsigned>(mesh.triangles.size());
  m->mFaces = new aiFace[m->mNumFaces];
  for (size_t f = 0; f < mesh.triangles.size(); ++f) {
    aiFace& face = m->mFaces[f];
    face.mNumIndices = 3;
    face.mIndices = new unsigned[3];
    for (int k = 0; k < 3; ++k) face.mIndices[k] = static_cast<unsigned>(mesh.triangles[f][k]);
  }
  scene->mRootNode->mMeshes = new unsigned[1];
  scene->mRootNode->mMeshes[0] = 0;
  scene->mRootNode->mNumMeshes = 1;

  Assimp::Exporter exporter;
  if (exporter.Export(scene.get(), format, path.string()) != AI_SUCCESS) {
    throw RuntimeFailure(path.string() + ": cannot write mesh: " + exporter.GetErrorString());
  }
}

Polygon FootprintOfMesh(const TriangleMesh& mesh) {
  std::vector<Polygon> triangles;
  triangles.reserve(mesh.triangles.size());
  for (const auto& t : mesh.triangles) {
    Ring r;
    for (int k = 0; k < 3; ++k) r.emplace_back(mesh.vertices[t[k]].x(), mesh.vertices[t[k]].y());
    const double a = SignedArea(r);
    if (std::abs(a) < 1e-14) continue;  // vertical faces project to lines
    if (a < 0) std::swap(r[1], r[2]);
    triangles.push_back(Polygon{std::move(r), {}});
  }
  if (triangles.empty()) throw InputError("mesh footprint: the mesh has no area seen from above");
  std::vector<Polygon> all = Union(triangles);
  if (all.empty()) throw InputError("mesh footprint: the mesh has no area seen from above");
  return all.front();
}

}  // namespace kittwin::geometry
