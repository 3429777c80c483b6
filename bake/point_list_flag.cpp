#include "bake/point_list_flag.h"

#include <sstream>
#include <stdexcept>

#include "probebake/core/error.h"
#include "probebake/formats/bake_limits.h"

namespace probebake::cli {

std::vector<Vec3> ParsePointList(const std::string& text) {
  std::vector<Vec3> out;
  std::stringstream in(text);
  std::string point;
  while (std::getline(in, point, ';')) {
    if (point.find_first_not_of(" \t") == std::string::npos) continue;
    std::stringstream ps(point);
    std::string part;
    Vec3 v;
    int n = 0;
    while (std::getline(ps, part, ',')) {
      if (n == 3) throw UsageError("--points '" + point + "': a point has 3 coordinates");
      try {
        size_t used = 0;
        v[n] = std::stod(part, &used);
        if (part.find_first_not_of(" \t", used) != std::string::npos) throw std::invalid_argument(part);
      } catch (const std::exception&) {
        throw UsageError("--points: '" + part + "' is not a number");
      }
      ++n;
    }
    if (n != 3) throw UsageError("--points '" + point + "': a point has 3 coordinates");
    CheckPosition(v, "--points '" + point + "'");
    out.push_back(v);
  }
  if (out.empty()) throw UsageError("--points needs at least one x,y,z");
  return out;
}

}  // namespace probebake::cli
