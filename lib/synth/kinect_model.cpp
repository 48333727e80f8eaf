#include "synth/kinect_model.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Geometry>

#include "synth/colour.hpp"
#include "io/kinect_noise.hpp"
#include "io/math_constants.hpp"

namespace ccvfh::synth {
namespace {


struct Hit {
  double t = std::numeric_limits<double>::infinity();
  int id = -1;
  Vec3 point, normal;        // world
  Vec3 local_point, local_normal;
  const PlacedShape* shape = nullptr;
};

class Tracer {
 public:
  Tracer(const std::vector<PlacedShape>& shapes, const SupportPlane& support) : shapes_(shapes), support_(support) {
    for (const auto& s : shapes_) {
      centres_.push_back(s.rotation * s.shape->boundingCentre() + s.translation);
      radii_.push_back(s.shape->boundingRadius());
    }
  }

  Hit trace(const Vec3& o, const Vec3& d) const {
    Hit best;
    for (std::size_t i = 0; i < shapes_.size(); ++i) {
      if (!mayHit(i, o, d, best.t)) continue;
      const PlacedShape& s = shapes_[i];
      const Vec3 lo = s.rotation.transpose() * (o - s.translation), ld = s.rotation.transpose() * d;
      double t;
      Vec3 n;
      if (s.shape->intersect(lo, ld, t, n) && t < best.t) {
        best.t = t;
        best.id = s.id;
        best.local_point = lo + t * ld;
        best.local_normal = n;
        best.shape = &s;
      }
    }
    if (d.z() < -1e-9) {
      const double t = (support_.z - o.z()) / d.z();
      if (t > 0 && t < best.t) {
        const Vec3 p = o + t * d;
        if (p.x() >= support_.x0 && p.x() <= support_.x1 && p.y() >= support_.y0 && p.y() <= support_.y1) {
          best.t = t;
          best.id = 0;
          best.shape = nullptr;
          best.point = p;
          best.normal = Vec3(0, 0, 1);
        }
      }
    }
    if (best.shape) {
      best.point = o + best.t * d;
      best.normal = best.shape->rotation * best.local_normal;
    }
    return best;
  }

  // True when a shape other than `self` blocks the segment from p along d within max_t. A shape's
  // shadow on itself needs no ray: the shapes are convex or nearly so, and the back-facing side
  // is already dark (n.l < 0) or dropped (grazing incidence).
  bool occluded(const Vec3& p, const Vec3& d, double max_t, int self) const {
    for (std::size_t i = 0; i < shapes_.size(); ++i) {
      if (shapes_[i].id == self || !mayHit(i, p, d, max_t)) continue;
      const PlacedShape& s = shapes_[i];
      const Vec3 lo = s.rotation.transpose() * (p - s.translation), ld = s.rotation.transpose() * d;
      double t;
      Vec3 n;
      if (s.shape->intersect(lo, ld, t, n) && t > 1e-4 && t < max_t) return true;
    }
    return false;
  }

  Vec3 supportAlbedo(const Vec3& p) const {
    double m = 0.5 + 0.5 * fbm2(Vec3(p.x() * 9, p.y() * 9, 0.3), support_.seed);
    if (support_.grain > 0)
      m = 0.5 + 0.5 * std::sin(p.y() * support_.grain + 3.0 * fbm2(Vec3(p.x() * 4, p.y() * 30, 0.7), support_.seed + 5));
    const Vec3 a = hsvToRgb(support_.hsv_a.x(), support_.hsv_a.y(), support_.hsv_a.z());
    const Vec3 b = hsvToRgb(support_.hsv_b.x(), support_.hsv_b.y(), support_.hsv_b.z());
    return a + (b - a) * std::clamp(m, 0.0, 1.0);
  }

 private:
  bool mayHit(std::size_t i, const Vec3& o, const Vec3& d, double max_t) const {
    const Vec3 oc = o - centres_[i];
    const double b = oc.dot(d), c = oc.squaredNorm() - radii_[i] * radii_[i];
    const double disc = b * b - c;
    if (disc < 0) return false;
    const double s = std::sqrt(disc);
    return -b + s > 0 && -b - s < max_t;
  }
  const std::vector<PlacedShape>& shapes_;
  const SupportPlane& support_;
  std::vector<Vec3> centres_;
  std::vector<double> radii_;
};

}  // namespace

CameraPose CameraPose::lookAt(const Vec3& eye, const Vec3& target, double roll) {
  const Vec3 z = (target - eye).normalized();
  Vec3 x = z.cross(Vec3(0, 0, 1));
  if (x.norm() < 1e-9) x = Vec3(1, 0, 0);
  x.normalize();
  Vec3 y = z.cross(x);
  const double c = std::cos(roll), s = std::sin(roll);
  const Vec3 xr = c * x + s * y, yr = -s * x + c * y;
  CameraPose p;
  p.axes.col(0) = xr;
  p.axes.col(1) = yr;
  p.axes.col(2) = z;
  p.position = eye;
  return p;
}

void drawCaptureConditions(Rng& rng, Lighting& light, SensorModel& sensor) {
  light.ambient = uniform(rng, 0.22, 0.38);
  light.diffuse = uniform(rng, 0.6, 0.85);
  light.white_balance = Vec3(1 + gaussian(rng, 0.04), 1 + gaussian(rng, 0.02), 1 + gaussian(rng, 0.05));
  light.exposure = uniform(rng, 0.9, 1.22);
  sensor.registration_du = uniformInt(rng, -1, 2);
  sensor.registration_dv = uniformInt(rng, -1, 1);
}

RenderWindow projectSphere(const CameraPose& cam, const Intrinsics& k, const Vec3& centre, double radius, int pad) {
  const Vec3 c = cam.axes.transpose() * (centre - cam.position);
  RenderWindow w;
  if (c.z() <= radius + 0.05) return {0, 0, k.width, k.height};
  // Conservative: the image of a sphere fits in the box of its silhouette cone.
  const double half = k.f * radius / std::sqrt(std::max(1e-9, c.z() * c.z() - radius * radius));
  const double u = k.cx + k.f * c.x() / c.z(), v = k.cy + k.f * c.y() / c.z();
  const double grow = 1.0 + std::max(std::abs(c.x()), std::abs(c.y())) / c.z();
  w.u0 = std::clamp(static_cast<int>(std::floor(u - half * grow)) - pad, 0, k.width);
  w.u1 = std::clamp(static_cast<int>(std::ceil(u + half * grow)) + pad + 1, 0, k.width);
  w.v0 = std::clamp(static_cast<int>(std::floor(v - half * grow)) - pad, 0, k.height);
  w.v1 = std::clamp(static_cast<int>(std::ceil(v + half * grow)) + pad + 1, 0, k.height);
  return w;
}

RenderedFrame renderFrame(const std::vector<PlacedShape>& shapes, const SupportPlane& support, const CameraPose& cam,
                          const Intrinsics& k, const Lighting& light, const SensorModel& sensor, RenderWindow window,
                          std::uint64_t seed, int support_margin) {
  const Tracer tracer(shapes, support);
  Rng rng(seed);
  RenderedFrame out;
  out.window = window;
  const int W = out.width(), H = out.height();
  const std::size_t n = static_cast<std::size_t>(std::max(0, W)) * static_cast<std::size_t>(std::max(0, H));
  const float nan = std::numeric_limits<float>::quiet_NaN();
  out.depth.assign(n, nan);
  out.rgb.assign(n, 0);
  out.id.assign(n, -1);
  out.visible_id.assign(n, -1);
  if (n == 0) return out;

  auto rayDir = [&](double u, double v) { return (cam.axes * Vec3((u - k.cx) / k.f, (v - k.cy) / k.f, 1.0)).normalized(); };
  const Vec3 to_light = light.to_light.normalized();
  const Vec3 projector = cam.position + sensor.baseline * cam.axes.col(0);

  // Pass 1: what the colour camera sees through each pixel centre (shaded, linear light).
  std::vector<Vec3> colour(n, Vec3(0.02, 0.02, 0.02));  // far background: dark
  std::vector<float> centre_depth(n, nan);
  std::vector<Hit> hits(n);
  for (int v = window.v0; v < window.v1; ++v)
    for (int u = window.u0; u < window.u1; ++u) {
      const std::size_t i = out.index(u, v);
      const Vec3 d = rayDir(u, v);
      hits[i] = tracer.trace(cam.position, d);
      out.visible_id[i] = hits[i].id;
      if (hits[i].id >= 0) centre_depth[i] = static_cast<float>(hits[i].t * d.dot(cam.axes.col(2)));
    }
  // Which pixels are worth finishing: everything, or only objects and the support around them.
  std::vector<char> wanted(n, 1);
  if (support_margin >= 0) {
    std::vector<char> row(n, 0);
    for (int v = window.v0; v < window.v1; ++v)
      for (int u = window.u0; u < window.u1; ++u) {
        if (out.visible_id[out.index(u, v)] <= 0) continue;
        for (int du = -support_margin; du <= support_margin; ++du) {
          const int x = u + du;
          if (x >= window.u0 && x < window.u1) row[out.index(x, v)] = 1;
        }
      }
    for (int v = window.v0; v < window.v1; ++v)
      for (int u = window.u0; u < window.u1; ++u) {
        bool any = false;
        for (int dv = -support_margin; dv <= support_margin && !any; ++dv) {
          const int y = v + dv;
          any = y >= window.v0 && y < window.v1 && row[out.index(u, y)];
        }
        wanted[out.index(u, v)] = any;
      }
  }
  for (int v = window.v0; v < window.v1; ++v)
    for (int u = window.u0; u < window.u1; ++u) {
      const std::size_t i = out.index(u, v);
      const Hit& h = hits[i];
      if (h.id < 0 || !wanted[i]) continue;
      const Vec3 d = rayDir(u, v);
      SurfacePoint sp;
      if (h.shape) sp = h.shape->shape->surface(h.local_point, h.local_normal);
      else sp.albedo = tracer.supportAlbedo(h.point), sp.specular = 0.03, sp.shininess = 10;
      Vec3 nrm = h.normal;
      if (h.shape && sp.shading_normal.squaredNorm() > 0) nrm = h.shape->rotation * sp.shading_normal;
      if (nrm.dot(d) > 0) nrm = -nrm;
      const Vec3 lin(srgbToLinear(sp.albedo.x()), srgbToLinear(sp.albedo.y()), srgbToLinear(sp.albedo.z()));
      double lambert = std::max(0.0, nrm.dot(to_light));
      if (lambert > 0 && tracer.occluded(h.point + 1e-4 * h.normal, to_light, 10.0, h.id)) lambert = 0;
      const Vec3 half_vec = (to_light - d).normalized();
      const double spec = lambert > 0 ? sp.specular * std::pow(std::max(0.0, nrm.dot(half_vec)), sp.shininess) : 0.0;
      colour[i] = lin * (light.ambient + light.diffuse * lambert) + Vec3(spec, spec, spec);
    }

  // Smooth part of the axial noise on an 8-pixel lattice (the sensor's correlation window).
  const int step = 8, LW = W / step + 2, LH = H / step + 2;
  std::vector<double> lattice(static_cast<std::size_t>(LW * LH));
  for (auto& x : lattice) x = gaussian(rng, 1.0);
  auto smoothNoise = [&](int du, int dv) {
    const double fu = static_cast<double>(du) / step, fv = static_cast<double>(dv) / step;
    const int iu = static_cast<int>(fu), iv = static_cast<int>(fv);
    const double a = fu - iu, b = fv - iv;
    auto L = [&](int x, int y) { return lattice[static_cast<std::size_t>(y * LW + x)]; };
    return (1 - b) * ((1 - a) * L(iu, iv) + a * L(iu + 1, iv)) + b * ((1 - a) * L(iu, iv + 1) + a * L(iu + 1, iv + 1));
  };

  const double disparity_scale = sensor.ir_focal * sensor.baseline;  // z = f b / d
  const double grazing0 = sensor.grazing_start_deg * kPi / 180, grazing1 = sensor.grazing_end_deg * kPi / 180;
  // Random numbers are drawn only for pixels that need them; the stream stays a pure function
  // of the scene because the scene alone decides which pixels those are.
  for (int v = window.v0; v < window.v1; ++v)
    for (int u = window.u0; u < window.u1; ++u) {
      const std::size_t i = out.index(u, v);
      if (!wanted[i]) continue;
      // Depth: jittered ray (lateral noise), then the dropout tests and the axial model.
      double su = u, sv = v;
      if (sensor.noise) {
        // Nguyen's 0.8 px is the spread of an edge's position; half of it per pixel keeps
        // silhouettes ragged without smearing them.
        su += 0.5 * fastNormal(rng);
        sv += 0.5 * fastNormal(rng);
      }
      const Vec3 d = rayDir(su, sv);
      const Hit h = tracer.trace(cam.position, d);
      if (h.id < 0) continue;
      const double cos_inc = std::clamp(std::abs(h.normal.dot(d)), 0.0, 1.0);
      const double theta = std::acos(cos_inc);
      if (sensor.noise) {
        const double p_graze = std::clamp((theta - grazing0) / (grazing1 - grazing0), 0.0, 1.0);
        if (p_graze > 0 && fastUniform(rng) < p_graze * p_graze) continue;
        bool at_edge = false;
        const float zc = centre_depth[i];
        for (int k4 = 0; k4 < 4 && !at_edge; ++k4) {
          const int nu = u + (k4 == 0) - (k4 == 1), nv = v + (k4 == 2) - (k4 == 3);
          if (nu < window.u0 || nu >= window.u1 || nv < window.v0 || nv >= window.v1) continue;
          const float zn = centre_depth[out.index(nu, nv)];
          if (std::isnan(zc) != std::isnan(zn)) at_edge = true;
          else if (!std::isnan(zc) && std::abs(zn - zc) > sensor.edge_jump * zc) at_edge = true;
        }
        if (at_edge && fastUniform(rng) < sensor.edge_dropout) continue;
      }
      // The projector must see the point too, or there is no pattern to match.
      const Vec3 to_proj = projector - h.point;
      const double proj_dist = to_proj.norm();
      if (tracer.occluded(h.point + 1e-4 * h.normal, to_proj / proj_dist, proj_dist, h.id)) continue;
      double z = h.t * d.dot(cam.axes.col(2));
      if (z < sensor.min_range || z > sensor.max_range) continue;
      if (sensor.noise) {
        const double sigma = io::kinectAxialSigma(z, theta);
        // Mostly smooth: neighbouring pixels share most of their error, as the real sensor's do
        // (in the real Washington files two row neighbours report the same depth 2 times in 3).
        z += sigma * (0.95 * smoothNoise(u - window.u0, v - window.v0) + 0.15 * fastNormal(rng));
        const double disparity = std::round(disparity_scale / z * sensor.subpixel) / sensor.subpixel;
        z = disparity_scale / disparity;
      }
      z = std::round(z * 1000.0) / 1000.0;  // OpenNI reports whole millimetres
      out.depth[i] = static_cast<float>(z);
      out.id[i] = h.id;
      // Colour, registered a pixel or so off the depth image as on the real sensor.
      const int cu = std::clamp(u + sensor.registration_du, window.u0, window.u1 - 1);
      const int cv = std::clamp(v + sensor.registration_dv, window.v0, window.v1 - 1);
      const Vec3& c = colour[out.index(cu, cv)];
      const double shared = sensor.noise ? 1.5 * fastNormal(rng) : 0.0;
      std::uint32_t packed = 0;
      for (int ch = 0; ch < 3; ++ch) {
        const double lin = c[ch] * light.white_balance[ch] * light.exposure;
        double val = 255.0 * linearToSrgb(lin);
        if (sensor.noise) val += (sensor.colour_noise + 0.015 * val) * fastNormal(rng) + shared;
        const auto q = static_cast<std::uint32_t>(std::clamp(std::lround(val), 0L, 255L));
        packed |= q << (16 - 8 * ch);
      }
      out.rgb[i] = packed;
    }
  return out;
}

}  // namespace ccvfh::synth
