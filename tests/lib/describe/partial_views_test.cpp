#include "describe/partial_views.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "describe/descriptor.hpp"
#include "test_clouds.hpp"

namespace ccvfh::describe {
namespace partial_views_test {  // named: the unity build puts this file beside the other describe tests
namespace {

std::size_t finiteCount(const io::LoadedCloud& c) {
  std::size_t n = 0;
  for (const auto& p : c.cloud->points) n += std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
  return n;
}

TEST(PartialViews, CutsBetweenFifteenAndFortyFivePercentOfTheExtent) {
  const io::LoadedCloud c = testdata::boxAndCylinder();
  const std::size_t all = finiteCount(c);
  int different = 0;
  for (int k = 1; k <= 12; ++k) {
    const io::LoadedCloud v = partialView(c, "object#view" + std::to_string(k));
    const std::size_t kept = finiteCount(v);
    EXPECT_EQ(v.finite_points, kept);
    EXPECT_EQ(v.cloud->size(), c.cloud->size());  // cut points are NaN: a pixel grid stays one
    EXPECT_LT(kept, all);
    EXPECT_GT(kept, all / 4) << k;  // at most 45 % of the extent, never most of the object
    different += kept != finiteCount(partialView(c, "object#view" + std::to_string(k + 1)));
  }
  EXPECT_GT(different, 6);  // the views differ from one another
  EXPECT_EQ(finiteCount(c), all);  // the input is left alone
}

TEST(PartialViews, SameKeySameView) {
  const io::LoadedCloud c = testdata::boxAndCylinder();
  const io::LoadedCloud a = partialView(c, "x#view1"), b = partialView(c, "x#view1");
  ASSERT_EQ(a.cloud->size(), b.cloud->size());
  for (std::size_t i = 0; i < a.cloud->size(); ++i)
    EXPECT_EQ(std::isfinite(a.cloud->points[i].x), std::isfinite(b.cloud->points[i].x));
  EXPECT_EQ(describeCloud(a, {}), describeCloud(b, {}));
}

TEST(PartialViews, EachItemIsFollowedByItsViews) {
  const std::vector<DescribeItem> items = {{"a.pcd", "a.pcd", "cup"}, {"b.pcd", "b.pcd", "ball"}};
  const auto v = withPartialViews(items, 2);
  ASSERT_EQ(v.size(), 6u);
  EXPECT_EQ(v[0].id, "a.pcd");
  EXPECT_EQ(v[0].view, 0);
  EXPECT_EQ(v[1].id, "a.pcd#view1");
  EXPECT_EQ(v[2].id, "a.pcd#view2");
  EXPECT_EQ(v[2].view, 2);
  EXPECT_EQ(v[2].label, "cup");
  EXPECT_EQ(v[3].id, "b.pcd");
  EXPECT_EQ(withPartialViews(items, 0).size(), 2u);
}

// The same captures copied to another folder get the same views (the key ignores where they lie).
TEST(PartialViews, TheKeyIsTheFileAndItsFolderNotThePath) {
  DescribeItem a{"/data/one/rgbd-dataset/cup/cup_1/cup_1_1_1.pcd", "/data/one/rgbd-dataset/cup/cup_1/cup_1_1_1.pcd#view2", "cup", 2};
  DescribeItem b{"elsewhere/cup_1/cup_1_1_1.pcd", "elsewhere/cup_1/cup_1_1_1.pcd#view2", "cup", 2};
  EXPECT_EQ(partialViewKey(a), "cup_1/cup_1_1_1.pcd#view2");
  EXPECT_EQ(partialViewKey(a), partialViewKey(b));
  b.view = 1;
  EXPECT_NE(partialViewKey(a), partialViewKey(b));
  b.file = "elsewhere/cup_2/cup_1_1_1.pcd";
  b.view = 2;
  EXPECT_NE(partialViewKey(a), partialViewKey(b));
}

}  // namespace
}  // namespace partial_views_test
}  // namespace ccvfh::describe
