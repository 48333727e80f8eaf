#include "segment/footprint_polygon.hpp"

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

namespace footprint_polygon_test {
using ccvfh::segment::convexHull;
using ccvfh::segment::countCovered;
using ccvfh::segment::simplifyPolygon;
using V = Eigen::Vector2f;

double signedArea(const std::vector<V>& p) {
  double a = 0;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const V& s = p[k];
    const V& t = p[(k + 1) % p.size()];
    a += static_cast<double>(s.x()) * t.y() - static_cast<double>(t.x()) * s.y();
  }
  return a / 2;
}

bool hasVertex(const std::vector<V>& p, const V& v) {
  return std::any_of(p.begin(), p.end(), [&](const V& q) { return (q - v).norm() < 1e-6f; });
}

TEST(FootprintPolygon, HullKeepsTheCornersCounterClockwiseWithoutRepeatingTheFirst) {
  std::vector<V> pts{{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0.5f, 0.5f}, {0.2f, 0.7f}, {0.5f, 0}};
  const auto hull = convexHull(pts);
  ASSERT_EQ(hull.size(), 4u);  // the interior points and the one on an edge are not vertices
  for (const V& c : {V(0, 0), V(1, 0), V(1, 1), V(0, 1)}) EXPECT_TRUE(hasVertex(hull, c));
  EXPECT_NEAR(signedArea(hull), 1.0, 1e-6);  // positive: counter-clockwise
  EXPECT_TRUE(convexHull({}).empty());
  const auto line = convexHull({{1, 1}, {0, 0}, {2, 2}});  // collinear: no polygon, its two ends
  ASSERT_EQ(line.size(), 2u);
  EXPECT_TRUE(hasVertex(line, V(0, 0)) && hasVertex(line, V(2, 2)));
}

// The hull drops points inside the polygon of its extreme points before sorting (Akl-Toussaint):
// it must still return every vertex, in the order the outline alone gives.
TEST(FootprintPolygon, HullOfThousandsOfPointsIsTheHullOfTheirOutline) {
  std::vector<V> outline;
  for (int k = 0; k < 72; ++k) {  // 5 degree steps: no vertex is one of the eight extremes' polygon only
    const float a = static_cast<float>(k) * 5.0f * 3.14159265f / 180.0f;
    outline.emplace_back(2.0f + std::cos(a), -1.0f + 0.5f * std::sin(a));
  }
  std::vector<V> all = outline;
  for (int k = 0; k < 5000; ++k) {  // a golden-angle spiral strictly inside
    const float r = 0.99f * std::sqrt((k + 0.5f) / 5000.0f), a = 2.39996323f * static_cast<float>(k);
    all.emplace_back(2.0f + r * std::cos(a), -1.0f + 0.5f * r * std::sin(a));
  }
  std::rotate(all.begin(), all.begin() + 2500, all.end());  // the outline in the middle of the input
  const auto expected = convexHull(outline);
  const auto hull = convexHull(all);
  ASSERT_EQ(expected.size(), 72u);
  ASSERT_EQ(hull.size(), expected.size());
  for (std::size_t k = 0; k < hull.size(); ++k) EXPECT_EQ(hull[k], expected[k]) << "vertex " << k;
  // Ties among the extremes (a square's sides full of points) leave its four corners.
  std::vector<V> square;
  for (int i = 0; i <= 40; ++i)
    for (int j = 0; j <= 40; ++j) square.emplace_back(0.025f * i, 0.025f * j);
  const auto four = convexHull(square);
  ASSERT_EQ(four.size(), 4u);
  for (const V& c : {V(0, 0), V(1, 0), V(1, 1), V(0, 1)}) EXPECT_TRUE(hasVertex(four, c));
}

TEST(FootprintPolygon, SimplifyDropsOnlyVerticesWithinTheTolerance) {
  // A square with a 2 mm bump on one side and a 5 cm one on another.
  const std::vector<V> poly{{0, 0}, {0.5f, -0.002f}, {1, 0}, {1.05f, 0.5f}, {1, 1}, {0, 1}};
  const auto simple = simplifyPolygon(poly, 0.005);
  EXPECT_FALSE(hasVertex(simple, V(0.5f, -0.002f)));
  EXPECT_TRUE(hasVertex(simple, V(1.05f, 0.5f)));
  EXPECT_EQ(simple.size(), 5u);
  // Nothing left to drop, or too little left: the polygon comes back as given.
  const std::vector<V> triangle{{0, 0}, {1, 0}, {0, 1}};
  EXPECT_EQ(simplifyPolygon(triangle, 10.0).size(), 3u);
}

TEST(FootprintPolygon, CountsPointsInsideAndOnTheBoundaryInEitherOrientation) {
  const std::vector<V> ccw{{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  std::vector<V> cw(ccw.rbegin(), ccw.rend());
  const std::vector<V> pts{{0.5f, 0.5f}, {1, 0.5f}, {0, 0}, {1.01f, 0.5f}, {-0.5f, 2}};
  EXPECT_EQ(countCovered(pts, ccw), 3u);
  EXPECT_EQ(countCovered(pts, cw), 3u);
  EXPECT_EQ(countCovered(pts, {{0, 0}, {1, 1}}), 0u);  // not a polygon
}

}  // namespace footprint_polygon_test
