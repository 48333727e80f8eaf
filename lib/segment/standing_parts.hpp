#pragma once
// What the support surface says about parts: which touching parts standing on it are one object,
// and where an object carried by another must be cut from it.
#include <cstddef>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "io/cloud_io.hpp"
#include "segment/pixel_normals.hpp"
#include "segment/segment_options.hpp"

namespace ccvfh::segment {

// Re-joins touching parts (within 3 pixels in the image) of one material (mean chromaticity within
// 0.05: two objects that meet in the image are seldom of one colour, the parts of one object are)
// when (a) both stand on the support plane (their lowest percentile is below `standing_height`),
// or neither does and their lowest percentiles are within `standing_height` of each other (both
// carried by one object: a bowl on a box), and they end at the same height (within 1 cm) along a
// boundary of at least 20 pixels: the inside and the outside of one open container end at its rim. (a) is a heuristic; it wrongly joins two
// equally tall objects of one colour, one behind the other, that touch in the image. (a') as (a)
// for the level, and one overhangs the other: along at least 10 pixels the part above in the image is
// nearer by more than 2 cm than the part under it (twice as often as any other vertical contact),
// and its outline seen from above covers 60 % of the lower part's points: a flared rim and the
// wall it hides. (b) with
// `normals`: a part that does not stand on the table and has no up-facing surface (15 degrees) of
// the part it touches just under its lowest points is not carried by it: nothing holds it up but
// that part (a bottle's handle cut off at a depth jump), so it is joined to it, and only to the
// standing part it touches along the most pixels; of any colour when the two were set apart only
// by a colour edge step 4 judged as a whole (`colour_edges`, pixel pairs across it:
// connectedParts): a bottle's cap of another colour. (c) with `normals`: two parts that only
// step 4's shape cut set apart (`shape_edges`), neither standing, are joined unless one is held
// up by the other as in (b): slats of one blind, a lid's band and its top. (d) then, of any colour:
// a standing object (the parts joined so far) that ends 1 cm or more lower than the standing
// object surrounding it most in the image (beyond both ends of half or more of its rows and of its
// columns, within two `normal_window`s: the strips step 4's crease cut leaves), whose outline seen
// from above covers 60 % of it, is part of that object: an open container's floor seen through its
// top.
std::vector<std::vector<int>> rejoinStandingParts(const io::Cloud& cloud, std::vector<std::vector<int>> parts,
                                                  const std::vector<std::pair<int, int>>& colour_edges,
                                                  const std::vector<std::pair<int, int>>& shape_edges,
                                                  const Eigen::Vector4f& support, float standing_height,
                                                  const NormalImage* normals = nullptr,
                                                  int normal_window = SegmentOptions{}.normal_window);

// Splits an object carried by another that the crease test could not separate (faces flush, same
// colour): if a sizeable patch of up-facing pixels (normal within 15 degrees of the support normal)
// lies at a height h well inside the part, with enough points higher than h, the part is split into
// what is at most h (plus noise) above the table and what is higher. h must be at least 1.5 cm
// above the table and 1 cm above the part's own bottom (a lower object, a book lying flat
// included, but not the inside bottom of a bowl). Applied again to the upper piece (a stack of
// three). A carrier less than 4.5 cm thick must show its top: at least 24 % of the part's pixels up
// to h face up, or the part is the lower band of one object's wall beside a ledge (a cap's brim).
std::vector<std::vector<int>> splitStacks(const io::Cloud& cloud, const NormalImage& normals,
                                          std::vector<std::vector<int>> parts, const Eigen::Vector4f& support,
                                          std::size_t min_size);

}  // namespace ccvfh::segment
