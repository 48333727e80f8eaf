#include "matched_segments.hpp"

#include <map>

#include "evaluate/segment_truth.hpp"

namespace ccvfh::tools {

std::size_t keepMatchedSegments(std::vector<describe::DescribeItem>& items, const std::vector<std::string>& truth_csvs) {
  std::map<std::string, std::string> label_of;
  for (const auto& csv : truth_csvs)
    for (const auto& t : evaluate::readSegmentTruth(csv))
      if (!t.label.empty()) label_of[t.id] = t.label;
  std::vector<describe::DescribeItem> kept;
  for (auto& item : items) {
    const auto it = label_of.find(item.id);
    if (it == label_of.end()) continue;
    item.label = it->second;
    kept.push_back(std::move(item));
  }
  const std::size_t dropped = items.size() - kept.size();
  items = std::move(kept);
  return dropped;
}

}  // namespace ccvfh::tools
