#pragma once
// Labelled tabletop scenes with the Table II objects (the paper's 150 real scenes):
// DIR/scene_NNN.pcd (organised 640x480 XYZRGB, optical frame, NaN = no return),
// DIR/scene_NNN_labels.pcd (mOSD labels: 0 no return, 1 table, 10 k for object k >= 2),
// DIR/scene_NNN.json (camera, table, objects with their true and visible centroids), DIR/scenes.json.
// With `isolate`, scene_NNN_kK.* instead: object k of scene NNN alone.
#include <cstdint>
#include <vector>

#include <nlohmann/json.hpp>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include "io/progress.hpp"
#include "synth/synth_options.hpp"

namespace ccvfh::synth {

struct SceneResult {
  pcl::PointCloud<pcl::PointXYZRGB> cloud;
  pcl::PointCloud<pcl::Label> labels;
  nlohmann::json description;   // the scene_NNN.json content (file names filled in)
};

// One scene; a pure function of (seed, index).
SceneResult renderScene(const SceneSetOptions& options, int index);

// Scene `index` once per object, that object alone on the table (the others taken away; same
// camera, light, table and pose; named scene_NNN_kK): the scene's objects without occlusion.
std::vector<SceneResult> renderIsolatedObjects(const SceneSetOptions& options, int index);

struct SceneSetSummary { int scenes = 0, objects = 0; };

SceneSetSummary generateScenes(const SceneSetOptions& options, const io::ProgressCallback& progress = {});

}  // namespace ccvfh::synth
