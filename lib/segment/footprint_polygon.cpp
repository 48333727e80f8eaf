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

// The points that can be hull vertices: all but those strictly inside the polygon of the extreme
// points in eight directions (Akl and Toussaint, "A fast convex hull algorithm", Information
// Processing Letters 7(5), 1978). That polygon's vertices are input points, so whatever lies
// strictly inside it lies strictly inside the hull, and the hull of the rest is the same hull.
// A table's outline is traced through thousands of points, of which a few dozen are left to sort.
bg::model::multi_point<Point> hullCandidates(const std::vector<Eigen::Vector2f>& points) {
  bg::model::multi_point<Point> mp;
  constexpr double dir[8][2] = {{1, 0}, {1, 1}, {0, 1}, {-1, 1}, {-1, 0}, {-1, -1}, {0, -1}, {1, -1}};  // CCW
  std::size_t extreme[8] = {0, 0, 0, 0, 0, 0, 0, 0};
  for (std::size_t k = 1; k < points.size(); ++k)
    for (int d = 0; d < 8; ++d) {
      const auto along = [&](std::size_t i) { return dir[d][0] * points[i].x() + dir[d][1] * points[i].y(); };
      if (along(k) > along(extreme[d])) extreme[d] = k;
    }
  std::vector<Eigen::Vector2d> poly;  // the extremes in angular order: a convex polygon, CCW
  for (std::size_t e : extreme) {
    const Eigen::Vector2d p = points[e].cast<double>();
    if (poly.empty() || p != poly.back()) poly.push_back(p);
  }
  while (poly.size() > 1 && poly.back() == poly.front()) poly.pop_back();
  // Points within this distance of the polygon's boundary are kept: rounding must never drop one
  // that lies on it.
  constexpr double kKeep = 1e-7;
  std::vector<Eigen::Vector2d> edge(poly.size());
  std::vector<double> keep_within(poly.size());
  for (std::size_t k = 0; k < poly.size(); ++k) {
    edge[k] = poly[(k + 1) % poly.size()] - poly[k];
    keep_within[k] = kKeep * edge[k].norm();
  }
  for (const auto& q : points) {
    const Eigen::Vector2d p = q.cast<double>();
    bool inside = poly.size() >= 3;
    for (std::size_t k = 0; k < poly.size() && inside; ++k) {
      const Eigen::Vector2d r = p - poly[k];
      inside = edge[k].x() * r.y() - edge[k].y() * r.x() > keep_within[k];
    }
    if (!inside) mp.emplace_back(p.x(), p.y());
  }
  return mp;
}

}  // namespace

std::vector<Eigen::Vector2f> convexHull(const std::vector<Eigen::Vector2f>& points) {
  if (points.empty()) return {};  // Boost.Geometry throws empty_input_exception on none
  const bg::model::multi_point<Point> mp = hullCandidates(points);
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
