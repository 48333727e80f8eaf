#include "describe/partial_views.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "io/content_hash.hpp"
#include "io/finite_point.hpp"

namespace ccvfh::describe {

io::LoadedCloud partialView(const io::LoadedCloud& cloud, const std::string& key) {
  io::LoadedCloud out = cloud;
  out.cloud.reset(new io::Cloud(*cloud.cloud));
  auto& pts = out.cloud->points;
  float x0 = std::numeric_limits<float>::max(), x1 = -x0, y0 = x0, y1 = -x0;
  for (const auto& p : pts) {
    if (!io::finitePoint(p)) continue;
    x0 = std::min(x0, p.x), x1 = std::max(x1, p.x), y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
  }
  if (x0 > x1) return out;  // no finite point: nothing to cut
  std::mt19937_64 rng(io::fnv1a64(key.data(), key.size()));
  const int side = static_cast<int>(rng() % 3);  // 0 left, 1 right, 2 the lower part (y points down)
  const double share = 0.15 + 0.30 * std::uniform_real_distribution<double>(0.0, 1.0)(rng);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::size_t finite = 0;
  for (auto& p : pts) {
    if (!io::finitePoint(p)) continue;
    const bool cut = side == 0   ? p.x < x0 + share * (x1 - x0)
                     : side == 1 ? p.x > x1 - share * (x1 - x0)
                                 : p.y > y1 - share * (y1 - y0);
    if (cut) p.x = p.y = p.z = nan;
    else ++finite;
  }
  out.finite_points = finite;
  return out;
}

std::string partialViewKey(const DescribeItem& item) {
  return (item.file.parent_path().filename() / item.file.filename()).generic_string() + "#view" +
         std::to_string(item.view);
}

std::vector<DescribeItem> withPartialViews(const std::vector<DescribeItem>& items, int views) {
  std::vector<DescribeItem> out;
  out.reserve(items.size() * static_cast<std::size_t>(1 + std::max(views, 0)));
  for (const auto& it : items) {
    out.push_back(it);
    for (int k = 1; k <= views; ++k) {
      DescribeItem v = it;
      v.id = it.id + "#view" + std::to_string(k);
      v.view = k;
      out.push_back(std::move(v));
    }
  }
  return out;
}

}  // namespace ccvfh::describe
