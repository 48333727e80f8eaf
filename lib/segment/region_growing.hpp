#pragma once
// Region growing on the pixel grid: the parts that neighbouring pixels link into, a link being cut
// at a depth jump, at a concave crease with an up-facing side, or between two objects' colours at
// an upright crease or where the normals cannot judge the link, and along the rest of a colour
// edge that such cuts mark along half of its links or more; and, of any colours, at an upright
// crease where the surface does not bend on beyond it.
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "io/cloud_io.hpp"
#include "segment/pixel_normals.hpp"

namespace ccvfh::segment {

struct LinkOptions {
  float cluster_tolerance = 0.02f;  // at 1 m; grows with Kinect noise farther away
  float concave_cos = 0.94f;        // cos of the crease angle above which a concave link is cut
  int offset = 4;                   // normals compared this many pixels either side of a link
  // A link also crosses up to this many pixels without depth when the points either side are
  // within the link tolerance: shiny and dark surfaces (a soda can, a black stripe) return no
  // depth in places, and 4-neighbour links alone then cut one object in two along the hole.
  // Washington Scenes frames 1-62: 3 more soda cans found; mOSD learn: one more object. Such a
  // link, and one with no normal on a side, has no crease test: it is not made between two
  // objects' colours (pixelsOfTwoObjects, across a hole read `offset` pixels beyond its ends), the
  // two ends of one surface across its hole being of one.
  int max_hole = 10;
  // Creases where one side faces up (within 15 degrees of the support normal) are cut: an object
  // rests on another's upward face. A crease between side faces is cut where the pixels either
  // side could not be one object's (pixelsOfTwoObjects), and, whatever their colours, where the
  // surface does not bend on concavely beyond the crease on either side: two convex objects side
  // by side in contact meet where their surfaces end, while a bowl's or a mug's inside, a bottle's
  // grip, a handle's root or a lid's lip curve on. A piece that only such a shape cut sets apart
  // must be three objects large (connectedParts). Zero: no support plane known, no crease is cut.
  Eigen::Vector3f support_normal = Eigen::Vector3f::Zero();
  // Fewest pixels of an object (--min-cluster-size): a cut between two colours that would leave
  // a smaller piece is not made (connectedParts).
  std::size_t min_part = 300;
};

// Whether two pixels' chromaticities (r, g over r + g + b) differ by the one-object bound
// (kOneObjectChroma) or more, both being bright enough (r + g + b >= 90) to tell.
bool pixelsOfTwoObjects(const pcl::PointXYZRGB& a, const pcl::PointXYZRGB& b);

// Largest distance two neighbouring pixels may be apart and still be one surface, at depth z.
float linkTolerance(const LinkOptions& opt, float z);

// Connected components of the `keep` pixels over 4-neighbour links that are neither a depth jump
// nor a concave crease (and over holes, see LinkOptions::max_hole), nor, where no normal judges
// them, between two objects' colours. A colour edge that such cuts mark along half of its links or
// more is cut along the rest too, where the normals find it smooth (objects in flush contact); one
// that they mark less is one object's print. Components in first-pixel order;
// indices ascending within each. A piece smaller than LinkOptions::min_part that only a cut between
// two colours set apart goes back across it, to the part nearest its mean chromaticity; so does a
// piece smaller than three times that which only cuts by shape set apart.
// `creases` (optional) receives the pixel pairs whose link was cut at a crease or between two colours.
// `rows` (optional): `normals` is still being computed on another thread; each row's links wait
// for the normals they compare.
// `colour_edges` (optional) receives the smooth links cut because the colour edge they lie on was
// judged two objects' (step 5 asks whether each side could be an object of its own,
// rejoinStandingParts).
// `shape_edges` (optional) receives the links cut by shape alone (step 5 asks whether a piece they
// set apart is held up by anything, rejoinStandingParts).
std::vector<std::vector<int>> connectedParts(const io::Cloud& cloud, const std::vector<char>& keep,
                                             const NormalImage& normals, const LinkOptions& opt,
                                             std::vector<std::pair<int, int>>* creases = nullptr,
                                             const NormalRows* rows = nullptr,
                                             std::vector<std::pair<int, int>>* colour_edges = nullptr,
                                             std::vector<std::pair<int, int>>* shape_edges = nullptr);

}  // namespace ccvfh::segment
