#include "segment/scene_batch.hpp"

#include <algorithm>
#include <map>

#include "io/input_error.hpp"
#include "io/parallel_for.hpp"
#include "segment/segmentation.hpp"
#include "segment/overlay_module.hpp"
#include "segment/segments_file.hpp"

namespace ccvfh::segment {
namespace fs = std::filesystem;

std::vector<SceneJob> sceneJobs(const std::vector<fs::path>& scenes, const fs::path& output, const fs::path& overlay) {
  if (scenes.empty()) throw io::InputError("no scene given (pass PCD files or the colour images of RGB-D pairs)");
  if (scenes.size() == 1) return {{scenes.front(), output, overlay}};
  std::vector<SceneJob> jobs;
  std::map<std::string, fs::path> by_name;
  for (const auto& s : scenes) {
    const std::string name = s.stem().string();
    const auto [it, fresh] = by_name.emplace(name, s);
    if (!fresh)
      throw io::InputError(s, "has the same name as " + it->second.string() + " (both would be written to " +
                                  (output / name).string() + ")", "segment them in separate calls");
    jobs.push_back({s, output / name, overlay.empty() ? fs::path() : output / name / overlay.filename()});
  }
  return jobs;
}

std::vector<SceneJob> shardJobs(std::vector<SceneJob> jobs, const io::Shard& shard) {
  std::sort(jobs.begin(), jobs.end(), [](const SceneJob& a, const SceneJob& b) { return a.scene < b.scene; });
  const auto [begin, end] = io::shardRange(jobs.size(), shard);
  return {jobs.begin() + static_cast<std::ptrdiff_t>(begin), jobs.begin() + static_cast<std::ptrdiff_t>(end)};
}

void SceneBatchOptions::check() const {
  if (jobs < 1 || jobs > 256) throw io::InputError("--jobs must be in [1, 256]");
}

bool oneSceneAtATime(const std::vector<SceneJob>& jobs, const SceneBatchOptions& batch) {
  return jobs.size() == 1 || batch.jobs == 1;
}

std::vector<SceneOutcome> segmentScenes(const std::vector<SceneJob>& jobs, const SegmentOptions& opt,
                                        const SceneBatchOptions& batch, const io::ProgressCallback& progress) {
  opt.check();
  batch.check();
  // A missing overlay module stops the batch before anything is written, not after each scene's
  // segments.
  if (std::any_of(jobs.begin(), jobs.end(), [](const SceneJob& j) { return !j.overlay.empty(); })) overlayModule();
  std::vector<SceneOutcome> out(jobs.size());
  SceneWork work;
  work.normals_beside_links = oneSceneAtATime(jobs, batch);
  io::parallelFor(jobs.size(), static_cast<int>(batch.jobs), [&](std::size_t i) {
    SceneOutcome& o = out[i];
    o.scene = jobs[i].scene.string();
    try {
      const io::LoadedCloud loaded = io::loadCloud(jobs[i].scene, batch.load);
      Segmentation seg;
      try {
        seg = segmentScene(*loaded.cloud, opt, work);
      } catch (const io::InputError& e) {
        throw io::InputError(jobs[i].scene, e.what());  // name the file in the one-line message
      }
      const SceneInput input{o.scene, &loaded};
      writeSegmentation(jobs[i].output, input, opt, seg, batch.tool);
      if (!jobs[i].overlay.empty()) overlayModule().write_overlay(jobs[i].overlay, *loaded.cloud, seg, {});
      o.objects = seg.objects.size();
      o.planes = seg.planes.size();
      o.method = seg.method;
      o.warnings = seg.warnings;
    } catch (const io::InputError& e) {
      o.error = e.what();
    }
  }, progress);
  if (batch.strict || jobs.size() == 1)
    for (const auto& o : out)
      if (!o.error.empty()) throw io::InputError(o.error);
  return out;
}

}  // namespace ccvfh::segment
