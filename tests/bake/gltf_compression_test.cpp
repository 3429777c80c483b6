// Compressed glTF geometry (issue 12): EXT_meshopt_compression views and
// KHR_draco_mesh_compression primitives, each encoded here by the library's own encoder, load as
// the geometry they encode; without the decoder they have no data to load.
#include <gtest/gtest.h>

#include <draco/compression/encode.h>
#include <draco/mesh/triangle_soup_mesh_builder.h>
#include <meshoptimizer.h>

#include <fstream>

#include <nlohmann/json.hpp>

#include "probebake/core/error.h"
#include "probebake/formats/gltf_scene.h"
#include "gltf_writer.h"
#include "test_support.h"

namespace probebake {
namespace {

using Json = nlohmann::json;
constexpr int kComponentUint = 5125, kComponentFloat = 5126;

// An n × n grid of unit squares in y = 0 facing +y, x and z from 0 to n.
struct Grid {
  std::vector<float> positions;
  std::vector<uint32_t> indices;
};
Grid MakeGrid(int n) {
  Grid g;
  for (int z = 0; z <= n; ++z)
    for (int x = 0; x <= n; ++x) g.positions.insert(g.positions.end(), {float(x), 0.0f, float(z)});
  for (int z = 0; z < n; ++z)
    for (int x = 0; x < n; ++x) {
      const uint32_t a = uint32_t(z * (n + 1) + x), b = a + 1, c = a + uint32_t(n + 1), d = c + 1;
      g.indices.insert(g.indices.end(), {a, c, d, a, d, b});  // counter-clockwise seen from +y
    }
  return g;
}

std::string WriteAsset(const std::string& path, const Json& j) {
  std::ofstream(path) << j.dump(1);
  return path;
}

std::string CompressedLoadError(const std::string& path) {
  try {
    LoadGltfScene(path);
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

// Every triangle faces +y, lies on the grid's corners, and together they cover it once.
void ExpectGrid(const Scene& s, int n, const std::string& what) {
  ASSERT_EQ(s.TriangleCount(), size_t(2 * n * n)) << what;
  double area = 0;
  for (uint32_t t = 0; t < s.TriangleCount(); ++t) {
    EXPECT_NEAR(s.FrontNormal(t).y, 1.0, 1e-9) << what << " triangle " << t;
    const Vec3 &p0 = s.positions[s.indices[3 * t]], &p1 = s.positions[s.indices[3 * t + 1]], &p2 = s.positions[s.indices[3 * t + 2]];
    for (const Vec3& p : {p0, p1, p2}) {
      EXPECT_NEAR(p.x, std::round(p.x), 1e-3) << what;
      EXPECT_NEAR(p.y, 0.0, 1e-3) << what;
    }
    area += 0.5 * glm::length(glm::cross(p1 - p0, p2 - p0));
  }
  EXPECT_NEAR(area, double(n * n), 1e-2) << what;
  Vec3 lo, hi;
  s.Bounds(lo, hi);
  EXPECT_NEAR(lo.x, 0.0, 1e-3) << what;
  EXPECT_NEAR(hi.x, double(n), 1e-3) << what;
  EXPECT_NEAR(hi.z, double(n), 1e-3) << what;
}

// A glTF of one mesh of `primitives`, its buffer 0 the compressed bytes, buffer 1 a fallback
// buffer without a uri (which only the compressed views name).
Json MeshoptAsset(const std::vector<unsigned char>& compressed, const Json& views, const Json& accessors, const Json& primitives) {
  testing::GltfBuffer b;
  b.Add(compressed, 5121, 1);  // the first, at byte 0 of buffer 0
  Json j = {{"asset", {{"version", "2.0"}}},
            {"extensionsUsed", {"EXT_meshopt_compression"}},
            {"extensionsRequired", {"EXT_meshopt_compression"}},
            {"scenes", {{{"nodes", {0}}}}},
            {"nodes", {{{"mesh", 0}}}},
            {"meshes", {{{"primitives", primitives}}}}};
  b.Into(j);
  j["buffers"].push_back({{"byteLength", 1 << 20}, {"extensions", {{"EXT_meshopt_compression", {{"fallback", true}}}}}});
  j["bufferViews"] = views;
  j["accessors"] = accessors;
  return j;
}

TEST(GltfCompression, MeshoptViewsDecodeWithTheirModesAndFilters) {
  testing::TempDir dir;
  constexpr int n = 5;
  const Grid g = MakeGrid(n);
  const size_t vertices = g.positions.size() / 3;
  std::vector<unsigned char> bytes;
  Json views = Json::array();
  // Appends `encoded` as a compressed view decoding to `count` elements of `stride` bytes.
  auto add = [&](std::vector<unsigned char> encoded, size_t count, size_t stride, const char* mode, const char* filter) {
    while (bytes.size() % 4) bytes.push_back(0);
    const size_t at = bytes.size();
    bytes.insert(bytes.end(), encoded.begin(), encoded.end());
    Json ext = {{"buffer", 0}, {"byteOffset", at}, {"byteLength", encoded.size()}, {"byteStride", stride}, {"count", count}, {"mode", mode}};
    if (std::string(filter) != "NONE") ext["filter"] = filter;
    Json view = {{"buffer", 1}, {"byteLength", count * stride}, {"extensions", {{"EXT_meshopt_compression", ext}}}};
    if (std::string(mode) == "ATTRIBUTES") view["byteStride"] = stride;
    views.push_back(view);
    return int(views.size()) - 1;
  };
  // Positions plain (12-byte vertices) and through the exponential filter (as float VEC3).
  std::vector<unsigned char> encoded(meshopt_encodeVertexBufferBound(vertices, 12));
  encoded.resize(meshopt_encodeVertexBuffer(encoded.data(), encoded.size(), g.positions.data(), vertices, 12));
  const int plain = add(encoded, vertices, 12, "ATTRIBUTES", "NONE");
  std::vector<uint32_t> exp(vertices * 3);
  meshopt_encodeFilterExp(exp.data(), vertices, 12, 16, g.positions.data());
  encoded.assign(meshopt_encodeVertexBufferBound(vertices, 12), 0);
  encoded.resize(meshopt_encodeVertexBuffer(encoded.data(), encoded.size(), exp.data(), vertices, 12));
  const int filtered = add(encoded, vertices, 12, "ATTRIBUTES", "EXPONENTIAL");
  // Indices as triangles (4-byte) and as a sequence (2-byte).
  encoded.assign(meshopt_encodeIndexBufferBound(g.indices.size(), vertices), 0);
  encoded.resize(meshopt_encodeIndexBuffer(encoded.data(), encoded.size(), g.indices.data(), g.indices.size()));
  const int triangles = add(encoded, g.indices.size(), 4, "TRIANGLES", "NONE");
  encoded.assign(meshopt_encodeIndexSequenceBound(g.indices.size(), vertices), 0);
  encoded.resize(meshopt_encodeIndexSequence(encoded.data(), encoded.size(), g.indices.data(), g.indices.size()));
  const int sequence = add(encoded, g.indices.size(), 2, "INDICES", "NONE");
  const Json accessors = {{{"bufferView", plain}, {"componentType", kComponentFloat}, {"count", vertices}, {"type", "VEC3"}},
                          {{"bufferView", filtered}, {"componentType", kComponentFloat}, {"count", vertices}, {"type", "VEC3"}},
                          {{"bufferView", triangles}, {"componentType", kComponentUint}, {"count", g.indices.size()}, {"type", "SCALAR"}},
                          {{"bufferView", sequence}, {"componentType", 5123}, {"count", g.indices.size()}, {"type", "SCALAR"}}};
  for (const auto& [what, position, index] : {std::tuple{"plain, triangles", 0, 2}, {"exponential filter, index sequence", 1, 3}}) {
    const Json prims = {{{"attributes", {{"POSITION", position}}}, {"indices", index}}};
    const std::string path = WriteAsset(dir / "meshopt.gltf", MeshoptAsset(bytes, views, accessors, prims));
    const LoadedScene s = LoadGltfScene(path);
    EXPECT_TRUE(s.warnings.empty()) << s.warnings[0];
    ExpectGrid(s.scene, n, what);
  }
  // Corrupt compressed bytes are refused with meshoptimizer's word, naming the view.
  std::vector<unsigned char> broken = bytes;
  broken[0] ^= 0xFF;
  const std::string e = CompressedLoadError(
      WriteAsset(dir / "broken.gltf", MeshoptAsset(broken, views, accessors, {{{"attributes", {{"POSITION", 0}}}, {"indices", 2}}})));
  EXPECT_NE(e.find("buffer view 0, EXT_meshopt_compression: the compressed data is malformed"), std::string::npos) << e;
}

TEST(GltfCompression, DracoPrimitivesDecodeToTheirTriangles) {
  testing::TempDir dir;
  constexpr int n = 4;
  const Grid g = MakeGrid(n);
  draco::TriangleSoupMeshBuilder builder;
  builder.Start(int(g.indices.size() / 3));
  const int position = builder.AddAttribute(draco::GeometryAttribute::POSITION, 3, draco::DT_FLOAT32);
  const int uv = builder.AddAttribute(draco::GeometryAttribute::TEX_COORD, 2, draco::DT_FLOAT32);
  for (size_t f = 0; f < g.indices.size() / 3; ++f) {
    const float* p[3];
    float t[3][2];
    for (int c = 0; c < 3; ++c) {
      p[c] = &g.positions[3 * g.indices[3 * f + c]];
      t[c][0] = p[c][0] / n, t[c][1] = p[c][2] / n;
    }
    builder.SetAttributeValuesForFace(position, draco::FaceIndex(uint32_t(f)), p[0], p[1], p[2]);
    builder.SetAttributeValuesForFace(uv, draco::FaceIndex(uint32_t(f)), t[0], t[1], t[2]);
  }
  const std::unique_ptr<draco::Mesh> mesh = builder.Finalize();
  ASSERT_TRUE(mesh);
  draco::Encoder encoder;
  encoder.SetAttributeQuantization(draco::GeometryAttribute::POSITION, 14);
  encoder.SetAttributeQuantization(draco::GeometryAttribute::TEX_COORD, 12);
  draco::EncoderBuffer encoded;
  ASSERT_TRUE(encoder.EncodeMeshToBuffer(*mesh, &encoded).ok());
  testing::GltfBuffer b;
  const int compressed = b.Add(std::vector<char>(encoded.data(), encoded.data() + encoded.size()), 5121, 1);
  Json j = {{"asset", {{"version", "2.0"}}},
            {"extensionsUsed", {"KHR_draco_mesh_compression"}},
            {"extensionsRequired", {"KHR_draco_mesh_compression"}},
            {"scenes", {{{"nodes", {0}}}}},
            {"nodes", {{{"mesh", 0}}}}};
  b.Into(j);
  const int view = j["accessors"][compressed]["bufferView"];
  const size_t points = mesh->num_points();
  j["accessors"] = {{{"componentType", kComponentFloat}, {"count", points}, {"type", "VEC3"}},
                    {{"componentType", kComponentFloat}, {"count", points}, {"type", "VEC2"}},
                    {{"componentType", kComponentUint}, {"count", g.indices.size()}, {"type", "SCALAR"}}};
  const Json draco = {{"bufferView", view},
                      {"attributes", {{"POSITION", mesh->attribute(position)->unique_id()}, {"TEXCOORD_0", mesh->attribute(uv)->unique_id()}}}};
  j["meshes"] = {
      {{"primitives",
        {{{"attributes", {{"POSITION", 0}, {"TEXCOORD_0", 1}}}, {"indices", 2}, {"extensions", {{"KHR_draco_mesh_compression", draco}}}}}}}};
  const LoadedScene s = LoadGltfScene(WriteAsset(dir / "draco.gltf", j));
  EXPECT_TRUE(s.warnings.empty()) << s.warnings[0];
  ExpectGrid(s.scene, n, "draco");
  for (size_t k = 0; k < s.scene.positions.size(); ++k) {  // each vertex kept its own UV
    EXPECT_NEAR(s.scene.uvs[k].x, s.scene.positions[k].x / n, 1e-3) << "vertex " << k;
    EXPECT_NEAR(s.scene.uvs[k].y, s.scene.positions[k].z / n, 1e-3) << "vertex " << k;
  }
  // Bytes that are not Draco's are refused with Draco's word.
  j["buffers"][0]["uri"] = "data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAA";
  j["buffers"][0]["byteLength"] = 30;
  j["bufferViews"][view]["byteOffset"] = 0;
  j["bufferViews"][view]["byteLength"] = 30;
  const std::string e = CompressedLoadError(WriteAsset(dir / "broken.gltf", j));
  EXPECT_NE(e.find("KHR_draco_mesh_compression: Draco cannot decode it"), std::string::npos) << e;
}

}  // namespace
}  // namespace probebake
