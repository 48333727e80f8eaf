#include "size_gate.hpp"

#include <algorithm>
#include <map>

#include "io/input_error.hpp"
#include "io/json_file.hpp"

namespace ccvfh::tools {

std::size_t dropLargeSegments(std::vector<describe::DescribeItem>& items, double max_extent) {
  // The largest side of every object of a segments folder, by object file, read once per folder.
  std::map<std::filesystem::path, double> largest_side;
  std::map<std::filesystem::path, bool> read;
  std::vector<describe::DescribeItem> kept;
  for (auto& item : items) {
    const bool segment = item.id.find('#') != std::string::npos && item.view == 0;
    const std::filesystem::path dir = item.file.parent_path(), file = dir / "segments.json";
    if (segment && !read[dir]) {
      read[dir] = true;
      const nlohmann::json j = io::readJsonFile(file);
      for (const auto& o : j.value("objects", nlohmann::json::array())) {
        const auto lo = io::requireKey<std::vector<double>>(o, "bbox_min", file);
        const auto hi = io::requireKey<std::vector<double>>(o, "bbox_max", file);
        if (lo.size() != 3 || hi.size() != 3)
          throw io::InputError(file, "has an object whose bbox_min or bbox_max is not 3 numbers", "re-run ccvfh-segment");
        double side = 0;
        for (int i = 0; i < 3; ++i) side = std::max(side, hi[i] - lo[i]);
        largest_side[dir / io::requireKey<std::string>(o, "file", file)] = side;
      }
    }
    const auto it = largest_side.find(item.file);
    if (segment && it != largest_side.end() && it->second > max_extent) continue;
    kept.push_back(std::move(item));
  }
  const std::size_t dropped = items.size() - kept.size();
  items = std::move(kept);
  return dropped;
}

}  // namespace ccvfh::tools
