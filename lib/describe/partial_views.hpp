#pragma once
// Training on partial views of the captures (`ccvfh-describe --partial-views K`): a capture on a
// turntable is seen whole, an object on a cluttered table is partly hidden by its neighbours and
// the table's edge. Issue 14's study (docs/scenes.md) found that a model trained on scene objects
// closes most of the capture-to-scene gap; these views bring some of that into the captures.
#include <string>
#include <vector>

#include "describe/batch.hpp"
#include "io/cloud_io.hpp"

namespace ccvfh::describe {

// View k >= 1 of a cloud: the points beyond a cut across its left, right or lower part in the
// camera's image set to NaN (so a pixel grid stays one), as a neighbour standing in front would
// hide them. The side and the share cut (15 to 45 % of the object's extent across that side) come
// from std::mt19937_64 seeded with FNV-1a of `key`, so every run and every shard draws the same.
io::LoadedCloud partialView(const io::LoadedCloud& cloud, const std::string& key);

// The key that draws an item's view: the names of its file and of the folder that holds it,
// then #view<k> ("apple_1/apple_1_1_1.pcd#view1", "scene_003/object_000.pcd#view2"). Not the id,
// which holds the path as given: the same captures in another folder must get the same views,
// or the figures of a training set would change with where it lies.
std::string partialViewKey(const DescribeItem& item);

// Each item followed by `views` items of its partial views: id <id>#view<k>, the same file and
// label, `view` = k (describeAll cuts them).
std::vector<DescribeItem> withPartialViews(const std::vector<DescribeItem>& items, int views);

}  // namespace ccvfh::describe
