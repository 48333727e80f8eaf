#include "synth/shapes.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "synth/colour.hpp"
#include "io/math_constants.hpp"

namespace ccvfh::synth {
namespace {


// Entry and exit of the ray o + t d with the sphere (c, r); false when it misses.
bool raySphere(const Vec3& o, const Vec3& d, const Vec3& c, double r, double& t0, double& t1) {
  const Vec3 oc = o - c;
  const double b = oc.dot(d), cc = oc.squaredNorm() - r * r, disc = b * b - cc;
  if (disc < 0) return false;
  const double s = std::sqrt(disc);
  t0 = -b - s;
  t1 = -b + s;
  return t1 > 0;
}

double smoothstep(double e0, double e1, double x) {
  const double t = std::clamp((x - e0) / (e1 - e0), 0.0, 1.0);
  return t * t * (3 - 2 * t);
}

Vec3 mixRgb(const Vec3& a, const Vec3& b, double t) { return a + (b - a) * std::clamp(t, 0.0, 1.0); }

}  // namespace

Vec3 Shape::volumeCentroid(double step) const {
  const Vec3 c = boundingCentre();
  const double r = boundingRadius();
  Vec3 sum = Vec3::Zero();
  double count = 0;
  for (double x = c.x() - r + step / 2; x < c.x() + r; x += step)
    for (double y = c.y() - r + step / 2; y < c.y() + r; y += step)
      for (double z = c.z() - r + step / 2; z < c.z() + r; z += step) {
        const Vec3 p(x, y, z);
        if (inside(p)) { sum += p; count += 1; }
      }
  if (count == 0) throw std::logic_error("volumeCentroid: shape has no inside");
  return sum / count;
}

// ---------------------------------------------------------------------------------------------
FruitShape::FruitShape(const FruitParams& p) : p_(p) {
  lobe_cos_ = std::cos(p_.lobe_phase);
  lobe_sin_ = std::sin(p_.lobe_phase);
  p_.skew_dir.normalize();
  p_.squash_dir.normalize();
  // The outer bound of the relief, sampled on a Fibonacci sphere; the margin covers peaks between
  // samples (the relief is smooth at this sampling's 3-degree spacing). A tight bound lets the
  // sphere trace start close to the surface.
  double hi = 0;
  const int samples = 4000;
  for (int i = 0; i < samples; ++i) {
    const double z = 1.0 - (2.0 * i + 1.0) / samples, r = std::sqrt(std::max(0.0, 1 - z * z));
    const double phi = i * 2.399963229728653;  // golden angle
    hi = std::max(hi, relief(Vec3(r * std::cos(phi), r * std::sin(phi), z)));
  }
  relief_bound_ = hi + 0.01;
}

double FruitShape::relief(const Vec3& u) const {
  double r = 0;
  // Stem and blossom-end dimples: Gaussian-like dips around the poles, as in apples.
  // Dimple profile: a compact bump (1 - x/6)^6 ~ exp(-x) that is exactly zero away from the pole,
  // so most of the surface costs no exponential.
  auto bump = [](double x) {
    if (x >= 6.0) return 0.0;
    const double b = 1.0 - x / 6.0, b2 = b * b;
    return b2 * b2 * b2;
  };
  if (p_.dimple_top != 0) r -= p_.dimple_top * bump((1.0 - u.z()) / p_.dimple_top_width);
  if (p_.dimple_bottom != 0) r -= p_.dimple_bottom * bump((1.0 + u.z()) / p_.dimple_bottom_width);
  if (p_.lobes > 0 && p_.lobe_amp != 0) {
    // s^2 cos(k phi + phase) = s^(2-k) Re((x + i y)^k e^(i phase)), without atan2 and cos.
    const double s2 = u.x() * u.x() + u.y() * u.y();
    if (s2 > 1e-12) {
      double re = 1, im = 0;
      for (int j = 0; j < p_.lobes; ++j) {
        const double nr = re * u.x() - im * u.y();
        im = re * u.y() + im * u.x();
        re = nr;
      }
      const double inv_s = 1.0 / std::sqrt(s2);
      double inv_sk = 1;
      for (int j = 0; j < p_.lobes; ++j) inv_sk *= inv_s;
      const double c = (re * lobe_cos_ - im * lobe_sin_) * inv_sk;
      r += p_.lobe_amp * c * s2 * (0.5 + 0.5 * u.z());
    }
  }
  if (p_.skew != 0) r += p_.skew * u.dot(p_.skew_dir) * (0.5 + 0.5 * u.z());
  if (p_.squash != 0) { const double k = u.dot(p_.squash_dir); r -= p_.squash * (k * k - 1.0 / 3.0); }
  return r;
}

double FruitShape::implicit(const Vec3& q) const {
  const double len = q.norm();
  if (len < 1e-12) return -1;
  return len - (1.0 + relief(q / len));
}

bool FruitShape::inside(const Vec3& p) const {
  const Vec3 q((p.x()) / p_.a, p.y() / p_.a, (p.z() - p_.c) / p_.c);
  return implicit(q) < 0;
}

bool FruitShape::intersect(const Vec3& o, const Vec3& d, double& t, Vec3& n) const {
  // Work in the space where the base ellipsoid is the unit sphere: there the relief is a small
  // radial offset with a gradient close to 1, so a damped sphere trace converges in a few steps.
  const Vec3 inv(1.0 / p_.a, 1.0 / p_.a, 1.0 / p_.c);
  const Vec3 q0 = (o - Vec3(0, 0, p_.c)).cwiseProduct(inv);
  const Vec3 dq = d.cwiseProduct(inv);
  const double dl = dq.norm();
  const Vec3 du = dq / dl;
  double s0, s1;
  if (!raySphere(q0, du, Vec3::Zero(), 1.0 + relief_bound_, s0, s1)) return false;
  double s = std::max(s0, 0.0);
  for (int it = 0; it < 48; ++it) {
    const double g = implicit(q0 + s * du);
    if (g < 1e-6) {
      if (it == 0 && s0 < 0) return false;  // started inside: the camera is in the fruit
      t = s / dl;
      const Vec3 q = q0 + s * du;
      const double h = 1e-5;  // forward differences: the normal only needs ~1e-4 accuracy
      const Vec3 grad(implicit(q + Vec3(h, 0, 0)) - g, implicit(q + Vec3(0, h, 0)) - g, implicit(q + Vec3(0, 0, h)) - g);
      n = grad.cwiseProduct(inv).normalized();
      return true;
    }
    s += 0.9 * g;
    if (s > s1) return false;
  }
  return false;
}

SurfacePoint FruitShape::surface(const Vec3& p, const Vec3& n) const {
  const Vec3 q = Vec3(p.x() / p_.a, p.y() / p_.a, (p.z() - p_.c) / p_.c).normalized();
  SurfacePoint sp;
  sp.specular = p_.specular;
  sp.shininess = p_.shininess;
  const double phi = std::atan2(q.y(), q.x());
  const double hue_wander = p_.hue_jitter * fbm2(q * 1.7, p_.seed + 11);
  Vec3 c1 = p_.hsv1, c2 = p_.hsv2;
  c1.x() += hue_wander;
  c2.x() += hue_wander;
  double m = p_.mix_bias + p_.mix_noise * fbm2(q * p_.mix_freq, p_.seed + 21);
  if (p_.streaks > 0) {
    const double sinth = std::sqrt(std::max(0.0, 1 - q.z() * q.z()));
    m += p_.streaks * sinth * valueNoise(Vec3(phi * p_.streak_freq / (2 * kPi) * 4, q.z() * 3, 0.5), p_.seed + 31);
  }
  Vec3 albedo = mixRgb(hsvToRgb(c1.x(), c1.y(), c1.z()), hsvToRgb(c2.x(), c2.y(), c2.z()), 0.5 + m);
  if (p_.sectors > 0) {
    const int k = static_cast<int>(std::floor((phi + kPi) / (2 * kPi) * p_.sectors));
    if (k % 2 == 1) albedo = hsvToRgb(p_.sector_hsv.x(), p_.sector_hsv.y(), p_.sector_hsv.z());
  }
  if (p_.speckle != 0) {
    const double s = valueNoise(q * p_.speckle_freq, p_.seed + 41);
    const double dot = smoothstep(0.45, 0.7, s);
    albedo *= 1.0 + p_.speckle * dot;  // >0: lighter lenticels, <0: dark pores
  }
  // Overall brightness wander: uneven ripening, bruises.
  albedo *= 1.0 + 0.08 * valueNoise(q * 3.1, p_.seed + 51);
  if (p_.stem_size > 0) {
    const double from_top = 1.0 - q.z();
    double lim = p_.stem_size;
    if (p_.calyx_star) lim *= 0.55 + 0.45 * std::cos(5 * phi);
    if (from_top < lim) albedo = hsvToRgb(p_.stem_hsv.x(), p_.stem_hsv.y(), p_.stem_hsv.z());
  }
  if (p_.pores > 0) {
    // Citrus peel: oil glands far below the sensor's depth resolution still tilt the shading normal.
    const Vec3 g = q * 60.0;
    const double h = 0.15;
    const Vec3 grad(valueNoise(g + Vec3(h, 0, 0), p_.seed + 61) - valueNoise(g - Vec3(h, 0, 0), p_.seed + 61),
                    valueNoise(g + Vec3(0, h, 0), p_.seed + 61) - valueNoise(g - Vec3(0, h, 0), p_.seed + 61),
                    valueNoise(g + Vec3(0, 0, h), p_.seed + 61) - valueNoise(g - Vec3(0, 0, h), p_.seed + 61));
    const Vec3 tangential = grad - grad.dot(n) * n;
    sp.shading_normal = (n - p_.pores * tangential / (2 * h)).normalized();
  }
  sp.albedo = albedo.cwiseMax(0.0).cwiseMin(1.0);
  return sp;
}

// ---------------------------------------------------------------------------------------------
FacePrint randomPackagePrint(Rng& rng, const std::vector<Vec3>& palette, int elements) {
  auto pick = [&] {
    Vec3 c = palette[static_cast<std::size_t>(uniformInt(rng, 0, static_cast<int>(palette.size()) - 1))];
    c.x() += gaussian(rng, 6);
    c.y() = std::clamp(c.y() + gaussian(rng, 0.06), 0.0, 1.0);
    c.z() = std::clamp(c.z() + gaussian(rng, 0.06), 0.05, 1.0);
    return c;
  };
  FacePrint f;
  f.background_hsv = pick();
  f.gradient_hsv = f.background_hsv + Vec3(gaussian(rng, 8), gaussian(rng, 0.05), -uniform(rng, 0, 0.2));
  for (int i = 0; i < elements; ++i) {
    PrintElement e;
    const double r = uniform(rng, 0, 1);
    e.kind = r < 0.4 ? PrintElement::Rect : r < 0.6 ? PrintElement::Disc : r < 0.85 ? PrintElement::Text : PrintElement::Stripe;
    const double w = uniform(rng, 0.15, 0.8), h = uniform(rng, 0.06, 0.4);
    e.u0 = uniform(rng, -0.1, 1.0 - w * 0.5);
    e.v0 = uniform(rng, -0.05, 1.0 - h * 0.5);
    e.u1 = e.u0 + w;
    e.v1 = e.v0 + h;
    if (e.kind == PrintElement::Disc) { e.u1 = uniform(rng, 0.08, 0.3); }  // radius
    if (e.kind == PrintElement::Stripe) { e.v1 = e.v0 + uniform(rng, 0.03, 0.12); }
    e.hsv = pick();
    if (e.kind == PrintElement::Text) {
      e.hsv = uniform(rng, 0, 1) < 0.6 ? Vec3(0, 0, uniform(rng, 0.05, 0.2)) : Vec3(0, 0, uniform(rng, 0.9, 1.0));
      e.line = uniform(rng, 0.03, 0.07);
    }
    e.seed = rng();
    f.elements.push_back(e);
  }
  return f;
}

namespace {
Vec3 printColour(const FacePrint& f, double u, double v) {
  Vec3 c = f.background_hsv + (f.gradient_hsv - f.background_hsv) * v;
  for (const auto& e : f.elements) {
    switch (e.kind) {
      case PrintElement::Rect:
        if (u >= e.u0 && u <= e.u1 && v >= e.v0 && v <= e.v1) c = e.hsv;
        break;
      case PrintElement::Stripe:
        if (v >= e.v0 && v <= e.v1) c = e.hsv;
        break;
      case PrintElement::Disc: {
        const double du = u - e.u0, dv = v - e.v0;
        if (du * du + dv * dv <= e.u1 * e.u1) c = e.hsv;
        break;
      }
      case PrintElement::Text: {
        if (u < e.u0 || u > e.u1 || v < e.v0 || v > e.v1) break;
        const double lv = (v - e.v0) / e.line;
        const double in_line = lv - std::floor(lv);
        if (in_line > 0.6) break;
        const double cu = (u - e.u0) / (e.line * 0.55);
        const auto cell = static_cast<std::int64_t>(std::floor(cu));
        const auto row = static_cast<std::int64_t>(std::floor(lv));
        if (latticeValue(cell, row, 0, e.seed) < -0.55) break;  // word gaps
        if (cu - std::floor(cu) < 0.7) c = e.hsv;
        break;
      }
    }
  }
  return hsvToRgb(c.x(), c.y(), c.z());
}
}  // namespace

bool BoxShape::intersect(const Vec3& o, const Vec3& d, double& t, Vec3& n) const {
  const Vec3 lo(-p_.size.x() / 2, -p_.size.y() / 2, 0), hi(p_.size.x() / 2, p_.size.y() / 2, p_.size.z());
  double tmin = -1e30, tmax = 1e30;
  int axis = -1;
  double sign = 0;
  for (int k = 0; k < 3; ++k) {
    if (std::abs(d[k]) < 1e-15) {
      if (o[k] < lo[k] || o[k] > hi[k]) return false;
      continue;
    }
    double t0 = (lo[k] - o[k]) / d[k], t1 = (hi[k] - o[k]) / d[k];
    double s = -1;
    if (t0 > t1) { std::swap(t0, t1); s = 1; }
    if (t0 > tmin) { tmin = t0; axis = k; sign = s; }
    tmax = std::min(tmax, t1);
    if (tmin > tmax) return false;
  }
  if (tmin <= 0 || axis < 0) return false;
  t = tmin;
  n = Vec3::Zero();
  n[axis] = sign;
  return true;
}

bool BoxShape::inside(const Vec3& p) const {
  return std::abs(p.x()) < p_.size.x() / 2 && std::abs(p.y()) < p_.size.y() / 2 && p.z() > 0 && p.z() < p_.size.z();
}

SurfacePoint BoxShape::surface(const Vec3& p, const Vec3& n) const {
  const Vec3& s = p_.size;
  const double x = p.x() / s.x() + 0.5, y = p.y() / s.y() + 0.5, z = p.z() / s.z();
  int face;
  double u, v;
  if (std::abs(n.x()) > 0.5) { face = n.x() > 0 ? 0 : 1; u = n.x() > 0 ? y : 1 - y; v = 1 - z; }
  else if (std::abs(n.y()) > 0.5) { face = n.y() > 0 ? 2 : 3; u = n.y() > 0 ? 1 - x : x; v = 1 - z; }
  else { face = n.z() > 0 ? 4 : 5; u = x; v = y; }
  SurfacePoint sp;
  sp.albedo = printColour(p_.faces[face], u, v);
  sp.specular = p_.specular;
  sp.shininess = p_.shininess;
  return sp;
}

// ---------------------------------------------------------------------------------------------
RevolveShape::RevolveShape(const RevolveParams& p) : p_(p) {
  if (p_.profile_z.size() < 2 || p_.profile_z.size() != p_.profile_r.size())
    throw std::logic_error("RevolveShape: profile needs >= 2 matching knots");
  height_ = p_.profile_z.back();
  slope_ = 0;
  for (std::size_t i = 0; i < p_.profile_r.size(); ++i) {
    max_r_ = std::max(max_r_, p_.profile_r[i]);
    if (i > 0) {
      const double dz = p_.profile_z[i] - p_.profile_z[i - 1];
      if (dz <= 0) throw std::logic_error("RevolveShape: profile heights must increase");
      slope_ = std::max(slope_, std::abs(p_.profile_r[i] - p_.profile_r[i - 1]) / dz);
    }
  }
  double reach = max_r_;
  if (p_.handle) {
    handle_centre_x_ = radiusAt(p_.handle_z);
    reach = std::max(reach, handle_centre_x_ + p_.handle_radius + p_.handle_thickness);
  }
  bound_radius_ = std::sqrt(reach * reach + height_ * height_ / 4) + 1e-3;
}

Vec3 RevolveShape::dimensions() const {
  const double extra = p_.handle ? handle_centre_x_ + p_.handle_radius + p_.handle_thickness - max_r_ : 0.0;
  return {2 * max_r_ + std::max(0.0, extra), 2 * max_r_, height_};
}

double RevolveShape::radiusAt(double z) const {
  const auto& Z = p_.profile_z;
  if (z <= Z.front()) return p_.profile_r.front();
  if (z >= Z.back()) return p_.profile_r.back();
  const auto it = std::upper_bound(Z.begin(), Z.end(), z);
  const std::size_t i = static_cast<std::size_t>(it - Z.begin());
  const double t = (z - Z[i - 1]) / (Z[i] - Z[i - 1]);
  return p_.profile_r[i - 1] + t * (p_.profile_r[i] - p_.profile_r[i - 1]);
}

double RevolveShape::distance(const Vec3& p) const {
  const double rho = std::hypot(p.x(), p.y());
  const double side = (rho - radiusAt(p.z())) / std::sqrt(1 + slope_ * slope_);
  double d = std::max(side, std::max(-p.z(), p.z() - height_));
  if (p_.wall > 0) {
    // The cavity, the same profile less the wall, from the floor up and open above the rim, taken
    // out of the solid (max(d, -cavity): a lower bound of the distance when both are).
    const double cavity = std::max((rho - (radiusAt(p.z()) - p_.wall)) / std::sqrt(1 + slope_ * slope_), p_.floor - p.z());
    d = std::max(d, -cavity);
  }
  if (p_.handle) {
    const double qx = std::hypot(p.x() - handle_centre_x_, p.z() - p_.handle_z) - p_.handle_radius;
    d = std::min(d, std::hypot(qx, p.y()) - p_.handle_thickness);
  }
  return d;
}

bool RevolveShape::intersect(const Vec3& o, const Vec3& d, double& t, Vec3& n) const {
  double t0, t1;
  if (!raySphere(o, d, boundingCentre(), bound_radius_, t0, t1)) return false;
  double s = std::max(t0, 0.0);
  for (int it = 0; it < (p_.wall > 0 ? 1000 : 300) && s <= t1; ++it) {
    const double dist = distance(o + s * d);
    if (dist < 2e-5) {
      t = s;
      const Vec3 p = o + s * d;
      const double h = 1e-5;
      n = Vec3(distance(p + Vec3(h, 0, 0)) - distance(p - Vec3(h, 0, 0)),
               distance(p + Vec3(0, h, 0)) - distance(p - Vec3(0, h, 0)),
               distance(p + Vec3(0, 0, h)) - distance(p - Vec3(0, 0, h)))
              .normalized();
      return s > 0;
    }
    s += std::max(dist, 1e-5);
  }
  return false;
}

SurfacePoint RevolveShape::surface(const Vec3& p, const Vec3& n) const {
  SurfacePoint sp;
  sp.specular = p_.specular;
  sp.shininess = p_.shininess;
  Vec3 hsv = p_.body_hsv;
  const double rho = std::hypot(p.x(), p.y());
  const bool on_handle = p_.handle && rho > radiusAt(p.z()) + 1e-3;
  // A hollow shape's inside: nearer the cavity's wall (or floor) than the outer wall (or base).
  const bool inside = p_.wall > 0 && p.z() < height_ - 1e-4 &&
                      std::abs(std::max(rho - (radiusAt(p.z()) - p_.wall), p_.floor - p.z())) <
                          std::abs(std::max(rho - radiusAt(p.z()), -p.z()));
  if (on_handle) {
    hsv = p_.handle_hsv;
  } else if (inside) {
    hsv = p_.inside_hsv;
  } else if (p_.wall == 0 && p.z() > height_ - 1e-4 && n.z() > 0.9) {
    hsv = p_.top_hsv;
  } else {
    const double az = std::atan2(p.y(), p.x());
    for (const auto& b : p_.bands) {
      if (p.z() < b.z0 || p.z() > b.z1 || az < b.az0 || az > b.az1) continue;
      hsv = b.hsv;
      if (b.text) {
        // Lettering: rows of short dark dashes, arc length as the horizontal coordinate.
        const double arc = az * radiusAt(p.z());
        const double pitch = 0.008;
        const double lv = (p.z() - b.z0) / pitch;
        const double cu = arc / 0.0045;
        if (lv - std::floor(lv) < 0.55 && cu - std::floor(cu) < 0.7 &&
            latticeValue(static_cast<std::int64_t>(std::floor(cu)), static_cast<std::int64_t>(std::floor(lv)), 3,
                         p_.seed) > -0.4 &&
            (p.z() - b.z0) > 0.2 * (b.z1 - b.z0) && (b.z1 - p.z()) > 0.2 * (b.z1 - b.z0))
          hsv = b.text_hsv;
      }
      break;
    }
  }
  sp.albedo = hsvToRgb(hsv.x(), hsv.y(), hsv.z());
  return sp;
}

}  // namespace ccvfh::synth
