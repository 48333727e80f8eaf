#pragma once
// The colour of a part as a whole, for the rules that ask whether two parts are of one material.
#include <vector>

#include <Eigen/Core>

#include "io/cloud_io.hpp"

namespace ccvfh::segment {

// Parts of one object are of one material: the inside and the outside of a bowl, a bottle and its
// handle. Their mean chromaticity (below) differs by at most 0.031 on the mOSD bowls, while two
// objects that meet in the image differ by 0.074 (mOSD learn6) to 0.63 (Washington table_1's mug
// and cap); 0.05 lies between.
constexpr float kOneMaterialChroma = 0.05f;
// Two surfaces of one object can differ more (another face, another part of a print): the two ends
// of one occluded object differ by at most 0.105 in mean chromaticity over mOSD learn's occluded
// group (learn31), 0.058 over Washington table_1, while two boxes side by side behind a nearer
// object (mOSD test57 and test58) differ by 0.145-0.198; 0.125 lies between. Beyond it, two
// surfaces cannot be one object's.
constexpr float kOneObjectChroma = 0.125f;

// Mean chromaticity (r and g over r + g + b, summed over the part, so that dark pixels weigh
// little): it does not move with the shading that darkens a bowl's inside or an occluded box's
// far end. A black part gives (1/3, 1/3).
Eigen::Vector2f meanChromaticity(const io::Cloud& cloud, const std::vector<int>& part);

}  // namespace ccvfh::segment
