#pragma once
// The support surface of the organised path: the plane(s) objects stand on, and which pixels are
// left as candidates for objects once they are gone.
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "io/cloud_io.hpp"
#include "segment/segmentation.hpp"

namespace ccvfh::segment {

// The support's outline seen from above: a convex polygon in plane coordinates (e1, e2).
struct SupportOutline {
  Eigen::Vector3f e1 = Eigen::Vector3f::UnitX(), e2 = Eigen::Vector3f::UnitY();
  std::vector<Eigen::Vector2f> hull;  // counter-clockwise; fewer than 3 vertices: unknown
  Eigen::Vector4f plane = Eigen::Vector4f::Zero();  // the support plane (segmentation.hpp's convention)
  // Signed distance (m) of p's projection from the outline, positive inside; +inf when unknown.
  float insideBy(const Eigen::Vector3f& p) const;
  // Whether the line of sight from the camera (the origin) to p passes over the outline, seen from
  // above (both projected onto the plane): p is seen past the support, or on it. False when unknown.
  bool seenPast(const Eigen::Vector3f& p) const;
};

// Fits up to opt.max_planes planes by RANSAC on a 1/16 pixel-grid subsample with a depth-dependent
// inlier band (plane_fit.hpp), clears every full-resolution inlier from `keep`, and then every
// pixel not more than opt.minHeight() above the first (the support). Returns the planes removed,
// support first; empty when none reached opt.min_plane_inliers. With opt.within_support, `outline`
// receives the support's outline: the convex hull of its sizeable connected inlier regions.
std::vector<PlaneModel> removeSupport(const io::Cloud& cloud, const SegmentOptions& opt, std::vector<char>& keep,
                                      SupportOutline* outline = nullptr);

// Whether `plane` (its coefficients facing the camera) faces up in the image within
// opt.max_support_tilt_deg: a support, where a plane beyond that tilt is a wall.
bool facesUp(const Eigen::Vector4f& plane, const SegmentOptions& opt);

// Clears from `keep` every pixel within the organised path's inlier band of `plane` (as
// removeSupport removes a plane's inliers).
void clearPlaneBand(const io::Cloud& cloud, const SegmentOptions& opt, const Eigen::Vector4f& plane,
                    std::vector<char>& keep);

// The parts that stand on the support: at least a tenth of their points lie, seen from above, within
// its outline (plus 2 cm). Not all: a book or a box may reach beyond the visible table, or cover
// it up to the image border. A part wholly outside stands on something else (a sill, a shelf),
// unless its lowest percentile is less than `standing_height` above the plane and it is not seen
// past the outline (seenPast): then it stands on the table where the table is hidden from view
// (by other objects, or beyond the image border).
// Nor does a part that goes on below the support's plane in 2 % of its columns or more
// (reachesBelowSupport): what is on a table ends at the table top, what stands behind it on the
// floor (a wall, a shelf unit, a cupboard) is seen to go on down past the table's edge.
// Nor do parts that only step 4's shape cut set apart (`shape_edges`, pixel pairs across it:
// connectedParts) from a part that does not stand on the support: they were one surface.
// `tolerance` is the links' (--cluster-tolerance; 6 sigma_z beyond).
std::vector<std::vector<int>> partsOnSupport(const io::Cloud& cloud, std::vector<std::vector<int>> parts,
                                             const SupportOutline& outline, float tolerance, float standing_height,
                                             const std::vector<std::pair<int, int>>& shape_edges = {});

// The share of `part`'s image columns in which its surface, followed down the image from its lowest
// pixel (each pixel within the link tolerance of the one above it and no nearer the camera, as
// down a wall seen from above; the table top stops it, coming nearer or running on its plane),
// reaches 2 cm below `plane` within `max_steps` pixels (a hole or a depth jump ends the walk). 0 for
// an object standing on a table: under its foot is the table top.
float reachesBelowSupport(const io::Cloud& cloud, const std::vector<int>& part, const Eigen::Vector4f& plane,
                          float tolerance, int max_steps);

}  // namespace ccvfh::segment
