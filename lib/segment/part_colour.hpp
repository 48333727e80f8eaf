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

// Mean chromaticity (r and g over r + g + b, summed over the part, so that dark pixels weigh
// little): it does not move with the shading that darkens a bowl's inside or an occluded box's
// far end. A black part gives (1/3, 1/3).
Eigen::Vector2f meanChromaticity(const io::Cloud& cloud, const std::vector<int>& part);

}  // namespace ccvfh::segment
