#include "probebake/formats/inside_geometry.h"

#include <algorithm>
#include <map>

namespace probebake {

std::vector<InsideGeometryCulprit> InsideGeometryCulprits(const ProbeBakeResult& result, const std::vector<TriangleSource>& sources) {
  std::map<int32_t, size_t> probes;
  for (const auto& set : result.sets)
    for (const BakedProbe& p : set)
      if (!p.valid && p.backFaceSource >= 0) ++probes[p.backFaceSource];
  std::vector<InsideGeometryCulprit> out;
  out.reserve(probes.size());
  for (const auto& [index, count] : probes) out.push_back({index, size_t(index) < sources.size() ? sources[size_t(index)] : TriangleSource{}, count});
  std::stable_sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.probes > b.probes; });
  return out;
}

std::string SourceText(const TriangleSource& s) {
  auto named = [](const char* kind, const std::string& name, int index) {
    std::string text = kind;
    if (!name.empty()) text += " '" + name + "'";
    if (index >= 0) {  // appended piece by piece: g++ 12 warns falsely (-Wrestrict) on " " + std::string
      text += name.empty() ? " " : " (";
      text += std::to_string(index);
      if (!name.empty()) text += ")";
    }
    return text;
  };
  if (s.meshIndex < 0 && s.mesh.empty()) return "an unnamed mesh";
  return named("mesh", s.mesh, s.meshIndex) + ", placed by " + named("node", s.node, s.nodeIndex);
}

std::string CulpritWarning(const InsideGeometryCulprit& c, size_t invalid) {
  const std::string& name = !c.source.node.empty() ? c.source.node : c.source.mesh;
  const std::string exclude =
      name.empty() ? "by giving its node a name and --exclude that name" : "with --exclude " + name + " (the description's \"exclude\")";
  return std::to_string(c.probes) + " of the " + std::to_string(invalid) +
         " probes inside geometry have most (over half) of their back-face hits on " + SourceText(c.source) +
         ": if it is a single-sided surface around them (a sky dome, a backdrop), leave it out " + exclude +
         ", or make every surface double-sided with --double-sided";
}

}  // namespace probebake
