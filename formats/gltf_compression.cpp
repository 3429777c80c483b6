#include "probebake/formats/gltf_compression.h"

#include <tiny_gltf.h>

#include <draco/compression/decode.h>
#include <meshoptimizer.h>

#include <cstring>

#include "probebake/core/error.h"
#include "probebake/formats/input_limits.h"

namespace probebake {
namespace {

[[noreturn]] void Fail(const std::string& path, const std::string& why) { throw Error("cannot read '" + path + "': " + why); }

// The bytes [offset, offset + length) of buffer `index`, bounds-checked.
const unsigned char* BufferBytes(const std::string& path, const tinygltf::Model& model, int index, uint64_t offset, uint64_t length,
                                 const std::string& what) {
  if (index < 0 || size_t(index) >= model.buffers.size()) Fail(path, what + " names buffer " + std::to_string(index) + ", which does not exist");
  const std::vector<unsigned char>& data = model.buffers[index].data;
  if (offset > data.size() || length > data.size() - offset)
    Fail(path, what + " reaches past the end of buffer " + std::to_string(index) + " (" + std::to_string(data.size()) + " bytes)");
  return data.data() + offset;
}

uint64_t Unsigned(const tinygltf::Value& object, const char* key, uint64_t fallback, const std::string& path, const std::string& what) {
  if (!object.Has(key)) return fallback;
  const tinygltf::Value& v = object.Get(key);
  const double x = v.IsNumber() || v.IsInt() ? v.GetNumberAsDouble() : -1.0;
  if (!(x >= 0 && x <= 9.0e15 && x == std::floor(x))) Fail(path, what + ": " + key + " is not a whole number");
  return uint64_t(x);
}

// One EXT_meshopt_compression view decoded into a new buffer, which the view then names.
void DecodeMeshoptView(const std::string& path, tinygltf::Model& model, size_t viewIndex) {
  tinygltf::BufferView& view = model.bufferViews[viewIndex];
  const tinygltf::Value& ext = view.extensions.at("EXT_meshopt_compression");
  const std::string what = "buffer view " + std::to_string(viewIndex) + ", EXT_meshopt_compression";
  const uint64_t offset = Unsigned(ext, "byteOffset", 0, path, what), length = Unsigned(ext, "byteLength", 0, path, what);
  const uint64_t stride = Unsigned(ext, "byteStride", 0, path, what), count = Unsigned(ext, "count", 0, path, what);
  const int buffer = ext.Has("buffer") ? ext.Get("buffer").GetNumberAsInt() : -1;
  const std::string mode = ext.Has("mode") && ext.Get("mode").IsString() ? ext.Get("mode").Get<std::string>() : "";
  const std::string filter = ext.Has("filter") && ext.Get("filter").IsString() ? ext.Get("filter").Get<std::string>() : "NONE";
  const unsigned char* source = BufferBytes(path, model, buffer, offset, length, what);
  const bool attributes = mode == "ATTRIBUTES", triangles = mode == "TRIANGLES", indices = mode == "INDICES";
  if (!attributes && !triangles && !indices) Fail(path, what + ": unknown mode '" + mode + "' (known: ATTRIBUTES, TRIANGLES, INDICES)");
  if (attributes ? (stride == 0 || stride % 4 || stride > 256) : (stride != 2 && stride != 4))
    Fail(path, what + ": byteStride " + std::to_string(stride) + (attributes ? " (must be a multiple of 4 up to 256)" : " (must be 2 or 4)"));
  if (triangles && count % 3) Fail(path, what + ": " + std::to_string(count) + " indices are not whole triangles");
  // The codecs cannot expand data more than 64 times (a vertex block of zeros costs 2 bits per
  // 16 bytes; a triangle at least one byte, an index at least one), so a larger claim is a
  // hostile file, refused before it is allocated.
  if (count > MaxTriangles() * 3 || count * stride > 64 * length + 65536)
    Fail(path, what + ": " + std::to_string(count) + " elements of " + std::to_string(stride) + " bytes cannot come from " + std::to_string(length) +
                   " compressed bytes");
  std::vector<unsigned char> decoded(count * stride);
  int status = 0;
  if (attributes) status = meshopt_decodeVertexBuffer(decoded.data(), count, stride, source, length);
  else if (triangles) status = meshopt_decodeIndexBuffer(decoded.data(), count, stride, source, length);
  else status = meshopt_decodeIndexSequence(decoded.data(), count, stride, source, length);
  if (status != 0) Fail(path, what + ": the compressed data is malformed (meshoptimizer error " + std::to_string(status) + ")");
  if (filter == "OCTAHEDRAL" || filter == "QUATERNION") {
    if (!attributes || (stride != 4 && stride != 8)) Fail(path, what + ": filter " + filter + " needs ATTRIBUTES of 4 or 8 bytes");
    if (filter == "QUATERNION" && stride != 8) Fail(path, what + ": filter QUATERNION needs 8-byte elements");
    (filter == "OCTAHEDRAL" ? meshopt_decodeFilterOct : meshopt_decodeFilterQuat)(decoded.data(), count, stride);
  } else if (filter == "EXPONENTIAL") {
    if (!attributes) Fail(path, what + ": filter EXPONENTIAL needs ATTRIBUTES");
    meshopt_decodeFilterExp(decoded.data(), count, stride);
  } else if (filter != "NONE") {
    Fail(path, what + ": unknown filter '" + filter + "' (known: NONE, OCTAHEDRAL, QUATERNION, EXPONENTIAL)");
  }
  tinygltf::Buffer out;
  out.data = std::move(decoded);
  model.buffers.push_back(std::move(out));
  view.buffer = int(model.buffers.size()) - 1;
  view.byteOffset = 0;
  view.byteLength = count * stride;
  if (attributes) view.byteStride = stride;
  view.extensions.erase("EXT_meshopt_compression");
}

// An accessor of `bytes` (tightly packed `componentType` elements) in a new buffer and view.
int AddAccessor(tinygltf::Model& model, const tinygltf::Accessor& like, std::vector<unsigned char> bytes, int componentType, size_t count) {
  tinygltf::Buffer buffer;
  buffer.data = std::move(bytes);
  tinygltf::BufferView view;
  view.buffer = int(model.buffers.size());
  view.byteLength = buffer.data.size();
  model.buffers.push_back(std::move(buffer));
  model.bufferViews.push_back(view);
  tinygltf::Accessor a = like;
  a.bufferView = int(model.bufferViews.size()) - 1;
  a.byteOffset = 0;
  a.componentType = componentType;
  a.count = count;
  a.sparse = {};
  model.accessors.push_back(a);
  return int(model.accessors.size()) - 1;
}

// A Draco attribute's values converted to the glTF accessor's component type (so that its
// `normalized` keeps its meaning), tightly packed.
template <typename T>
std::vector<unsigned char> AttributeValues(const draco::PointAttribute& a, size_t points, int components) {
  std::vector<unsigned char> out(points * components * sizeof(T));
  std::vector<T> value(static_cast<size_t>(components));
  for (size_t p = 0; p < points; ++p) {
    a.ConvertValue<T>(a.mapped_index(draco::PointIndex(uint32_t(p))), int8_t(components), value.data());
    std::memcpy(&out[p * components * sizeof(T)], value.data(), components * sizeof(T));
  }
  return out;
}

// One KHR_draco_mesh_compression primitive decoded: its attributes and indices become new
// accessors (copies of the ones it declares, so that accessors shared with other primitives
// are left as they are).
void DecodeDracoPrimitive(const std::string& path, tinygltf::Model& model, tinygltf::Primitive& prim, const std::string& what) {
  const tinygltf::Value ext = prim.extensions.at("KHR_draco_mesh_compression");
  const int viewIndex = ext.Has("bufferView") ? ext.Get("bufferView").GetNumberAsInt() : -1;
  if (viewIndex < 0 || size_t(viewIndex) >= model.bufferViews.size())
    Fail(path, what + ": bufferView " + std::to_string(viewIndex) + " does not exist");
  const tinygltf::BufferView& view = model.bufferViews[viewIndex];
  const unsigned char* bytes = BufferBytes(path, model, view.buffer, view.byteOffset, view.byteLength, what);
  draco::DecoderBuffer buffer;
  buffer.Init(reinterpret_cast<const char*>(bytes), view.byteLength);
  draco::Decoder decoder;
  auto decoded = decoder.DecodeMeshFromBuffer(&buffer);
  if (!decoded.ok()) Fail(path, what + ": Draco cannot decode it (" + decoded.status().error_msg_string() + ")");
  const std::unique_ptr<draco::Mesh> mesh = std::move(decoded).value();
  const size_t points = mesh->num_points(), faces = mesh->num_faces();
  if (faces > MaxTriangles() || points > MaxTriangles() * 3)
    Fail(path, what + ": " + std::to_string(faces) + " triangles, more than the limit of " + std::to_string(MaxTriangles()));
  if (!ext.Has("attributes") || !ext.Get("attributes").IsObject()) Fail(path, what + " has no attributes");
  const tinygltf::Value& ids = ext.Get("attributes");
  for (const std::string& name : ids.Keys()) {
    const auto declared = prim.attributes.find(name);
    if (declared == prim.attributes.end()) continue;  // glTF requires the primitive to declare it; Draco's extras are left out
    if (declared->second < 0 || size_t(declared->second) >= model.accessors.size())
      Fail(path, what + ": " + name + " accessor " + std::to_string(declared->second) + " does not exist");
    const tinygltf::Accessor like = model.accessors[declared->second];
    const draco::PointAttribute* a = mesh->GetAttributeByUniqueId(uint32_t(ids.Get(name).GetNumberAsInt()));
    const int components = tinygltf::GetNumComponentsInType(like.type);
    if (!a || components <= 0 || a->num_components() < components)
      Fail(path, what + ": " + name + " is not in the Draco data with " + std::to_string(std::max(components, 0)) + " components");
    std::vector<unsigned char> values;
    switch (like.componentType) {
      case TINYGLTF_COMPONENT_TYPE_BYTE: values = AttributeValues<int8_t>(*a, points, components); break;
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: values = AttributeValues<uint8_t>(*a, points, components); break;
      case TINYGLTF_COMPONENT_TYPE_SHORT: values = AttributeValues<int16_t>(*a, points, components); break;
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: values = AttributeValues<uint16_t>(*a, points, components); break;
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: values = AttributeValues<uint32_t>(*a, points, components); break;
      case TINYGLTF_COMPONENT_TYPE_FLOAT: values = AttributeValues<float>(*a, points, components); break;
      default: Fail(path, what + ": " + name + " has an unknown component type");
    }
    declared->second = AddAccessor(model, like, std::move(values), like.componentType, points);
  }
  std::vector<unsigned char> indices(faces * 3 * 4);
  for (size_t f = 0; f < faces; ++f)
    for (int c = 0; c < 3; ++c) {
      const uint32_t v = mesh->face(draco::FaceIndex(uint32_t(f)))[c].value();
      std::memcpy(&indices[(f * 3 + c) * 4], &v, 4);
    }
  tinygltf::Accessor like;  // the primitive's own was dropped before tinygltf read it
  like.type = TINYGLTF_TYPE_SCALAR;
  prim.indices = AddAccessor(model, like, std::move(indices), TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, faces * 3);
  prim.extensions.erase("KHR_draco_mesh_compression");
}

}  // namespace

bool PrepareCompressedJson(nlohmann::json& j) {
  if (!j.is_object()) return false;
  bool changed = false;
  if (j.contains("meshes") && j["meshes"].is_array())
    for (nlohmann::json& mesh : j["meshes"]) {
      if (!mesh.is_object() || !mesh.contains("primitives") || !mesh["primitives"].is_array()) continue;
      for (nlohmann::json& prim : mesh["primitives"])
        if (prim.is_object() && prim.contains("indices") && prim.contains("extensions") && prim["extensions"].is_object() &&
            prim["extensions"].contains("KHR_draco_mesh_compression")) {
          prim.erase("indices");
          changed = true;
        }
    }
  if (!j.contains("buffers") || !j["buffers"].is_array()) return changed;
  for (nlohmann::json& b : j["buffers"]) {
    if (!b.is_object() || b.contains("uri") || !b.contains("extensions") || !b["extensions"].is_object()) continue;
    const nlohmann::json& ext = b["extensions"];
    for (const char* name : {"EXT_meshopt_compression", "KHR_meshopt_compression"})
      if (ext.contains(name) && ext[name].is_object() && ext[name].value("fallback", false) == true) {
        b["uri"] = "data:application/octet-stream;base64,AAAAAA==";
        b["byteLength"] = 4;
        changed = true;
      }
  }
  return changed;
}

void DecodeCompressedGeometry(const std::string& path, tinygltf::Model& model) {
  for (size_t v = 0; v < model.bufferViews.size(); ++v)
    if (model.bufferViews[v].extensions.count("EXT_meshopt_compression")) DecodeMeshoptView(path, model, v);
  for (size_t m = 0; m < model.meshes.size(); ++m)
    for (size_t p = 0; p < model.meshes[m].primitives.size(); ++p) {
      tinygltf::Primitive& prim = model.meshes[m].primitives[p];
      const bool triangles = prim.mode == -1 || prim.mode == TINYGLTF_MODE_TRIANGLES || prim.mode == TINYGLTF_MODE_TRIANGLE_STRIP ||
                             prim.mode == TINYGLTF_MODE_TRIANGLE_FAN;
      if (triangles && prim.extensions.count("KHR_draco_mesh_compression"))
        DecodeDracoPrimitive(path, model, prim, "mesh " + std::to_string(m) + ", primitive " + std::to_string(p) + ", KHR_draco_mesh_compression");
    }
}

}  // namespace probebake
