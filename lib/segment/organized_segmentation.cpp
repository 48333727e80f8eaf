// Organised fast path: every step works on the 640x480 pixel grid instead of a k-d tree.
//  1. support plane: RANSAC on a 1/16 grid subsample + least-squares refinement (plane_fit.cpp),
//     with an inlier band that grows with depth like Kinect noise (support_surface.cpp);
//  2. keep what lies above the support plane (and outside every removed plane's band);
//  3. connected components over 4-neighbour pixel links, a link being cut at a depth jump
//     (Euclidean comparator with a depth-dependent tolerance) or at a concave crease (normals
//     from integral images; an object resting on another meets it in a concave crease, while the
//     faces of one box or the side of one can only meet in convex ones) (region_growing.cpp);
//  4. re-join parts of one standing object, split stacks (standing_parts.cpp), and re-join parts
//     of one object that a nearer object split apart (occlusion_merge.cpp);
//  5. when nothing stands on the largest up-facing plane, a plane above it is the support (a
//     small table or a turntable seen against the floor beyond it).
#include <algorithm>
#include <cmath>
#include <future>

#include "segment/methods.hpp"
#include "segment/occlusion_merge.hpp"
#include "segment/pixel_normals.hpp"
#include "segment/region_growing.hpp"
#include "segment/standing_parts.hpp"
#include "segment/support_surface.hpp"

namespace ccvfh::segment {
namespace {

// A part whose lowest points are this close to the support plane stands on it (is not carried by
// another object): 2.5 cm is a few Kinect noise sigmas plus the removed band at tabletop range.
constexpr float kStandingHeight = 0.032f;

// Steps 1-4 on the pixels of `keep` (the ROI, less the bands of the planes already refused as
// the support).
Segmentation segmentOnSupport(const io::Cloud& cloud, const SegmentOptions& opt, const SceneWork& work,
                              std::vector<char> keep) {
  Segmentation seg;
  seg.method = "organized";
  SupportOutline outline;
  seg.planes = removeSupport(cloud, opt, keep, &outline);
  if (!seg.planes.empty()) seg.support = seg.planes.front();

  // Beside the links (SceneWork), the normals are computed on a thread of their own and the links
  // read them some rows behind: the two were a third of segmenting a Washington frame, one after
  // the other on one core.
  NormalImage normals;
  NormalRows rows;
  auto computeAll = [&] { computeNormals(cloud, opt.normal_window, keep, opt.normal_window + 1, normals, rows); };
  std::future<void> normals_job;
  if (work.normals_beside_links) normals_job = std::async(std::launch::async, computeAll);
  else computeAll();
  LinkOptions lo;
  lo.cluster_tolerance = opt.cluster_tolerance;
  lo.concave_cos = std::cos(opt.concave_angle_deg * static_cast<float>(M_PI) / 180.0f);
  lo.offset = opt.normal_window;
  lo.min_part = static_cast<std::size_t>(opt.min_cluster_size);
  if (seg.support) lo.support_normal = seg.support->coefficients.head<3>();
  std::vector<std::pair<int, int>> colour_edges, shape_edges;
  std::vector<std::vector<int>> parts = connectedParts(cloud, keep, normals, lo, nullptr,
                                                       work.normals_beside_links ? &rows : nullptr, &colour_edges,
                                                       &shape_edges);
  if (normals_job.valid()) normals_job.get();
  if (seg.support)
    parts = rejoinStandingParts(cloud, std::move(parts), colour_edges, shape_edges, seg.support->coefficients,
                                kStandingHeight, &normals, opt.normal_window);

  std::vector<std::vector<int>> big;
  for (auto& p : parts)
    if (p.size() >= static_cast<std::size_t>(opt.min_cluster_size)) big.push_back(std::move(p));
  big = partsOnSupport(cloud, std::move(big), outline, opt.cluster_tolerance, kStandingHeight, shape_edges);
  if (opt.merge_occluded) big = mergeOccludedParts(cloud, normals, std::move(big), lo);
  if (seg.support)
    big = splitStacks(cloud, normals, std::move(big), seg.support->coefficients,
                      static_cast<std::size_t>(opt.min_cluster_size));
  std::vector<std::vector<int>> objects;
  for (auto& p : big)
    if (p.size() <= static_cast<std::size_t>(opt.max_cluster_size)) objects.push_back(std::move(p));
  finaliseObjects(cloud, std::move(objects), seg);
  return seg;
}

// Whether any object's lowest points lie within kStandingHeight of the support: what a support
// carries. Taken for the support, a floor seen beyond a table's edge carries nothing; the table and
// its edge, 40 cm and more above the floor, are what is left above it.
bool anythingStands(const io::Cloud& cloud, const Segmentation& seg) {
  for (const auto& o : seg.objects)
    for (int i : o.indices)
      if (heightAbove(seg.support->coefficients, cloud[i]) <= kStandingHeight) return true;
  return false;
}

// Height of `upper`'s point nearest the camera (the foot of the perpendicular from the origin)
// above `lower`: positive when `upper` lies above it.
float heightOfPlaneAbove(const Eigen::Vector4f& upper, const Eigen::Vector4f& lower) {
  const Eigen::Vector3f foot = -upper[3] * upper.head<3>();
  return lower.head<3>().dot(foot) + lower[3];
}

}  // namespace

Segmentation segmentOrganized(const io::Cloud& cloud, const SegmentOptions& opt, const SceneWork& work) {
  const std::size_t n = cloud.size();
  std::vector<char> keep(n, 0);
  std::size_t valid_count = 0;
  for (std::size_t i = 0; i < n; ++i) valid_count += (keep[i] = inRoi(cloud[i], opt));
  if (valid_count == 0) {
    Segmentation seg;
    seg.method = "organized";
    seg.warnings.push_back("no finite point inside the region of interest");
    return seg;
  }
  Segmentation seg = segmentOnSupport(cloud, opt, work, keep);
  // A table seen with the floor beyond it: the floor is the larger plane, and the table, nearer the
  // camera than any floor pixel, lies outside the floor's outline with everything on it (the shared
  // Washington ball frames: nothing was left), or the table's top and its edge are left as objects
  // that stand on nothing (the synthetic cropped scenes). When nothing stands on the support, its
  // band is taken out and the next up-facing plane is the support, if it lies above the refused one
  // (a floor under an empty table must not make the table an object). The refused planes follow
  // the new support's in `planes`. A scene with an object standing on its support is segmented as
  // before.
  if (!seg.support || anythingStands(cloud, seg)) return seg;
  const PlaneModel floor = *seg.support;
  clearPlaneBand(cloud, opt, floor.coefficients, keep);
  Segmentation above = segmentOnSupport(cloud, opt, work, std::move(keep));
  // Only an up-facing plane: where none is left, removeSupport takes the largest wall.
  if (above.objects.empty() || !above.support || !facesUp(above.support->coefficients, opt) ||
      heightOfPlaneAbove(above.support->coefficients, floor.coefficients) <= opt.minHeight("organized"))
    return seg;
  above.planes.push_back(floor);
  return above;
}

}  // namespace ccvfh::segment
