#pragma once
// The colour of a part as a whole, for the rules that ask whether two parts are of one material.
#include <vector>

#include <Eigen/Core>

#include "io/cloud_io.hpp"

namespace ccvfh::segment {

// Mean chromaticity (r and g over r + g + b, summed over the part, so that dark pixels weigh
// little): it does not move with the shading that darkens a bowl's inside or an occluded box's
// far end. A black part gives (1/3, 1/3).
Eigen::Vector2f meanChromaticity(const io::Cloud& cloud, const std::vector<int>& part);

}  // namespace ccvfh::segment
