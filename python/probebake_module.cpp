// `import probebake`: the SH tools and readers for the batch scripts users write, on numpy arrays.
// Directions, frames, basis and units are CONVENTIONS.md's (glTF frame, +Y up; real orthonormal SH
// without the Condon–Shortley phase, i = l(l+1)+m; raw coefficients L_i = ∫ L Y_i dω in nits).
// Coefficient arrays are float64 of shape (coeffs, 3): RGB per coefficient.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <probebake/runtime/error.h>
#include <probebake/runtime/probe_file.h>

#include <cstring>

#include "probebake/core/error.h"
#include "probebake/formats/env_map_file.h"
#include "probebake/sh/coeffs.h"
#include "probebake/sh/projection.h"
#include "probebake/sh/rotation.h"
#include "probebake/sphere/env_map.h"
#include "probebake/sphere/latlong.h"

namespace py = pybind11;

namespace probebake {
namespace {

using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

ShCoeffs CoeffsFromArray(const Array& a) {
  if (a.ndim() != 2 || a.shape(1) != 3 || !IsShCoeffCount(int(a.shape(0))))
    throw py::value_error("SH coefficients must be an array of shape (4|9|16, 3)");
  ShCoeffs sh;
  sh.count = int(a.shape(0));
  const auto r = a.unchecked<2>();
  for (int i = 0; i < sh.count; ++i)
    for (int ch = 0; ch < 3; ++ch) sh.c[i][ch] = r(i, ch);
  return sh;
}

Array ArrayFromCoeffs(const ShCoeffs& sh) {
  Array out({py::ssize_t(sh.count), py::ssize_t(3)});
  auto w = out.mutable_unchecked<2>();
  for (int i = 0; i < sh.count; ++i)
    for (int ch = 0; ch < 3; ++ch) w(i, ch) = sh.c[i][ch];
  return out;
}

// (H, W, 3 or 4) lat-long radiance → raw coefficients, each texel weighted by its solid angle.
Array ProjectSh(const Array& image, int coeffs) {
  if (!IsShCoeffCount(coeffs)) throw py::value_error("coeffs must be 4, 9 or 16");
  if (image.ndim() != 3 || (image.shape(2) != 3 && image.shape(2) != 4) || image.shape(0) < 1 || image.shape(1) < 1)
    throw py::value_error("the image must be a lat-long array of shape (height, width, 3 or 4)");
  const int h = int(image.shape(0)), w = int(image.shape(1)), c = int(image.shape(2));
  EnvMap map;
  map.layout = Layout::LatLong;
  map.faces.emplace_back(w, h);
  const auto r = image.unchecked<3>();
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      float* t = map.faces[0].Texel(x, y);
      for (int ch = 0; ch < 3; ++ch) t[ch] = float(r(y, x, ch));
      t[3] = c == 4 ? float(r(y, x, 3)) : 1.0f;
    }
  return ArrayFromCoeffs(ProjectEnvMap(map, coeffs));
}

// Raw coefficients → the (H, W, 3) lat-long radiance Σ L_i Y_i(d) at each texel centre.
Array ReconstructSh(const Array& coeffs, int width, int height) {
  if (width < 1 || height < 1 || width > 65536 || height > 65536) throw py::value_error("width and height must be 1 to 65536");
  const ShCoeffs sh = CoeffsFromArray(coeffs);
  Array out({py::ssize_t(height), py::ssize_t(width), py::ssize_t(3)});
  auto w = out.mutable_unchecked<3>();
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const ShRgb v = EvaluateSh(sh, LatLongToDirection({(x + 0.5) / width, (y + 0.5) / height}));
      for (int ch = 0; ch < 3; ++ch) w(y, x, ch) = v[ch];
    }
  return out;
}

// Evaluate at (N, 3) directions: radiance, or with irradiance=True E(n) = Σ Â_l L_i Y_i(n).
Array EvaluateShAt(const Array& coeffs, const Array& directions, bool irradiance) {
  const ShCoeffs sh = irradiance ? RadianceToIrradiance(CoeffsFromArray(coeffs)) : CoeffsFromArray(coeffs);
  if (directions.ndim() != 2 || directions.shape(1) != 3) throw py::value_error("directions must be an array of shape (N, 3)");
  const auto d = directions.unchecked<2>();
  Array out({directions.shape(0), py::ssize_t(3)});
  auto w = out.mutable_unchecked<2>();
  for (py::ssize_t k = 0; k < directions.shape(0); ++k) {
    const Vec3 v(d(k, 0), d(k, 1), d(k, 2));
    if (!(glm::length(v) > 0)) throw py::value_error("direction " + std::to_string(k) + " is zero or not finite");
    const ShRgb e = EvaluateSh(sh, glm::normalize(v));
    for (int ch = 0; ch < 3; ++ch) w(k, ch) = e[ch];
  }
  return out;
}

// The coefficients of the map turned by the 3×3 rotation R (rows as numpy gives them): the new map
// is g(d) = f(Rᵀ d).
Array RotateShArray(const Array& coeffs, const Array& rotation) {
  if (rotation.ndim() != 2 || rotation.shape(0) != 3 || rotation.shape(1) != 3) throw py::value_error("rotation must be a 3x3 array");
  const auto r = rotation.unchecked<2>();
  Mat3 m;
  for (int row = 0; row < 3; ++row)
    for (int col = 0; col < 3; ++col) m[col][row] = r(row, col);  // glm is column-major
  const Mat3 check = glm::transpose(m) * m;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b)
      if (std::abs(check[a][b] - (a == b ? 1.0 : 0.0)) > 1e-6 || glm::determinant(m) < 0)
        throw py::value_error("rotation must be a proper rotation matrix (orthonormal, determinant +1)");
  return ArrayFromCoeffs(RotateSh(CoeffsFromArray(coeffs), m));
}

// A probe file through the runtime library: a dict of numpy arrays and the sets' descriptions.
py::dict ReadProbes(const std::string& path) {
  const runtime::ProbeFile file = runtime::ProbeFile::Read(path);
  const py::ssize_t n = py::ssize_t(file.ProbeCount()), c = file.Coeffs();
  Array stored({n, c, py::ssize_t(3)}), raw({n, c, py::ssize_t(3)}), position({n, py::ssize_t(3)});
  py::array_t<bool> valid(n), filled(n), relocated(n);
  auto s = stored.mutable_unchecked<3>(), r = raw.mutable_unchecked<3>();
  auto p = position.mutable_unchecked<2>();
  auto v = valid.mutable_unchecked<1>(), f = filled.mutable_unchecked<1>(), rl = relocated.mutable_unchecked<1>();
  for (py::ssize_t k = 0; k < n; ++k) {
    const runtime::ShCoeffs a = file.Stored(size_t(k)), b = file.Raw(size_t(k));
    for (py::ssize_t i = 0; i < c; ++i)
      for (int ch = 0; ch < 3; ++ch) {
        s(k, i, ch) = a.c[size_t(i)][ch];
        r(k, i, ch) = b.c[size_t(i)][ch];
      }
    const runtime::ProbeInfo& info = file.Probes()[size_t(k)];
    for (int a3 = 0; a3 < 3; ++a3) p(k, a3) = info.position[a3];
    v(k) = info.valid;
    f(k) = info.filled;
    rl(k) = info.relocated;
  }
  py::list sets;
  for (const runtime::ProbeSetInfo& set : file.Sets()) {
    py::dict d;
    d["name"] = set.name;
    d["kind"] = set.kind == runtime::ProbeSetInfo::Kind::Grid ? "grid" : set.kind == runtime::ProbeSetInfo::Kind::Adaptive ? "adaptive" : "points";
    d["first"] = set.first;
    d["count"] = set.count;
    if (set.kind == runtime::ProbeSetInfo::Kind::Grid) {
      d["min"] = set.min;
      d["max"] = set.max;
      d["counts"] = set.counts;
    }
    if (set.kind == runtime::ProbeSetInfo::Kind::Adaptive) {  // the indirection grid (probebake-probes(5), "Adaptive sets")
      const runtime::AdaptiveIndirection& a = set.adaptive;
      d["min"] = a.min;
      d["max"] = a.max;
      d["cells"] = a.cells;
      d["subdivision"] = a.subdivision;
      d["max_level"] = a.maxLevel;
      py::array_t<uint8_t> level(py::ssize_t(a.level.size()));
      py::array_t<uint32_t> first(py::ssize_t(a.first.size()));
      std::memcpy(level.mutable_data(), a.level.data(), a.level.size());
      std::memcpy(first.mutable_data(), a.first.data(), a.first.size() * sizeof(uint32_t));
      d["cell_level"] = level;  // per indirection cell, i fastest, then j, then k
      d["cell_first"] = first;
    }
    sets.append(d);
  }
  py::dict out;
  out["coeffs"] = file.Coeffs();
  out["convention"] = runtime::ConventionName(file.Convention());
  out["sets"] = sets;
  out["stored"] = stored;
  out["raw"] = raw;
  out["position"] = position;
  out["valid"] = valid;
  out["filled"] = filled;
  out["relocated"] = relocated;
  return out;
}

// The raw coefficients of set `set` at (N, 3) points, by the runtime's sampler (a grid's
// trilinear blend, an adaptive set's brick blend after one indirection fetch): (N, coeffs, 3).
Array SampleProbes(const std::string& path, size_t set, const py::array_t<double, py::array::c_style | py::array::forcecast>& points) {
  const runtime::ProbeFile file = runtime::ProbeFile::Read(path);
  if (set >= file.Sets().size())
    throw py::value_error("set " + std::to_string(set) + ": the file has " + std::to_string(file.Sets().size()) + " sets");
  if (points.ndim() != 2 || points.shape(1) != 3) throw py::value_error("points must be an (N, 3) array");
  const py::ssize_t n = points.shape(0), c = file.Coeffs();
  Array out({n, c, py::ssize_t(3)});
  auto o = out.mutable_unchecked<3>();
  auto q = points.unchecked<2>();
  for (py::ssize_t k = 0; k < n; ++k) {
    const runtime::ShCoeffs s = file.Sample(set, {q(k, 0), q(k, 1), q(k, 2)});
    for (py::ssize_t i = 0; i < c; ++i)
      for (int ch = 0; ch < 3; ++ch) o(k, i, ch) = s.c[size_t(i)][ch];
  }
  return out;
}

// An environment map in any layout probebake reads: its layout name and its faces (one, or six
// for a cube in +X −X +Y −Y +Z −Z order), each (H, W, 4) float32 RGBA radiance.
py::dict ReadEnvMapFile(const std::string& path) {
  const LoadedEnvMap loaded = ReadEnvMap(path);
  py::list faces;
  for (const Image& face : loaded.map.faces) {
    py::array_t<float> a({py::ssize_t(face.Height()), py::ssize_t(face.Width()), py::ssize_t(4)});
    std::memcpy(a.mutable_data(), face.Data(), face.TexelCount() * 4 * sizeof(float));
    faces.append(a);
  }
  py::dict out;
  out["layout"] = LayoutName(loaded.map.layout);
  out["faces"] = faces;
  return out;
}

}  // namespace
}  // namespace probebake

PYBIND11_MODULE(probebake, m) {
  using namespace probebake;
  m.doc() = "probebake: SH projection, reconstruction, evaluation and rotation of numpy arrays; probe files and environment maps";
  // Both error types become ValueError-like RuntimeErrors with probebake's one-line message.
  static py::exception<Error> error(m, "Error", PyExc_RuntimeError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const Error& e) {
      error(e.what());
    } catch (const runtime::Error& e) {
      error(e.what());
    }
  });
  m.def("project_sh", &ProjectSh, py::arg("image"), py::arg("coeffs") = 9,
        "Raw SH coefficients (coeffs, 3) of a lat-long radiance array (H, W, 3|4), texels weighted by solid angle.");
  m.def("reconstruct_sh", &ReconstructSh, py::arg("coeffs"), py::arg("width"), py::arg("height"),
        "The lat-long radiance (height, width, 3) of raw coefficients at the texel centres.");
  m.def("evaluate_sh", &EvaluateShAt, py::arg("coeffs"), py::arg("directions"), py::arg("irradiance") = false,
        "Radiance (or with irradiance=True, E(n) = sum A_l L_i Y_i(n)) at (N, 3) directions.");
  m.def("rotate_sh", &RotateShArray, py::arg("coeffs"), py::arg("rotation"),
        "Coefficients of the map turned by the 3x3 rotation R: g(d) = f(R^T d).");
  m.def("read_probes", &ReadProbes, py::arg("path"), "A probe file (NAME.json + NAME.bin) read by the runtime library.");
  m.def("sample_probes", &SampleProbes, py::arg("path"), py::arg("set"), py::arg("points"),
        "Raw coefficients (N, coeffs, 3) of a set of a probe file at (N, 3) points, as the runtime samples them (grids and adaptive sets).");
  m.def("read_env_map", &ReadEnvMapFile, py::arg("path"), "An environment map: {'layout': str, 'faces': [(H, W, 4) float32]}.");
}
