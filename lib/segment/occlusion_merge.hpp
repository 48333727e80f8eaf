#pragma once
// The merge of parts of one surface that a nearer object cut apart in the image.
#include <vector>

#include "io/cloud_io.hpp"
#include "segment/pixel_normals.hpp"
#include "segment/region_growing.hpp"

namespace ccvfh::segment {

// Joins parts that are one surface interrupted by something in front of it: along image rows and
// columns, part A ends, only nearer (or missing) pixels follow, then part B starts, and the chord
// from A's last to B's first pixel lies in both surfaces' tangent planes (within 20 degrees).
// Needs several such scanlines. Result in first-pixel order.
std::vector<std::vector<int>> mergeOccludedParts(const io::Cloud& cloud, const NormalImage& normals,
                                                 std::vector<std::vector<int>> parts,
                                                 const LinkOptions& opt);

}  // namespace ccvfh::segment
