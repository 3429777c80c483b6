#pragma once
// The one "for each texel of a map" loop: every row of every face in parallel, each row's texels in
// order on one thread. A texel's result must depend only on its own inputs (or a row's on its
// own), so that the output is the same bits for any thread count.
#include <functional>

namespace probebake {

// Calls row(face, j) once for each of the faces × height rows, rows in parallel.
void ForEachMapRow(int faces, int height, const std::function<void(int face, int j)>& row);

// Calls texel(face, i, j) once for each texel of a faces × (width × height) map.
template <class Texel>
void ForEachTexel(int faces, int width, int height, Texel&& texel) {
  ForEachMapRow(faces, height, [&](int face, int j) {
    for (int i = 0; i < width; ++i) texel(face, i, j);
  });
}

}  // namespace probebake
