#pragma once
// Analytic object models, ray cast per pixel. Every shape lives in its own frame: origin at the
// centre of the face it rests on, z up, metres. Albedos are sRGB in [0, 1].
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "synth/random.hpp"

namespace ccvfh::synth {

struct SurfacePoint {
  Vec3 albedo{0.5, 0.5, 0.5};
  double specular = 0.05;   // Blinn-Phong weight (weak: plastic, waxy peel, coated cardboard)
  double shininess = 20.0;
  Vec3 shading_normal{0, 0, 0};  // zero: use the geometric normal; else a perturbed one (peel pores)
};

class Shape {
 public:
  virtual ~Shape() = default;
  // First hit of the ray o + t d (|d| = 1) with t > 0; n is the unit outward normal.
  virtual bool intersect(const Vec3& o, const Vec3& d, double& t, Vec3& n) const = 0;
  virtual bool inside(const Vec3& p) const = 0;
  virtual SurfacePoint surface(const Vec3& p, const Vec3& n) const = 0;
  virtual Vec3 boundingCentre() const = 0;
  virtual double boundingRadius() const = 0;
  virtual Vec3 dimensions() const = 0;  // extents along the object's x, y, z
  // Centroid of the solid in the object frame, integrated numerically from inside().
  Vec3 volumeCentroid(double step = 0.0015) const;
};

// --- Fruit and balls: an ellipsoid (semi-axes a, a, c) with a smooth radial relief ---------------
struct FruitParams {
  double a = 0.04, c = 0.04;               // semi-axes (horizontal, vertical)
  double dimple_top = 0, dimple_top_width = 0.05;       // relative depth and angular width (1 - cos)
  double dimple_bottom = 0, dimple_bottom_width = 0.05;
  double lobe_amp = 0;  int lobes = 0;  double lobe_phase = 0;   // tomato ribs
  Vec3 skew_dir{1, 0, 0}; double skew = 0;                       // lopsidedness (apples)
  Vec3 squash_dir{0, 1, 0}; double squash = 0;                   // irregular oval section
  // Colour: two HSV colours mixed by a low-frequency field plus longitudinal streaks.
  Vec3 hsv1{0, 0.8, 0.6}, hsv2{60, 0.7, 0.7};
  double mix_bias = -1;       // < -0.5: only colour 1; > 0.5: mostly colour 2
  double mix_noise = 0.5, mix_freq = 2.0, streaks = 0, streak_freq = 24;
  double hue_jitter = 4;      // degrees of low-frequency hue wander
  double speckle = 0, speckle_freq = 40;   // lenticels (light dots) or peel pores (dark dots)
  double pores = 0;           // shading-normal perturbation amplitude (citrus peel)
  double stem_size = 0;       // 1 - cos of the stem patch half-angle
  Vec3 stem_hsv{30, 0.6, 0.3};
  bool calyx_star = false;    // tomato: a green five-pointed calyx rather than a round patch
  int sectors = 0;            // balls: coloured gores around the axis (0 = none)
  Vec3 sector_hsv{220, 0.8, 0.6};
  double specular = 0.08, shininess = 25;
  std::uint64_t seed = 1;
};

class FruitShape : public Shape {
 public:
  explicit FruitShape(const FruitParams& p);
  bool intersect(const Vec3& o, const Vec3& d, double& t, Vec3& n) const override;
  bool inside(const Vec3& p) const override;
  SurfacePoint surface(const Vec3& p, const Vec3& n) const override;
  Vec3 boundingCentre() const override { return {0, 0, p_.c}; }
  double boundingRadius() const override { return std::max(p_.a, p_.c) * (1.0 + relief_bound_); }
  Vec3 dimensions() const override { return {2 * p_.a, 2 * p_.a, 2 * p_.c}; }
  const FruitParams& params() const { return p_; }

 private:
  double relief(const Vec3& unit) const;      // relative radial displacement
  double implicit(const Vec3& q) const;       // in the unit-sphere space: |q| - (1 + relief)
  FruitParams p_;
  double relief_bound_ = 0, lobe_cos_ = 1, lobe_sin_ = 0;
};

// --- Printed boxes ----------------------------------------------------------------------------
struct PrintElement {
  enum Kind { Rect, Disc, Text, Stripe } kind = Rect;
  double u0 = 0, v0 = 0, u1 = 0, v1 = 0;   // face coordinates in [0, 1]
  Vec3 hsv{0, 0, 0};
  double line = 0.05;                      // text: line pitch (fraction of the face height)
  std::uint64_t seed = 0;
};
struct FacePrint {
  Vec3 background_hsv{0, 0, 0.9};
  Vec3 gradient_hsv{0, 0, 0.8};            // background blends towards this along v
  std::vector<PrintElement> elements;      // painted in order
};
struct BoxParams {
  Vec3 size{0.2, 0.07, 0.3};               // x, y, z extents
  FacePrint faces[6];                      // +x, -x, +y, -y, +z, -z
  double specular = 0.12, shininess = 30;
  std::uint64_t seed = 1;
};

// Fills a face with a random package print: blocks of colour, discs, text-like stripes.
FacePrint randomPackagePrint(Rng& rng, const std::vector<Vec3>& palette_hsv, int elements);

class BoxShape : public Shape {
 public:
  explicit BoxShape(const BoxParams& p) : p_(p) {}
  bool intersect(const Vec3& o, const Vec3& d, double& t, Vec3& n) const override;
  bool inside(const Vec3& p) const override;
  SurfacePoint surface(const Vec3& p, const Vec3& n) const override;
  Vec3 boundingCentre() const override { return {0, 0, p_.size.z() / 2}; }
  double boundingRadius() const override { return 0.5 * p_.size.norm(); }
  Vec3 dimensions() const override { return p_.size; }

 private:
  BoxParams p_;
};

// --- Bottles and cups: a surface of revolution about z, optional handle -------------------------
struct ColourBand {
  double z0 = 0, z1 = 1;                   // heights (m)
  double az0 = -4, az1 = 4;                // azimuth range in radians ([-pi, pi]); default all round
  Vec3 hsv{0, 0, 1};
  bool text = false;                       // dark text-like stripes over the band
  Vec3 text_hsv{0, 0, 0.15};
};
struct RevolveParams {
  std::vector<double> profile_z, profile_r; // piecewise-linear radius r(z), z from 0 to height
  Vec3 body_hsv{120, 0.6, 0.5};
  std::vector<ColourBand> bands;           // first match wins
  Vec3 top_hsv{0, 0, 0.2};                 // the top disc (cup: its dark inside)
  // Hollow (> 0: a bowl, a mug, a plate): open at the top, its wall this thick (m) and its inside
  // floor `floor` above its base (a foot ring and the floor), its inside `inside_hsv`. 0: a solid
  // closed by the top disc.
  double wall = 0, floor = 0;
  Vec3 inside_hsv{0, 0, 0.9};
  bool handle = false;                     // torus in the x-z plane on the +x side
  double handle_radius = 0.03, handle_thickness = 0.006, handle_z = 0.05;
  Vec3 handle_hsv{0, 0, 0.9};
  double specular = 0.2, shininess = 40;
  std::uint64_t seed = 1;
};

class RevolveShape : public Shape {
 public:
  explicit RevolveShape(const RevolveParams& p);
  bool intersect(const Vec3& o, const Vec3& d, double& t, Vec3& n) const override;
  bool inside(const Vec3& p) const override { return distance(p) < 0; }
  SurfacePoint surface(const Vec3& p, const Vec3& n) const override;
  Vec3 boundingCentre() const override { return {0, 0, height_ / 2}; }
  double boundingRadius() const override { return bound_radius_; }
  Vec3 dimensions() const override;

 private:
  double radiusAt(double z) const;
  double distance(const Vec3& p) const;    // signed, conservative (a lower bound of the true distance)
  RevolveParams p_;
  double height_ = 0, max_r_ = 0, slope_ = 1, bound_radius_ = 0, handle_centre_x_ = 0;
};

}  // namespace ccvfh::synth
