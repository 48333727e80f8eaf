#pragma once
// Ray-cast rendering of a few analytic shapes on a support plane, seen through a model of a
// structured-light Kinect (v1): what the depth and colour images of the real sensor look like.
//
// Depth model, from the literature:
//  - Axial noise: Nguyen, Izadi & Lovell, "Modeling Kinect Sensor Noise for Improved 3D
//    Reconstruction and Tracking", 3DIMPVT 2012, eq. for sigma_z(z, theta):
//      sigma_z = 0.0012 + 0.0019 (z - 0.4)^2 + (0.0001 / sqrt(z)) theta^2 / (pi/2 - theta)^2   [m]
//    (quadratic in depth, as Khoshelham & Elberink 2012 also found). Spatially correlated
//    (the sensor matches 9x9 windows), so part of it is a smooth field on an 8-pixel lattice.
//  - Lateral noise: Nguyen et al. 2012, sigma_L = 0.8 + 0.035 theta / (pi/2 - theta) pixels
//    (applied as a jitter of the ray inside the pixel: silhouettes come out ragged).
//  - Disparity quantisation: Khoshelham & Elberink, "Accuracy and Resolution of Kinect Depth
//    Data for Indoor Mapping Applications", Sensors 12(2), 2012: depth z = f b / d with the
//    disparity d measured in 1/8 pixel, f ~ 580 px, b ~ 7.5 cm, so depth steps grow as z^2
//    (~2.9 mm at 1 m). The driver then reports whole millimetres.
//  - Missing returns: where the IR projector (7.5 cm beside the camera) cannot see the surface
//    (projector shadow), at grazing incidence (the speckle pattern smears; Nguyen et al. show
//    noise exploding past ~70 deg) and at depth discontinuities (mixed pixels are invalidated).
// Colour: Lambert + ambient + weak Blinn-Phong specular in linear light, cast shadows from one
// light, white-balance gains and exposure per capture, 8-bit sRGB with per-channel and luminance
// noise, and a colour-to-depth registration offset of a pixel or two (colour bleeds over edges).
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "synth/shapes.hpp"

namespace ccvfh::synth {

struct Intrinsics {
  // The Washington RGB-D release's constants (x = (imX - 320) * depth / 570.3422).
  double f = 570.3422, cx = 320, cy = 240;
  int width = 640, height = 480;
};

struct CameraPose {
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();  // columns: optical x (right), y (down), z (forward) in world
  Vec3 position = Vec3::Zero();
  // Looking from `eye` at `target`, world z up, with a roll (radians) about the view axis.
  static CameraPose lookAt(const Vec3& eye, const Vec3& target, double roll = 0);
};

struct PlacedShape {
  const Shape* shape = nullptr;
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  // object -> world
  Vec3 translation = Vec3::Zero();
  int id = 1;                                              // >= 1; 0 is the support
};

struct SupportPlane {
  double z = 0;                                // world height of the surface
  double x0 = -1e9, x1 = 1e9, y0 = -1e9, y1 = 1e9;  // extent (world x, y)
  Vec3 hsv_a{30, 0.15, 0.75}, hsv_b{30, 0.2, 0.65};
  double grain = 0;                            // > 0: wood-like stripes along x with this frequency (1/m)
  std::uint64_t seed = 1;
};

struct Lighting {
  Vec3 to_light{0.3, -0.4, 0.85};              // world direction towards a distant light
  double ambient = 0.3, diffuse = 0.75;
  Vec3 white_balance{1, 1, 1};                 // per-channel gains of this capture
  double exposure = 1.0;
};

struct SensorModel {
  double ir_focal = 580.0, baseline = 0.075, subpixel = 8.0;   // Khoshelham & Elberink 2012
  double min_range = 0.5, max_range = 4.0;
  double grazing_start_deg = 68, grazing_end_deg = 86;         // dropout probability ramps 0 -> 1
  double edge_jump = 0.03;                                     // relative depth jump that marks an edge
  double edge_dropout = 0.4;
  double colour_noise = 2.0;                                   // 8-bit levels, plus 1.5 % of the value
  int registration_du = 1, registration_dv = 0;                // colour-to-depth misregistration (px)
  bool noise = true;                                           // false: ideal sensor (tests)
};

struct RenderWindow { int u0 = 0, v0 = 0, u1 = 640, v1 = 480; };

struct RenderedFrame {
  RenderWindow window;
  int width() const { return window.u1 - window.u0; }
  int height() const { return window.v1 - window.v0; }
  std::vector<float> depth;            // measured optical z (m), NaN for no return
  std::vector<std::uint32_t> rgb;      // 0x00RRGGBB where depth is valid, else 0
  std::vector<int> id;                 // surface that produced the depth: -1 none, 0 support, k object
  std::vector<int> visible_id;         // surface seen through the pixel centre, dropouts ignored
  std::size_t index(int u, int v) const {
    return static_cast<std::size_t>(v - window.v0) * static_cast<std::size_t>(width()) + static_cast<std::size_t>(u - window.u0);
  }
};

// Draws what changes from one capture session to the next: ambient and diffuse light strength,
// white-balance gains (a few per cent per channel), exposure, colour-to-depth misregistration.
void drawCaptureConditions(Rng& rng, Lighting& light, SensorModel& sensor);

// The pixel window that holds the projection of a bounding sphere, padded and clipped to the image.
RenderWindow projectSphere(const CameraPose& cam, const Intrinsics& k, const Vec3& centre, double radius, int pad);

// support_margin >= 0: only objects and support pixels within that many pixels of an object are
// rendered (single-object captures keep nothing else); -1: the whole window (scenes).
RenderedFrame renderFrame(const std::vector<PlacedShape>& shapes, const SupportPlane& support, const CameraPose& cam,
                          const Intrinsics& k, const Lighting& light, const SensorModel& sensor, RenderWindow window,
                          std::uint64_t seed, int support_margin = -1);


}  // namespace ccvfh::synth
