#pragma once
// --matched: describe only the segments that a label-segments / label-boxes CSV matched to a
// ground-truth object, labelled with its class. A real scene has more unlabelled segments (a
// wall, blinds, a stapler) than labelled ones, and describing them would only be thrown away.
#include <string>
#include <vector>

#include "describe/batch.hpp"

namespace ccvfh::tools {

// Keeps the items whose id has a non-empty label in one of the truth CSVs and gives them that
// label. Returns the number of items dropped.
std::size_t keepMatchedSegments(std::vector<describe::DescribeItem>& items, const std::vector<std::string>& truth_csvs);

}  // namespace ccvfh::tools
