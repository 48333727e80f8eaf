#pragma once
// The colour part without the object's outline (`--color-outline-trim N`, docs/describe.md): the
// points at the edge of an object's image region are where the Kinect's colour and depth disagree
// (registration offset, mixed pixels), so they carry the table's or the background's colour, and
// more of it in cluttered scenes than on a turntable. Issue 14's study, docs/scenes.md.
#include "io/cloud_io.hpp"

namespace ccvfh::describe {

// The finite points of `cloud` at least `pixels` pixels inside the outline of its pixel grid
// (Washington imX/imY, or an organised cloud's columns and rows): the grid's occupied pixels eroded
// `pixels` times with the 8-neighbourhood. All finite points when `pixels` is 0, when the cloud has
// no pixel grid, or when fewer than a quarter of them (or fewer than 20) would be left: a thin
// object keeps its colours rather than losing most of them.
io::Cloud colorInterior(const io::LoadedCloud& cloud, int pixels);

}  // namespace ccvfh::describe
