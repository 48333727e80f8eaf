#include "segment/footprint_polygon.hpp"

#include <algorithm>
#include <cmath>

#include <boost/geometry.hpp>
#include <boost/geometry/geometries/multi_point.hpp>
#include <boost/geometry/geometries/point_xy.hpp>
#include <boost/geometry/geometries/ring.hpp>

namespace ccvfh::segment {
namespace {

namespace bg = boost::geometry;
using Point = bg::model::d2::point_xy<double>;
using Ring = bg::model::ring<Point, /*clockwise=*/false, /*closed=*/true>;

Ring toRing(const std::vector<Eigen::Vector2f>& polygon) {
  Ring r;
  for (const auto& p : polygon) r.emplace_back(p.x(), p.y());
  if (!polygon.empty()) r.emplace_back(polygon.front().x(), polygon.front().y());
  return r;
}

std::vector<Eigen::Vector2f> fromRing(const Ring& r) {
  std::vector<Eigen::Vector2f> out;
  for (std::size_t k = 0; k + 1 < r.size(); ++k)
    out.emplace_back(static_cast<float>(r[k].x()), static_cast<float>(r[k].y()));
  return out;
}

}  // namespace

std::vector<Eigen::Vector2f> convexHull(const std::vector<Eigen::Vector2f>& points) {
  if (points.empty()) return {};  // Boost.Geometry throws empty_input_exception on none
  bg::model::multi_point<Point> mp;
  mp.reserve(points.size());
  for (const auto& p : points) mp.emplace_back(p.x(), p.y());
  Ring hull;
  bg::convex_hull(mp, hull);
  std::vector<Eigen::Vector2f> out = fromRing(hull);
  // Collinear points span no area: Boost returns the segment there and back, which every caller
  // would take for a polygon; its two ends say what there is.
  if (out.size() >= 3 && !(std::abs(bg::area(hull)) > 0)) {
    const auto farthest = [&](const Eigen::Vector2f& from) {
      return *std::max_element(out.begin(), out.end(), [&](const Eigen::Vector2f& a, const Eigen::Vector2f& b) {
        return (a - from).squaredNorm() < (b - from).squaredNorm();
      });
    };
    const Eigen::Vector2f a = farthest(out.front());
    return {a, farthest(a)};
  }
  return out;
}

std::vector<Eigen::Vector2f> simplifyPolygon(const std::vector<Eigen::Vector2f>& polygon, double tolerance) {
  if (polygon.size() < 3) return polygon;
  Ring simple;
  bg::simplify(toRing(polygon), simple, tolerance);
  std::vector<Eigen::Vector2f> out = fromRing(simple);
  return out.size() >= 3 ? out : polygon;
}

std::size_t countCovered(const std::vector<Eigen::Vector2f>& points, const std::vector<Eigen::Vector2f>& polygon) {
  if (polygon.size() < 3) return 0;
  Ring ring = toRing(polygon);
  bg::correct(ring);  // the orientation the ring type declares, whatever the caller's
  std::size_t n = 0;
  for (const auto& p : points) n += bg::covered_by(Point(p.x(), p.y()), ring);
  return n;
}

}  // namespace ccvfh::segment
