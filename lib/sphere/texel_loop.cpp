#include "probebake/sphere/texel_loop.h"

#include <tbb/parallel_for.h>

namespace probebake {

void ForEachMapRow(int faces, int height, const std::function<void(int face, int j)>& row) {
  tbb::parallel_for(0, faces * height, [&](int r) { row(r / height, r % height); });
}

}  // namespace probebake
