#pragma once
// --max-extent: segments larger than any object the model could know (the window blinds, a wall,
// the table's edge) are not described at all. Describing is the chain's dearest step, and its
// dearest segments are exactly those: on a Washington table_1 frame the blinds and the sill hold
// half of the points of all segments. A segment left out has no prediction, which ccvfh-eval
// end-to-end counts as no claim and ccvfh-grasp does not plan.
#include <cstddef>
#include <vector>

#include "describe/batch.hpp"

namespace ccvfh::tools {

// Drops the segment items (ids <input.path>#<id> of a segments.json) whose axis-aligned box
// (segments.json bbox_min, bbox_max) has a side longer than `max_extent` metres. Other items are
// kept. Returns the number dropped; throws io::InputError on a segments.json without the boxes.
std::size_t dropLargeSegments(std::vector<describe::DescribeItem>& items, double max_extent);

}  // namespace ccvfh::tools
