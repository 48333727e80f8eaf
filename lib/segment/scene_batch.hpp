#pragma once
// Many scenes in one ccvfh-segment call: one process for a whole video or scene folder, as the
// pipeline scripts need (a process per scene spends more time starting than segmenting).
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "io/cloud_io.hpp"
#include "io/progress.hpp"
#include "io/shard.hpp"
#include "segment/segment_options.hpp"

namespace ccvfh::segment {

struct SceneJob {
  std::filesystem::path scene;    // as given
  std::filesystem::path output;   // its segments folder
  std::filesystem::path overlay;  // empty: no overlay PNG
};

// One scene: `output` itself and `overlay` as given (the layout of a single-scene call). Several:
// `output`/<file stem> each, in the order given, and the overlay under `overlay`'s file name in
// each folder. Two scenes with the same stem are an InputError (their folders would collide).
std::vector<SceneJob> sceneJobs(const std::vector<std::filesystem::path>& scenes, const std::filesystem::path& output,
                                const std::filesystem::path& overlay = {});

// The jobs of shard `shard` (`--shard I/N`): a contiguous slice of the jobs sorted by scene path,
// each keeping the output folder the whole list gives it, so that N calls write exactly what
// one call writes. Scene names are unique already (sceneJobs), so no scene is in two slices.
std::vector<SceneJob> shardJobs(std::vector<SceneJob> jobs, const io::Shard& shard);

struct SceneBatchOptions {
  std::size_t jobs = 1;      // worker threads; every output is the same for any value
  bool strict = false;       // a bad scene is an InputError (the first in input order), not a skipped outcome
  io::LoadOptions load;      // camera and depth image of RGB-D inputs
  std::string tool;          // "ccvfh-segment <version>", for segments.json
  void check() const;
};

struct SceneOutcome {
  std::string scene;                  // as given
  std::string error;                  // empty: segmented and written
  std::size_t objects = 0, planes = 0;
  std::string method;                 // the method that ran
  std::vector<std::string> warnings;  // from segmentScene
};

// Whether the jobs' scenes are segmented one at a time (one job, or one worker): then a scene's
// threads have the machine to themselves (SceneWork, and ccvfh-segment's one-frame heap).
bool oneSceneAtATime(const std::vector<SceneJob>& jobs, const SceneBatchOptions& batch);

// Loads, segments and writes every job. A scene that cannot be read or segmented is an outcome
// with its one-line error (strict: an InputError for the first such scene in input order).
std::vector<SceneOutcome> segmentScenes(const std::vector<SceneJob>& jobs, const SegmentOptions& opt,
                                        const SceneBatchOptions& batch, const io::ProgressCallback& progress = {});

}  // namespace ccvfh::segment
