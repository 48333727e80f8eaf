#include "synth/clutter_layout.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include <Eigen/Geometry>

#include "io/math_constants.hpp"

namespace ccvfh::synth {
namespace {

// --- Colours: drawn, never taken from a dataset ------------------------------------------------

Vec3 randomColour(Rng& rng) {
  if (uniform(rng, 0, 1) < 0.15) return {uniform(rng, 0, 360), uniform(rng, 0, 0.08), uniform(rng, 0.1, 0.95)};
  return {uniform(rng, 0, 360), uniform(rng, 0.25, 0.95), uniform(rng, 0.3, 0.95)};
}
std::vector<Vec3> randomPalette(Rng& rng) {
  std::vector<Vec3> p;
  for (int i = uniformInt(rng, 2, 4); i > 0; --i) p.push_back(randomColour(rng));
  return p;
}
nlohmann::json hsvArray(const Vec3& c) { return {c.x(), c.y(), c.z()}; }
nlohmann::json paletteJson(const std::vector<Vec3>& p) {
  nlohmann::json j = nlohmann::json::array();
  for (const auto& c : p) j.push_back(hsvArray(c));
  return j;
}
FacePrint oneColourFace(const Vec3& hsv) {
  FacePrint f;
  f.background_hsv = hsv;
  f.gradient_hsv = {hsv.x(), hsv.y(), hsv.z() * 0.9};
  return f;
}

// --- Objects --------------------------------------------------------------------------------------

// A drawn object before it is placed: its model and its extents (round: a disc of diameter size.x()).
struct Item {
  std::shared_ptr<ObjectModel> model;
  Vec3 size;
  bool round = false;
  bool flat_top = true;  // something can rest on it
  double floor = 0;      // a plate: the height above its base of the floor things stand on (placeOnFloor)
  double foot = 0;       // round things: the radius of the disc it stands on (a plate: its floor's)
  std::vector<Vec3> palette;
};

Item finish(const std::string& kind, std::shared_ptr<const Shape> shape, Vec3 size, nlohmann::json description) {
  Item it;
  it.model = std::make_shared<ObjectModel>();
  it.model->category = kind;
  it.model->instance = kind;
  it.model->shape = std::move(shape);
  description["shape"] = kind;
  description["size_m"] = {size.x(), size.y(), size.z()};
  it.model->description = std::move(description);
  it.size = size;
  return it;
}

Item printedBox(Rng& rng, const std::string& kind, const Vec3& size, const std::vector<Vec3>& palette) {
  BoxParams p;
  p.size = size;
  for (int f = 0; f < 6; ++f) {
    const double area = f < 2 ? size.y() * size.z() : f < 4 ? size.x() * size.z() : size.x() * size.y();
    p.faces[f] = randomPackagePrint(rng, palette, std::clamp(static_cast<int>(area / 0.003), 2, 10));
  }
  p.specular = uniform(rng, 0.05, 0.2);
  p.seed = rng();
  Item it = finish(kind, std::make_shared<BoxShape>(p), size, {{"palette_hsv", paletteJson(palette)}});
  it.palette = palette;
  return it;
}

Item randomBox(Rng& rng, double side_lo, double side_hi, double h_lo, double h_hi, const std::vector<Vec3>* palette = nullptr) {
  const Vec3 size(uniform(rng, side_lo, side_hi), uniform(rng, side_lo, side_hi), uniform(rng, h_lo, h_hi));
  return printedBox(rng, "box", size, palette ? *palette : randomPalette(rng));
}

Item cylinder(Rng& rng, double r, double h, const Vec3& body) {
  RevolveParams p;
  p.profile_z = {0, 0.003, h - 0.003, h};
  p.profile_r = {r - 0.002, r, r, r - 0.002};
  p.body_hsv = body;
  if (uniform(rng, 0, 1) < 0.5) {
    ColourBand b;
    b.z0 = uniform(rng, 0.15, 0.5) * h;
    b.z1 = b.z0 + uniform(rng, 0.2, 0.4) * h;
    b.hsv = randomColour(rng);
    b.text = uniform(rng, 0, 1) < 0.5;
    p.bands.push_back(b);
  }
  p.top_hsv = uniform(rng, 0, 1) < 0.5 ? Vec3(0, 0, uniform(rng, 0.6, 0.8)) : Vec3(body.x(), body.y(), body.z() * 0.7);
  p.specular = uniform(rng, 0.1, 0.4);
  p.seed = rng();
  Item it = finish("cylinder", std::make_shared<RevolveShape>(p), {2 * r, 2 * r, h}, {{"body_hsv", hsvArray(body)}});
  it.round = true;
  it.palette = {body};
  return it;
}

Item ball(Rng& rng, double r, const Vec3& colour) {
  FruitParams p;
  p.a = p.c = r;
  p.hsv1 = colour;
  p.mix_bias = -1;
  p.hue_jitter = 3;
  p.specular = 0.15;
  p.seed = rng();
  Item it = finish("ball", std::make_shared<FruitShape>(p), {2 * r, 2 * r, 2 * r}, {{"hsv", hsvArray(colour)}});
  it.round = true;
  it.flat_top = false;
  it.palette = {colour};
  return it;
}

Item randomObject(Rng& rng, double scale = 1.0) {
  const double r = uniform(rng, 0, 1);
  if (r < 0.55) return randomBox(rng, 0.05 * scale, 0.2 * scale, 0.04, 0.25 * scale);
  if (r < 0.85) return cylinder(rng, uniform(rng, 0.025, 0.06), uniform(rng, 0.05, 0.22), randomColour(rng));
  return ball(rng, uniform(rng, 0.03, 0.06), randomColour(rng));
}

// A book lying flat: cover (printed on top) and spine in one colour, pages on the other three edges.
Item book(Rng& rng) {
  const double x = uniform(rng, 0.14, 0.3), y = uniform(rng, 0.1, 0.9 * x), z = uniform(rng, 0.015, 0.045);
  BoxParams p;
  p.size = {x, y, z};
  const Vec3 cover = randomColour(rng), pages(uniform(rng, 35, 50), uniform(rng, 0.05, 0.2), uniform(rng, 0.8, 0.95));
  p.faces[0] = p.faces[2] = p.faces[3] = oneColourFace(pages);
  p.faces[1] = oneColourFace(cover);
  std::vector<Vec3> palette{cover, randomColour(rng)};
  p.faces[4] = randomPackagePrint(rng, palette, uniformInt(rng, 2, 5));
  p.faces[4].background_hsv = cover;
  p.faces[5] = oneColourFace(cover);
  p.specular = 0.08;
  p.seed = rng();
  Item it = finish("book", std::make_shared<BoxShape>(p), p.size, {{"cover_hsv", hsvArray(cover)}});
  it.palette = palette;
  return it;
}

// A flat printed thing: edges of one colour, its top (and with both_covers its bottom) printed
// from a drawn palette with lo to hi elements.
Item flatPrint(Rng& rng, const std::string& kind, const Vec3& size, const Vec3& edges, int lo, int hi, bool both_covers,
               double shininess) {
  BoxParams p;
  p.size = size;
  for (auto& f : p.faces) f = oneColourFace(edges);
  const std::vector<Vec3> palette = randomPalette(rng);
  p.faces[4] = randomPackagePrint(rng, palette, uniformInt(rng, lo, hi));
  if (both_covers) p.faces[5] = randomPackagePrint(rng, palette, uniformInt(rng, lo, hi));
  p.specular = 0.3;
  p.shininess = shininess;
  p.seed = rng();
  Item it = finish(kind, std::make_shared<BoxShape>(p), p.size,
                   {{"edges_hsv", hsvArray(edges)}, {"palette_hsv", paletteJson(palette)}});
  it.palette = palette;
  return it;
}

// A DVD case: 19 x 13.5 x 1.4 cm, a plastic colour on the edges and a printed cover.
Item dvdCase(Rng& rng) {
  const Vec3 plastic = uniform(rng, 0, 1) < 0.6 ? Vec3(0, 0, uniform(rng, 0.05, 0.15)) : randomColour(rng);
  return flatPrint(rng, "dvd_case", {0.19, 0.135, 0.014}, plastic, 4, 9, false, 50);
}

// A catalogue or magazine: 6-12 mm thin, glossy print on both covers, white page edges.
Item catalogue(Rng& rng) {
  const Vec3 size(uniform(rng, 0.21, 0.3), uniform(rng, 0.15, 0.21), uniform(rng, 0.006, 0.012));
  return flatPrint(rng, "catalogue", size, {0, 0, uniform(rng, 0.85, 0.95)}, 6, 12, true, 40);
}

// A flat carrier: a tray or a board, one colour.
Item board(Rng& rng) {
  BoxParams p;
  p.size = {uniform(rng, 0.2, 0.35), uniform(rng, 0.15, 0.25), uniform(rng, 0.012, 0.03)};
  const Vec3 c = randomColour(rng);
  for (auto& f : p.faces) f = oneColourFace(c);
  p.specular = 0.1;
  p.seed = rng();
  Item it = finish("board", std::make_shared<BoxShape>(p), p.size, {{"hsv", hsvArray(c)}});
  it.palette = {c};
  return it;
}

// A hollow shape of revolution: `profile_r` over `profile_z` (fractions of the height from the
// base up), open at the top with walls `wall` thick and its inside floor `floor` above its base (a
// foot ring: a real bowl's is 8-15 mm up, above a table's noise band), its inside one colour (the
// body's or a light glaze). Draws in a fixed order: one draw per statement.
RevolveParams hollowParams(Rng& rng, std::vector<double> z, std::vector<double> r, double h, double wall,
                           double floor, const Vec3& body) {
  RevolveParams p;
  for (double& v : z) v *= h;
  p.profile_z = std::move(z);
  p.profile_r = std::move(r);
  p.body_hsv = body;
  p.wall = wall;
  p.floor = floor;
  p.inside_hsv = body;
  if (uniform(rng, 0, 1) >= 0.65) {
    const double value = uniform(rng, 0.8, 0.95), saturation = uniform(rng, 0, 0.06);
    p.inside_hsv = {uniform(rng, 0, 360), saturation, value};
  }
  p.specular = uniform(rng, 0.2, 0.5);
  p.shininess = 40;
  return p;
}

// The item of a hollow thing: round, nothing rests on its rim, standing on a disc of radius `foot`;
// scene_NNN.json records its colours, wall and floor.
Item hollowItem(const std::string& kind, RevolveParams p, std::uint64_t seed, const Vec3& size, double foot) {
  p.seed = seed;
  Item it = finish(kind, std::make_shared<RevolveShape>(p), size,
                   {{"body_hsv", hsvArray(p.body_hsv)}, {"inside_hsv", hsvArray(p.inside_hsv)}, {"wall_m", p.wall},
                    {"floor_m", p.floor}});
  it.round = true;
  it.flat_top = false;
  it.foot = foot;
  it.palette = {p.body_hsv};
  return it;
}

// A bowl: rim radius 5.5-9 cm, 4.5-8 cm high, its foot half to 0.6 of the rim, curving out.
Item bowl(Rng& rng) {
  const double R = uniform(rng, 0.055, 0.09), h = uniform(rng, 0.045, 0.08), r0 = uniform(rng, 0.45, 0.6) * R;
  const Vec3 body = randomColour(rng);
  std::vector<double> r;
  for (double f : {0.0, 0.35, 0.7, 0.9, 1.0}) r.push_back(r0 + f * (R - r0));
  const double floor = uniform(rng, 0.008, 0.015), wall = uniform(rng, 0.003, 0.005);
  const RevolveParams p = hollowParams(rng, {0, 0.15, 0.4, 0.7, 1}, r, h, wall, floor, body);
  return hollowItem("bowl", p, rng(), {2 * R, 2 * R, h}, r0);
}

// A mug: radius 3.5-4.5 cm, 8-11 cm high, a handle on its side; its footprint is the disc that
// holds the handle.
Item mug(Rng& rng) {
  const double r = uniform(rng, 0.035, 0.045), h = uniform(rng, 0.08, 0.11);
  const Vec3 body = randomColour(rng);
  const double floor = uniform(rng, 0.006, 0.012), wall = uniform(rng, 0.003, 0.004);
  RevolveParams p = hollowParams(rng, {0, 0.03, 1}, {r - 0.002, r, r}, h, wall, floor, body);
  p.handle = true;
  p.handle_radius = uniform(rng, 0.022, 0.03);
  p.handle_thickness = uniform(rng, 0.005, 0.007);
  p.handle_z = uniform(rng, 0.45, 0.55) * h;
  p.handle_hsv = body;
  if (uniform(rng, 0, 1) < 0.4) {
    ColourBand b;
    b.z0 = uniform(rng, 0.2, 0.4) * h;
    b.z1 = b.z0 + uniform(rng, 0.2, 0.4) * h;
    b.az0 = uniform(rng, -3, 0);
    b.az1 = b.az0 + uniform(rng, 1, 3);
    b.hsv = randomColour(rng);
    p.bands.push_back(b);
  }
  const double reach = r + p.handle_radius + p.handle_thickness;
  return hollowItem("mug", p, rng(), {2 * reach, 2 * reach, h}, r - 0.002);
}

// A plate: rim radius 9-13 cm, 1.5-2.5 cm high, a flat floor of 0.6-0.75 of the rim 6-11 mm up; a
// bowl or a mug can stand on its floor.
Item plate(Rng& rng) {
  const double R = uniform(rng, 0.09, 0.13), h = uniform(rng, 0.015, 0.025), r0 = uniform(rng, 0.6, 0.75) * R;
  const Vec3 body = randomColour(rng);
  const double wall = uniform(rng, 0.003, 0.004), floor = uniform(rng, 0.006, 0.011);
  const RevolveParams p = hollowParams(rng, {0, 0.3, 1}, {r0, r0 + 0.2 * (R - r0), R}, h, wall, floor, body);
  Item it = hollowItem("plate", p, rng(), {2 * R, 2 * R, h}, r0 - wall);
  it.floor = floor;
  return it;
}

// --- Placement ----------------------------------------------------------------------------------

// An oriented rectangle on the table (world x, y): what an object covers seen from above.
struct Footprint {
  Eigen::Vector2d c, half;
  double yaw = 0;
};

// Separating-axis test of two oriented rectangles, each grown by gap / 2.
bool overlap(const Footprint& a, const Footprint& b, double gap) {
  const Eigen::Vector2d axes[4] = {{std::cos(a.yaw), std::sin(a.yaw)}, {-std::sin(a.yaw), std::cos(a.yaw)},
                                   {std::cos(b.yaw), std::sin(b.yaw)}, {-std::sin(b.yaw), std::cos(b.yaw)}};
  auto radius = [&](const Footprint& f, const Eigen::Vector2d& n) {
    return f.half.x() * std::abs(std::cos(f.yaw) * n.x() + std::sin(f.yaw) * n.y()) +
           f.half.y() * std::abs(-std::sin(f.yaw) * n.x() + std::cos(f.yaw) * n.y());
  };
  for (const auto& n : axes)
    if (std::abs((b.c - a.c).dot(n)) > radius(a, n) + radius(b, n) + gap) return false;
  return true;
}

class Builder {
 public:
  explicit Builder(Rng& rng) : rng_(rng) {}
  SceneLayout L;

  // Adds `it` with its base centre at `pos` (world) turned by `yaw`; returns its index.
  int add(const Item& it, const Vec3& pos, double yaw, int rests_on = 0) {
    PlacedShape p;
    p.shape = it.model->shape.get();
    p.rotation = Eigen::AngleAxisd(yaw, Vec3::UnitZ()).toRotationMatrix();
    p.translation = pos;
    p.id = static_cast<int>(L.placed.size()) + 2;
    L.owned.push_back(it.model);
    L.models.push_back(it.model.get());
    L.placed.push_back(p);
    L.yaw.push_back(yaw);
    // rests_on: the k of the object it stands on, 0 for the table.
    L.relations.push_back({{"rests_on", rests_on}, {"touches", nlohmann::json::array()}});
    feet_.push_back(footprint(it, pos, yaw));
    base_.push_back(pos.z());
    top_.push_back(pos.z() + it.size.z());
    items_.push_back(it);
    return static_cast<int>(L.placed.size()) - 1;
  }

  static Footprint footprint(const Item& it, const Vec3& pos, double yaw) {
    return {pos.head<2>(), 0.5 * it.size.head<2>(), it.round ? 0.0 : yaw};
  }

  // Free of every object whose height range meets [z0, z1] (but `skip`), with `gap` between.
  bool clear(const Footprint& f, double z0, double z1, double gap, int skip = -1) const {
    for (std::size_t j = 0; j < feet_.size(); ++j)
      if (static_cast<int>(j) != skip && base_[j] < z1 - 1e-3 && top_[j] > z0 + 1e-3 && overlap(f, feet_[j], gap))
        return false;
    return true;
  }
  bool onTable(const Footprint& f, double margin) const {
    const double rx = f.half.x() * std::abs(std::cos(f.yaw)) + f.half.y() * std::abs(std::sin(f.yaw));
    const double ry = f.half.x() * std::abs(std::sin(f.yaw)) + f.half.y() * std::abs(std::cos(f.yaw));
    return f.c.x() - rx > L.table.x0 + margin && f.c.x() + rx < L.table.x1 - margin &&
           f.c.y() - ry > L.table.y0 + margin && f.c.y() + ry < L.table.y1 - margin;
  }

  // On the table within `radius` of `centre`, clear of the others by `gap`; -1 when it found no room.
  int placeFree(const Item& it, const Vec3& centre, double radius, double gap) {
    for (int attempt = 0; attempt < 200; ++attempt) {
      const double rad = radius * std::sqrt(uniform(rng_, 0, 1)), ang = uniform(rng_, 0, 2 * kPi);
      const Vec3 pos(centre.x() + rad * std::cos(ang), centre.y() + rad * std::sin(ang), 0);
      const double yaw = uniform(rng_, -kPi, kPi);
      const Footprint f = footprint(it, pos, yaw);
      if (onTable(f, 0.01) && clear(f, 0, it.size.z(), gap)) return add(it, pos, yaw);
    }
    return -1;
  }

  // On top of object `carrier`, its centre over the carrier's top (inset by `inset` of the upper
  // object's half extents: 1 keeps it wholly on the carrier, 0 lets it overhang up to its centre).
  int placeOn(const Item& it, int carrier, double inset, double gap) {
    const Item& c = items_[static_cast<std::size_t>(carrier)];
    if (!c.flat_top) return -1;
    const Footprint& cf = feet_[static_cast<std::size_t>(carrier)];
    const double z = top_[static_cast<std::size_t>(carrier)];
    for (int attempt = 0; attempt < 60; ++attempt) {
      const double dyaw = it.round ? 0.0 : uniform(rng_, -0.25, 0.25) * (attempt < 30 ? 1 : 0);
      const double yaw = cf.yaw + dyaw;
      const double ex = 0.5 * (std::abs(std::cos(dyaw)) * it.size.x() + std::abs(std::sin(dyaw)) * it.size.y());
      const double ey = 0.5 * (std::abs(std::sin(dyaw)) * it.size.x() + std::abs(std::cos(dyaw)) * it.size.y());
      const double hx = (c.round ? 0.7 : 1.0) * cf.half.x() - inset * ex, hy = (c.round ? 0.7 : 1.0) * cf.half.y() - inset * ey;
      if (hx < 0 || hy < 0) continue;
      const double ox = uniform(rng_, -hx, hx), oy = uniform(rng_, -hy, hy);
      const Eigen::Vector2d off(std::cos(cf.yaw) * ox - std::sin(cf.yaw) * oy, std::sin(cf.yaw) * ox + std::cos(cf.yaw) * oy);
      const Vec3 pos(cf.c.x() + off.x(), cf.c.y() + off.y(), z);
      const Footprint f = footprint(it, pos, yaw);
      if (onTable(f, 0.0) && clear(f, z, z + it.size.z(), gap, carrier))
        return add(it, pos, yaw, L.placed[static_cast<std::size_t>(carrier)].id);
    }
    return -1;
  }

  // Standing on the floor of the round, hollow `carrier` (a plate), its foot wholly on the floor.
  int placeOnFloor(const Item& it, int carrier, double gap) {
    const Item& c = items_[static_cast<std::size_t>(carrier)];
    const Footprint& cf = feet_[static_cast<std::size_t>(carrier)];
    const double z = base_[static_cast<std::size_t>(carrier)] + c.floor, room = c.foot - it.foot;
    for (int attempt = 0; attempt < 30 && room >= 0; ++attempt) {
      const double rad = room * std::sqrt(uniform(rng_, 0, 1)), ang = uniform(rng_, 0, 2 * kPi);
      const Vec3 pos(cf.c.x() + rad * std::cos(ang), cf.c.y() + rad * std::sin(ang), z);
      const double yaw = uniform(rng_, -kPi, kPi);
      const Footprint f = footprint(it, pos, yaw);
      if (onTable(f, 0.0) && clear(f, z, z + it.size.z(), gap, carrier))
        return add(it, pos, yaw, L.placed[static_cast<std::size_t>(carrier)].id);
    }
    return -1;
  }

  // In contact with object `a`, beside it along one of its axes (boxes turned alike, so the faces
  // meet), within 2 mm, clear of the others by `gap`; -1 when it found no side with room.
  int placeTouching(const Item& it, int a, double gap = 0.01) {
    const Item& ia = items_[static_cast<std::size_t>(a)];
    const Footprint& fa = feet_[static_cast<std::size_t>(a)];
    for (int attempt = 0; attempt < 12; ++attempt) {
      const int side = uniformInt(rng_, 0, 3);
      const double yaw = ia.round ? uniform(rng_, -kPi, kPi) : fa.yaw;
      const double axis = yaw + side * kPi / 2;
      const bool along_x = side % 2 == 0;
      const double ra = ia.round ? 0.5 * ia.size.x() : (along_x ? fa.half.x() : fa.half.y());
      const double rb = it.round ? 0.5 * it.size.x() : 0.5 * (along_x ? it.size.x() : it.size.y());
      const double slide = ia.round || it.round ? 0.0
                                                : uniform(rng_, -0.5, 0.5) * (along_x ? fa.half.y() : fa.half.x());
      const double d = ra + rb + uniform(rng_, 0.0, 0.002);
      const Vec3 pos(fa.c.x() + d * std::cos(axis) - slide * std::sin(axis),
                     fa.c.y() + d * std::sin(axis) + slide * std::cos(axis), 0);
      const Footprint f = footprint(it, pos, yaw);
      if (onTable(f, 0.01) && clear(f, 0, it.size.z(), gap, a)) {
        const int b = add(it, pos, yaw);
        touch(a, b);
        return b;
      }
    }
    return -1;
  }

  void touch(int a, int b) {
    L.relations[static_cast<std::size_t>(a)]["touches"].push_back(L.placed[static_cast<std::size_t>(b)].id);
    L.relations[static_cast<std::size_t>(b)]["touches"].push_back(L.placed[static_cast<std::size_t>(a)].id);
  }
  const Item& item(int i) const { return items_[static_cast<std::size_t>(i)]; }
  int count() const { return static_cast<int>(items_.size()); }

 private:
  Rng& rng_;
  std::vector<Footprint> feet_;
  std::vector<double> base_, top_;
  std::vector<Item> items_;
};

// A table of a drawn colour, wood-grained or plain, 1.6 x 1.0 m by default.
void drawTable(Rng& rng, SupportPlane& t) {
  t.x0 = -0.8; t.x1 = 0.8; t.y0 = -0.5; t.y1 = 0.5;
  const Vec3 a(uniform(rng, 0, 360), uniform(rng, 0.02, 0.45), uniform(rng, 0.3, 0.85));
  t.hsv_a = a;
  t.hsv_b = {a.x() + uniform(rng, -8, 8), std::min(1.0, a.y() + 0.04), a.z() * uniform(rng, 0.8, 0.95)};
  t.grain = uniform(rng, 0, 1) < 0.4 ? uniform(rng, 40, 90) : 0.0;
  t.seed = rng();
}

void drawCamera(Rng& rng, SceneLayout& L, const Vec3& target, std::array<double, 2> dist, std::array<double, 2> elev_deg,
                double az_deg) {
  const double d = uniform(rng, dist[0], dist[1]), elev = uniform(rng, elev_deg[0], elev_deg[1]) * kPi / 180;
  const double az = uniform(rng, -az_deg, az_deg) * kPi / 180;
  const Vec3 eye = target + d * Vec3(std::sin(az) * std::cos(elev), -std::cos(az) * std::cos(elev), std::sin(elev));
  L.camera = CameraPose::lookAt(eye, target, gaussian(rng, 0.03));
  L.light.to_light = Vec3(uniform(rng, -0.6, 0.6), uniform(rng, -0.6, 0.4), uniform(rng, 0.7, 1.0)).normalized();
  drawCaptureConditions(rng, L.light, L.sensor);
}

Vec3 centreTarget(Rng& rng) { return {uniform(rng, -0.08, 0.08), uniform(rng, -0.05, 0.1), 0}; }

// --- The groups -----------------------------------------------------------------------------------

// A box on a box, things on books or boards: each stack's upper object rests wholly on its carrier.
void stacked(Builder& b, Rng& rng) {
  const Vec3 c = centreTarget(rng);
  for (int s = uniformInt(rng, 1, 3); s > 0; --s) {
    const double r = uniform(rng, 0, 1);
    const Item carrier = r < 0.35 ? book(rng) : r < 0.55 ? board(rng) : randomBox(rng, 0.1, 0.25, 0.05, 0.18);
    // The first carrier stands on an empty table and always finds room, and an upper object
    // drawn smaller than its carrier always fits on it: every scene holds a stack.
    const int ci = b.placeFree(carrier, c, 0.22, 0.03);
    if (ci < 0) continue;
    int under = ci;
    for (int level = 0; level < (uniform(rng, 0, 1) < 0.25 ? 2 : 1); ++level) {
      const Vec3 cs = b.item(under).size;
      const double m = std::min(cs.x(), cs.y());
      Item upper = uniform(rng, 0, 1) < 0.6 || m < 0.07
                       ? printedBox(rng, "box", {uniform(rng, 0.4, 0.85) * cs.x(), uniform(rng, 0.4, 0.85) * cs.y(),
                                                 uniform(rng, 0.04, 0.2)}, randomPalette(rng))
                       : cylinder(rng, uniform(rng, 0.025, std::max(0.026, 0.4 * m)), uniform(rng, 0.06, 0.2),
                                  randomColour(rng));
      const int ui = b.placeOn(upper, under, 1.0, 0.01);
      if (ui < 0) break;
      under = ui;
    }
  }
  for (int s = uniformInt(rng, 1, 2); s > 0; --s) b.placeFree(randomObject(rng), c, 0.25, 0.02);
  drawCamera(rng, b.L, c + Vec3(0, 0, 0.05), {0.75, 1.2}, {30, 65}, 55);
}

// Side by side in contact: rows of two or three, half of them of one colour (the same print or body).
void touching(Builder& b, Rng& rng) {
  const Vec3 c = centreTarget(rng);
  for (int row = uniformInt(rng, 2, 3); row > 0; --row) {
    Item first = uniform(rng, 0, 1) < 0.65 ? randomBox(rng, 0.05, 0.18, 0.05, 0.22)
                                          : cylinder(rng, uniform(rng, 0.025, 0.06), uniform(rng, 0.06, 0.22), randomColour(rng));
    int prev = b.placeFree(first, c, 0.22, 0.03);
    if (prev < 0) continue;
    const bool same = uniform(rng, 0, 1) < 0.5;
    for (int n = uniformInt(rng, 1, 2); n > 0; --n) {
      const Item& p = b.item(prev);
      // One colour: the same kind and print (or body colour) as its neighbour, another size.
      const bool box = same ? !p.round : uniform(rng, 0, 1) < 0.65;
      Item next = box
                      ? randomBox(rng, 0.05, 0.18, 0.05, 0.22, same ? &p.palette : nullptr)
                      : cylinder(rng, uniform(rng, 0.025, 0.06), uniform(rng, 0.06, 0.22), same ? p.palette[0] : randomColour(rng));
      const int ni = b.placeTouching(next, prev);
      if (ni < 0) break;
      prev = ni;
    }
  }
  drawCamera(rng, b.L, c + Vec3(0, 0, 0.05), {0.75, 1.2}, {30, 65}, 55);
}

// Thin flat things lying on the table (books, DVD cases, catalogues), each kind at least once
// when there are three or more, and sometimes an ordinary object beside them.
void thin(Builder& b, Rng& rng) {
  const Vec3 c = centreTarget(rng);
  std::vector<int> kinds{0, 1, 2};
  std::shuffle(kinds.begin(), kinds.end(), rng);
  const int n = uniformInt(rng, 2, 4);
  for (int i = 0; i < n; ++i) {
    const int k = i < 3 ? kinds[static_cast<std::size_t>(i)] : uniformInt(rng, 0, 2);
    b.placeFree(k == 0 ? book(rng) : k == 1 ? dvdCase(rng) : catalogue(rng), c, 0.25, 0.02);
  }
  if (uniform(rng, 0, 1) < 0.5) b.placeFree(randomObject(rng), c, 0.25, 0.02);
  drawCamera(rng, b.L, c, {0.75, 1.2}, {35, 70}, 55);
}

// A heap: small objects packed within a few millimetres of each other, and one to three more on
// top, overhanging their carrier (their centre well over its top), so that neighbours hide parts of each other.
void heaps(Builder& b, Rng& rng) {
  const Vec3 c = centreTarget(rng);
  // The base: each object against one placed before it (3 mm from the rest), else near them.
  for (int n = uniformInt(rng, 4, 6); n > 0; --n) {
    const Item it = randomObject(rng, 0.7);
    if (b.count() == 0 || b.placeTouching(it, uniformInt(rng, 0, b.count() - 1), 0.003) < 0)
      b.placeFree(it, c, 0.15, 0.004);
  }
  const int base = b.count();
  for (int want = uniformInt(rng, 1, 3), tries = 0; want > 0 && tries < 20 && base > 0; ++tries) {
    const Item top = uniform(rng, 0, 1) < 0.7 ? randomBox(rng, 0.05, 0.14, 0.03, 0.08)
                                              : cylinder(rng, uniform(rng, 0.025, 0.045), uniform(rng, 0.05, 0.12), randomColour(rng));
    want -= b.placeOn(top, uniformInt(rng, 0, base - 1), 0.25, 0.002) >= 0;
  }
  drawCamera(rng, b.L, c + Vec3(0, 0, 0.05), {0.75, 1.15}, {30, 60}, 55);
}

// Hollow things: 1-2 bowls, up to 2 mugs, half the scenes a plate with a bowl or a mug on its
// floor, and 1-3 ordinary objects; half the bowls and mugs against something placed before them.
// The camera from 25-70 degrees, so that some look into them and some at their side.
void hollow(Builder& b, Rng& rng) {
  const Vec3 c = centreTarget(rng);
  if (uniform(rng, 0, 1) < 0.5) {
    const int pi = b.placeFree(plate(rng), c, 0.2, 0.03);
    if (pi >= 0) b.placeOnFloor(uniform(rng, 0, 1) < 0.6 ? bowl(rng) : mug(rng), pi, 0.01);
  }
  for (int n = uniformInt(rng, 1, 3); n > 0; --n) b.placeFree(randomObject(rng), c, 0.24, 0.02);
  const int bowls = uniformInt(rng, 1, 2), mugs = uniformInt(rng, 0, 2);
  for (int n = 0; n < bowls + mugs; ++n) {
    const Item it = n < bowls ? bowl(rng) : mug(rng);
    if (b.count() == 0 || uniform(rng, 0, 1) >= 0.5 || b.placeTouching(it, uniformInt(rng, 0, b.count() - 1), 0.01) < 0)
      b.placeFree(it, c, 0.24, 0.02);
  }
  drawCamera(rng, b.L, c + Vec3(0, 0, 0.04), {0.7, 1.15}, {25, 70}, 55);
}

// The structures behind the table, the table's edge and the floor below it: what a segmentation
// must leave out. Label 2 + kind.
enum Backdrop { kWall = 0, kSill = 1, kShelves = 2, kBlinds = 3, kTableEdge = 4, kFloorSurface = 5 };

void addBackground(SceneLayout& L, const std::shared_ptr<const Shape>& shape, const Vec3& pos, int kind,
                   const Eigen::Matrix3d& rot = Eigen::Matrix3d::Identity()) {
  if (L.background_shapes.empty() || L.background_shapes.back() != shape) L.background_shapes.push_back(shape);
  PlacedShape p;
  p.shape = shape.get();
  p.rotation = rot;
  p.translation = pos;
  p.id = kBackgroundId + kind;
  L.background.push_back(p);
}
std::shared_ptr<const Shape> slab(const Vec3& size, const Vec3& hsv, double specular = 0.05) {
  BoxParams p;
  p.size = size;
  for (auto& f : p.faces) f = oneColourFace(hsv);
  p.specular = specular;
  return std::make_shared<BoxShape>(p);
}

// The floor under the table (world z). Only the cropped group draws it; in the other groups it gives
// no return, as it did before the cropped group drew it, so their files are as they were.
constexpr double kFloor = -0.75;
// The top of the table's edge face, under the table's plane (which hides it from above).
constexpr double kEdgeBelowTop = 0.002;

// A wall of paint colour in the plane y = y, from the floor up, with an optional window hole
// [x0, x1] x [z0, z1] (through the glass the sensor gets no return).
void wall(SceneLayout& L, double y, const Vec3& paint, const double* window = nullptr) {
  const double t = 0.06, top = 1.9, half = 1.8;
  if (!window) {
    addBackground(L, slab({2 * half, t, top - kFloor}, paint), {0, y + t / 2, kFloor}, kWall);
    return;
  }
  const double x0 = window[0], x1 = window[1], z0 = window[2], z1 = window[3];
  addBackground(L, slab({2 * half, t, z0 - kFloor}, paint), {0, y + t / 2, kFloor}, kWall);
  addBackground(L, slab({2 * half, t, top - z1}, paint), {0, y + t / 2, z1}, kWall);
  addBackground(L, slab({x0 + half, t, z1 - z0}, paint), {(x0 - half) / 2, y + t / 2, z0}, kWall);
  addBackground(L, slab({half - x1, t, z1 - z0}, paint), {(x1 + half) / 2, y + t / 2, z0}, kWall);
}

void background(Builder& b, Rng& rng) {
  SceneLayout& L = b.L;
  L.table.y1 = uniform(rng, 0.22, 0.4);  // the back edge, not far behind the objects
  const Vec3 c(uniform(rng, -0.08, 0.08), L.table.y1 - uniform(rng, 0.16, 0.22), 0);
  for (int n = uniformInt(rng, 3, 5); n > 0; --n) b.placeFree(randomObject(rng), c, 0.18, 0.02);
  const Vec3 paint(uniform(rng, 0, 360), uniform(rng, 0.02, 0.25), uniform(rng, 0.55, 0.9));
  const int kind = uniformInt(rng, 0, 3);
  nlohmann::json parts = nlohmann::json::array();
  parts.push_back({{"label", 2 + kWall}, {"kind", "wall"}});
  const double y1 = L.table.y1;
  if (kind == kWall) {
    wall(L, y1 + uniform(rng, 0.0, 0.35), paint);
  } else if (kind == kSill) {
    // A window sill about the table's height behind it, the window above it.
    const double depth = uniform(rng, 0.12, 0.3), thick = uniform(rng, 0.03, 0.05), top = uniform(rng, 0.03, 0.15);
    const double width = uniform(rng, 1.0, 2.0);
    const Vec3 colour = uniform(rng, 0, 1) < 0.6 ? Vec3(0, 0, uniform(rng, 0.75, 0.95)) : randomColour(rng);
    addBackground(L, slab({width, depth, thick}, colour, 0.15), {uniform(rng, -0.1, 0.1), y1 + depth / 2 + 0.005, top - thick}, kSill);
    const double win[4] = {-width / 2 + 0.08, width / 2 - 0.08, top, top + uniform(rng, 0.6, 1.0)};
    wall(L, y1 + depth + 0.005, paint, win);
    parts.push_back({{"label", 2 + kSill}, {"kind", "window_sill"}, {"top_world_z", top}, {"depth_m", depth}});
  } else if (kind == kShelves) {
    // A shelf unit standing on the floor: sides, back, boards, and upright books on the boards.
    const double w = uniform(rng, 0.8, 1.6), d = uniform(rng, 0.25, 0.4), h = uniform(rng, 1.2, 2.0);
    const double front = y1 + uniform(rng, 0.03, 0.3), x = uniform(rng, -0.3, 0.3), t = 0.02;
    const Vec3 wood = uniform(rng, 0, 1) < 0.5 ? Vec3(uniform(rng, 20, 40), uniform(rng, 0.3, 0.6), uniform(rng, 0.35, 0.7))
                                               : Vec3(0, 0, uniform(rng, 0.8, 0.95));
    const auto side = slab({t, d, h}, wood), back = slab({w, 0.01, h}, wood), shelf = slab({w - 2 * t, d, t}, wood);
    addBackground(L, side, {x - w / 2 + t / 2, front + d / 2, kFloor}, kShelves);
    addBackground(L, side, {x + w / 2 - t / 2, front + d / 2, kFloor}, kShelves);
    addBackground(L, back, {x, front + d + 0.005, kFloor}, kShelves);
    const int boards = uniformInt(rng, 4, 6);
    const double pitch = (h - t) / (boards - 1);
    for (int i = 0; i < boards; ++i) {
      const double z = kFloor + i * pitch;
      addBackground(L, shelf, {x, front + d / 2, z}, kShelves);
      if (i == boards - 1) break;
      double at = x - w / 2 + t + 0.02;
      for (int k = uniformInt(rng, 0, 8); k > 0 && at < x + w / 2 - 0.08; --k) {
        const double bw = uniform(rng, 0.02, 0.05), bh = std::min(pitch - 0.03, uniform(rng, 0.16, 0.3));
        addBackground(L, slab({bw, uniform(rng, 0.14, std::min(0.24, d - 0.02)), bh}, randomColour(rng)),
                      {at + bw / 2, front + d / 2, z + t}, kShelves);
        at += bw + uniform(rng, 0.0, 0.03);
      }
    }
    wall(L, front + d + 0.02, paint);
    parts.push_back({{"label", 2 + kShelves}, {"kind", "shelves"}, {"boards", boards}, {"front_world_y", front}});
  } else {
    // Hanging blinds: horizontal slats 2.5 cm deep, tilted alike, from above the frame down to a
    // little above the table, in front of a window.
    const double width = uniform(rng, 0.9, 2.0), pitch = uniform(rng, 0.02, 0.024), tilt = uniform(rng, 15, 75);
    const double bottom = uniform(rng, 0.05, 0.4), y = y1 + uniform(rng, 0.03, 0.2);
    const Vec3 colour = uniform(rng, 0, 1) < 0.6 ? Vec3(uniform(rng, 30, 50), uniform(rng, 0.02, 0.15), uniform(rng, 0.75, 0.95))
                                                 : randomColour(rng);
    const auto s = slab({width, 0.025, 0.002}, colour, 0.1);
    const Eigen::Matrix3d rot = Eigen::AngleAxisd(tilt * kPi / 180, Vec3::UnitX()).toRotationMatrix();
    int slats = 0;
    for (double z = 1.4; z >= bottom; z -= pitch, ++slats) addBackground(L, s, {0, y, z}, kBlinds, rot);
    const double win[4] = {-width / 2, width / 2, bottom - 0.05, 1.4};
    wall(L, y + 0.08, paint, win);
    parts.push_back({{"label", 2 + kBlinds}, {"kind", "blinds"}, {"slats", slats}, {"tilt_deg", tilt}, {"bottom_world_z", bottom}});
  }
  L.background_json = parts;
  // Lower and a little further, so that what stands behind the table is in view.
  drawCamera(rng, L, c + Vec3(0, 0, 0.12), {0.85, 1.25}, {18, 36}, 35);
}

// Near a table edge, the camera close and aimed off the objects, so that the image border cuts
// some of them and the table's edge is in view.
void cropped(Builder& b, Rng& rng) {
  SceneLayout& L = b.L;
  const int edge = uniformInt(rng, 0, 2);  // 0 front, 1 left, 2 right
  Vec3 c(uniform(rng, -0.15, 0.15), uniform(rng, -0.15, 0.15), 0);
  const double in = uniform(rng, 0.14, 0.24);
  if (edge == 0) c.y() = L.table.y0 + in;
  else if (edge == 1) c.x() = L.table.x0 + in;
  else c.x() = L.table.x1 - in;
  for (int n = uniformInt(rng, 3, 5); n > 0; --n) b.placeFree(randomObject(rng), c, 0.24, 0.02);
  const double off = uniform(rng, 0.1, 0.22), ang = uniform(rng, 0, 2 * kPi);
  drawCamera(rng, L, c + Vec3(off * std::cos(ang), off * std::sin(ang), 0.04), {0.6, 0.9}, {35, 65}, 55);
  // A real table's edge is a face a few centimetres thick, and beyond it the sensor sees the floor.
  const double thick = uniform(rng, 0.018, 0.045);
  const double edge_value = L.table.hsv_a.z() * uniform(rng, 0.7, 1.0);
  addBackground(L, slab({L.table.x1 - L.table.x0, L.table.y1 - L.table.y0, thick}, {L.table.hsv_a.x(), L.table.hsv_a.y(), edge_value}),
                {(L.table.x0 + L.table.x1) / 2, (L.table.y0 + L.table.y1) / 2, -thick - kEdgeBelowTop}, kTableEdge);
  const double floor_hue = uniform(rng, 0, 360), floor_sat = uniform(rng, 0.0, 0.3);
  const double floor_value = uniform(rng, 0.25, 0.7);
  addBackground(L, slab({6, 6, 0.02}, {floor_hue, floor_sat, floor_value}), {0, 0, kFloor - 0.02}, kFloorSurface);
  L.background_json = nlohmann::json::array(
      {{{"label", 2 + kTableEdge}, {"kind", "table_edge"}, {"thickness_m", thick}},
       {{"label", 2 + kFloorSurface}, {"kind", "floor"}, {"top_world_z", kFloor}}});
}

}  // namespace

std::vector<std::string> clutterGroups() {
  return {"stacked", "touching", "thin", "heaps", "background", "cropped", "hollow"};
}

SceneLayout drawClutterLayout(const std::string& group, Rng& rng) {
  Builder b(rng);
  drawTable(rng, b.L.table);
  if (group == "stacked") stacked(b, rng);
  else if (group == "touching") touching(b, rng);
  else if (group == "thin") thin(b, rng);
  else if (group == "heaps") heaps(b, rng);
  else if (group == "background") background(b, rng);
  else if (group == "cropped") cropped(b, rng);
  else if (group == "hollow") hollow(b, rng);
  else throw std::invalid_argument("drawClutterLayout: unknown group " + group);
  b.L.class_objects = static_cast<int>(b.L.placed.size());
  return std::move(b.L);
}

bool clutterFrameAccepted(const std::string& group, const RenderedFrame& fr) {
  const int W = fr.width(), H = fr.height();
  if (group == "cropped") {
    // An object on the image border along at least 10 pixels, and 3 % of the frame beyond the table
    // (the table's edge, the floor or no return).
    int border = 0, beyond = 0;
    for (int v = 0; v < H; ++v)
      for (int u = 0; u < W; ++u) {
        const int id = fr.id[static_cast<std::size_t>(v) * static_cast<std::size_t>(W) + static_cast<std::size_t>(u)];
        const int seen = fr.visible_id[static_cast<std::size_t>(v) * static_cast<std::size_t>(W) + static_cast<std::size_t>(u)];
        const bool edge = u == 0 || v == 0 || u == W - 1 || v == H - 1;
        border += edge && id >= 2 && id < kBackgroundId;
        beyond += seen < 0 || seen >= kBackgroundId;
      }
    return border >= 10 && beyond >= W * H * 3 / 100;
  }
  if (group == "background") {
    // What stands behind the table fills at least 5 % of the frame.
    const auto n = std::count_if(fr.id.begin(), fr.id.end(), [](int id) { return id >= kBackgroundId; });
    return n >= static_cast<long>(W) * H / 20;
  }
  return true;
}

}  // namespace ccvfh::synth
