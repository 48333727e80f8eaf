#include "synth/catalogue.hpp"

#include "io/feature_table.hpp"
#include "io/math_constants.hpp"

#include <cmath>

#include <Eigen/Geometry>

namespace ccvfh::synth {
namespace {


nlohmann::json hsvJson(const Vec3& c) { return {c.x(), c.y(), c.z()}; }

Vec3 randomHorizontal(Rng& rng) {
  const double a = uniform(rng, 0, 2 * kPi);
  return {std::cos(a), std::sin(a), 0};
}

// A fruit lying on its side a little: rotation about a horizontal axis, and the height of the
// ellipsoid's centre above the support for that tilt (bumps ignored).
void restFruit(ObjectModel& m, const FruitParams& p, Rng& rng, double max_tilt_deg) {
  const double tilt = uniform(rng, 0, max_tilt_deg) * kPi / 180;
  const Vec3 axis = randomHorizontal(rng);
  m.rest_rotation = Eigen::AngleAxisd(tilt, axis).toRotationMatrix();
  const double centre_height = std::sqrt(p.a * p.a * std::sin(tilt) * std::sin(tilt) + p.c * p.c * std::cos(tilt) * std::cos(tilt));
  m.rest_height = centre_height - (m.rest_rotation * Vec3(0, 0, p.c)).z();
}

nlohmann::json fruitJson(const FruitParams& p) {
  return {{"shape", "ellipsoid with relief"}, {"semi_axes_m", {p.a, p.a, p.c}}, {"dimple_top", p.dimple_top},
          {"dimple_bottom", p.dimple_bottom}, {"lobes", p.lobes}, {"lobe_amplitude", p.lobe_amp},
          {"colour1_hsv", hsvJson(p.hsv1)}, {"colour2_hsv", hsvJson(p.hsv2)}, {"colour2_bias", p.mix_bias},
          {"streaks", p.streaks}, {"specular", p.specular}};
}

ObjectModel makeApple(int i, Rng& rng) {
  FruitParams p;
  p.a = uniform(rng, 0.034, 0.044);
  p.c = p.a * uniform(rng, 0.8, 0.98);
  p.dimple_top = uniform(rng, 0.07, 0.14);
  p.dimple_top_width = uniform(rng, 0.05, 0.09);
  p.dimple_bottom = uniform(rng, 0.03, 0.07);
  p.lobes = 5;
  p.lobe_amp = uniform(rng, 0.0, 0.025);
  p.lobe_phase = uniform(rng, 0, 2 * kPi);
  p.skew_dir = randomHorizontal(rng);
  p.skew = uniform(rng, 0, 0.05);
  p.squash_dir = randomHorizontal(rng);
  p.squash = uniform(rng, 0, 0.05);
  // Apples mix a red blush with yellow or green ground colour: the mixture (and its share)
  // is what sets them apart from tomatoes, whose red is uniform, more saturated and glossier.
  struct Look { double h1, s1, v1, h2, s2, v2, bias, streaks; };
  static const Look looks[] = {
      {356, 0.72, 0.52, 42, 0.70, 0.75, -0.30, 0.25},  // red delicious-like, yellow flecks
      {4, 0.78, 0.60, 48, 0.72, 0.80, -0.05, 0.60},    // gala-like: red streaks over yellow
      {70, 0.62, 0.62, 8, 0.70, 0.58, -0.20, 0.30},    // green-yellow with a red blush
      {350, 0.68, 0.40, 40, 0.62, 0.66, -0.35, 0.20},  // dark red
      {50, 0.68, 0.78, 10, 0.74, 0.62, 0.10, 0.50},    // golden with red cheeks
  };
  const Look& L = looks[(i - 1) % 5];
  p.hsv1 = {L.h1 + gaussian(rng, 4), L.s1 + gaussian(rng, 0.04), L.v1 + gaussian(rng, 0.04)};
  p.hsv2 = {L.h2 + gaussian(rng, 4), L.s2 + gaussian(rng, 0.04), L.v2 + gaussian(rng, 0.04)};
  p.mix_bias = L.bias + gaussian(rng, 0.05);
  p.mix_noise = 0.55;
  p.mix_freq = uniform(rng, 1.5, 2.5);
  p.streaks = L.streaks;
  p.hue_jitter = 5;
  p.speckle = 0.25;  // light lenticels
  p.speckle_freq = 45;
  p.stem_size = uniform(rng, 0.01, 0.02);
  p.stem_hsv = {28, 0.6, 0.28};
  p.specular = uniform(rng, 0.06, 0.14);
  p.shininess = 25;
  p.seed = rng();
  ObjectModel m;
  m.category = "apple";
  m.instance = "apple_" + std::to_string(i);
  m.shape = std::make_shared<FruitShape>(p);
  restFruit(m, p, rng, 20);
  m.description = fruitJson(p);
  return m;
}

ObjectModel makeTomato(int i, Rng& rng) {
  FruitParams p;
  p.a = uniform(rng, 0.034, 0.044);        // same range as the apples: shape must not tell them apart
  p.c = p.a * uniform(rng, 0.78, 0.95);
  p.dimple_top = uniform(rng, 0.03, 0.09);
  p.dimple_top_width = uniform(rng, 0.05, 0.09);
  p.dimple_bottom = uniform(rng, 0.01, 0.04);
  p.lobes = uniformInt(rng, 5, 6);
  p.lobe_amp = uniform(rng, 0.01, 0.03);
  p.lobe_phase = uniform(rng, 0, 2 * kPi);
  p.skew_dir = randomHorizontal(rng);
  p.skew = uniform(rng, 0, 0.03);
  p.squash_dir = randomHorizontal(rng);
  p.squash = uniform(rng, 0, 0.04);
  const bool unripe = i % 4 == 3;  // some tomatoes still orange-yellow in places
  p.hsv1 = {uniform(rng, -4, 7), uniform(rng, 0.78, 0.93), uniform(rng, 0.55, 0.75)};
  p.hsv2 = unripe ? Vec3(uniform(rng, 22, 32), 0.82, 0.75) : Vec3(p.hsv1.x() + uniform(rng, 6, 12), 0.85, 0.7);
  p.mix_bias = unripe ? -0.25 : -0.45;
  p.mix_noise = 0.45;
  p.mix_freq = 1.8;
  p.hue_jitter = 3;
  p.speckle = 0;
  p.stem_size = uniform(rng, 0.04, 0.07);
  p.calyx_star = true;
  p.stem_hsv = {uniform(rng, 85, 105), 0.6, 0.35};
  p.specular = uniform(rng, 0.25, 0.4);   // glossy skin: bright highlights lift V, drop S
  p.shininess = 60;
  p.seed = rng();
  ObjectModel m;
  m.category = "tomato";
  m.instance = "tomato_" + std::to_string(i);
  m.shape = std::make_shared<FruitShape>(p);
  restFruit(m, p, rng, 12);
  m.description = fruitJson(p);
  return m;
}

// Real limes (5-6 cm) are smaller than oranges (7-9 cm); here the ranges overlap by more than
// half on purpose, so that size alone does not separate them (docs/synth.md).
ObjectModel makeCitrus(bool lime, int i, Rng& rng) {
  FruitParams p;
  p.a = lime ? uniform(rng, 0.029, 0.039) : uniform(rng, 0.032, 0.043);
  p.c = p.a * (lime ? uniform(rng, 0.94, 1.08) : uniform(rng, 0.9, 1.02));
  p.dimple_top = uniform(rng, 0.0, 0.03);
  p.dimple_bottom = uniform(rng, 0.0, 0.02);
  p.squash_dir = randomHorizontal(rng);
  p.squash = uniform(rng, 0, 0.03);
  if (lime) {
    p.hsv1 = {uniform(rng, 80, 100), uniform(rng, 0.62, 0.85), uniform(rng, 0.38, 0.58)};
    p.hsv2 = {uniform(rng, 62, 72), 0.65, 0.62};
    p.stem_hsv = {55, 0.45, 0.4};
  } else {
    p.hsv1 = {uniform(rng, 24, 33), uniform(rng, 0.84, 0.95), uniform(rng, 0.75, 0.9)};
    p.hsv2 = {p.hsv1.x() + 6, 0.9, 0.85};
    p.stem_hsv = {70, 0.5, 0.35};
  }
  p.mix_bias = -0.4;
  p.mix_noise = 0.4;
  p.hue_jitter = 3;
  p.speckle = -0.12;  // oil glands: small dark dots
  p.speckle_freq = 70;
  p.pores = 0.3;
  p.stem_size = 0.006;
  p.specular = uniform(rng, 0.1, 0.2);
  p.shininess = 30;
  p.seed = rng();
  ObjectModel m;
  m.category = lime ? "lime" : "orange";
  m.instance = m.category + "_" + std::to_string(i);
  m.shape = std::make_shared<FruitShape>(p);
  restFruit(m, p, rng, 15);
  m.description = fruitJson(p);
  return m;
}

ObjectModel makeBox(bool cereal, int i, Rng& rng) {
  BoxParams p;
  Vec3 size;
  bool lying = false;
  if (cereal) {
    size = {uniform(rng, 0.18, 0.23), uniform(rng, 0.05, 0.075), uniform(rng, 0.26, 0.32)};
  } else {
    size = {uniform(rng, 0.09, 0.2), uniform(rng, 0.03, 0.07), uniform(rng, 0.1, 0.2)};
    lying = uniform(rng, 0, 1) < 0.5;
    if (lying) size = {size.x(), size.z(), size.y()};
  }
  p.size = size;
  // A package's print: a small brand palette (2-4 hues) over every face.
  std::vector<Vec3> palette;
  const int colours = uniformInt(rng, 3, 5);
  for (int c = 0; c < colours; ++c)
    palette.push_back(uniform(rng, 0, 1) < 0.2 ? Vec3(0, 0, uniform(rng, 0.85, 1.0))
                                               : Vec3(uniform(rng, 0, 360), uniform(rng, 0.55, 0.95), uniform(rng, 0.45, 0.95)));
  for (int f = 0; f < 6; ++f) {
    const double area = (f < 2 ? size.y() * size.z() : f < 4 ? size.x() * size.z() : size.x() * size.y());
    const int elements = std::clamp(static_cast<int>(area / 0.003), 3, 12);
    p.faces[f] = randomPackagePrint(rng, palette, elements);
  }
  p.specular = uniform(rng, 0.05, 0.2);
  p.seed = rng();
  ObjectModel m;
  m.category = cereal ? "cereal_box" : "food_box";
  m.instance = m.category + "_" + std::to_string(i);
  m.shape = std::make_shared<BoxShape>(p);
  m.rest_rotation = Eigen::Matrix3d::Identity();
  m.rest_height = 0;
  nlohmann::json pal = nlohmann::json::array();
  for (const auto& c : palette) pal.push_back(hsvJson(c));
  m.description = {{"shape", "printed box"}, {"size_m", {size.x(), size.y(), size.z()}}, {"lying", lying},
                   {"palette_hsv", pal}};
  return m;
}

}  // namespace

std::vector<std::string> table1Categories() { return {"apple", "tomato", "lime", "orange", "cereal_box", "food_box"}; }
std::vector<std::string> table2Categories() { return {"bottle0", "cup", "ball", "others"}; }

std::vector<ObjectModel> table1Models(std::uint64_t seed) {
  std::vector<ObjectModel> out;
  const struct { const char* name; int count; } counts[] = {{"apple", 5}, {"tomato", 8}, {"lime", 4},
                                                             {"orange", 4}, {"cereal_box", 5}, {"food_box", 12}};
  for (const auto& c : counts)
    for (int i = 1; i <= c.count; ++i) {
      Rng rng(deriveSeed(seed, "model", {hashString(c.name), static_cast<std::uint64_t>(i)}));
      const std::string cat = c.name;
      if (cat == "apple") out.push_back(makeApple(i, rng));
      else if (cat == "tomato") out.push_back(makeTomato(i, rng));
      else if (cat == "lime" || cat == "orange") out.push_back(makeCitrus(cat == "lime", i, rng));
      else out.push_back(makeBox(cat == "cereal_box", i, rng));
    }
  return out;
}

namespace {

RevolveParams bottleProfile(bool variant) {
  RevolveParams p;
  if (!variant) {
    p.profile_z = {0, 0.004, 0.13, 0.15, 0.17, 0.185, 0.186, 0.205};
    p.profile_r = {0.031, 0.033, 0.033, 0.028, 0.016, 0.0135, 0.015, 0.015};
  } else {  // bottle2: a slightly slimmer, shorter bottle of the same family
    p.profile_z = {0, 0.004, 0.12, 0.145, 0.163, 0.178, 0.179, 0.196};
    p.profile_r = {0.029, 0.031, 0.031, 0.026, 0.015, 0.013, 0.0145, 0.0145};
  }
  return p;
}

ColourBand band(double z0, double z1, Vec3 hsv, bool text = false, double az0 = -4, double az1 = 4) {
  ColourBand b;
  b.z0 = z0; b.z1 = z1; b.hsv = hsv; b.text = text; b.az0 = az0; b.az1 = az1;
  return b;
}

ObjectModel standing(const std::string& cat, const std::string& inst, std::shared_ptr<const Shape> s, nlohmann::json d) {
  ObjectModel m;
  m.category = cat;
  m.instance = inst;
  m.shape = std::move(s);
  m.description = std::move(d);
  return m;
}

}  // namespace

std::vector<ObjectModel> table2Models() {
  std::vector<ObjectModel> out;
  const Vec3 green(150, 0.55, 0.42), red(355, 0.8, 0.68), white(40, 0.04, 0.93), cap(0, 0, 0.95);
  {  // bottle0: green bottle, red and white label, white cap
    RevolveParams p = bottleProfile(false);
    p.body_hsv = green;
    p.bands = {band(0.186, 0.3, cap), band(0.065, 0.095, red, true), band(0.045, 0.115, white, true)};
    p.seed = 101;
    out.push_back(standing("bottle0", "bottle0", std::make_shared<RevolveShape>(p),
                           {{"shape", "bottle"}, {"colours", "green body, red/white label, white cap"}}));
  }
  {  // cup: white mug with a red band and a handle
    RevolveParams p;
    p.profile_z = {0, 0.003, 0.095};
    p.profile_r = {0.034, 0.036, 0.042};
    p.body_hsv = white;
    p.bands = {band(0.03, 0.062, red)};
    p.top_hsv = {30, 0.35, 0.22};
    p.handle = true;
    p.handle_radius = 0.026;
    p.handle_thickness = 0.0065;
    p.handle_z = 0.05;
    p.handle_hsv = white;
    p.specular = 0.3;
    p.shininess = 50;
    p.seed = 102;
    out.push_back(standing("cup", "cup", std::make_shared<RevolveShape>(p),
                           {{"shape", "cup with handle"}, {"colours", "white, red band"}}));
  }
  {  // ball: yellow and blue gores
    FruitParams p;
    p.a = p.c = 0.045;
    p.hsv1 = p.hsv2 = {52, 0.85, 0.9};
    p.mix_bias = -1;
    p.mix_noise = 0;
    p.hue_jitter = 1;
    p.sectors = 6;
    p.sector_hsv = {218, 0.8, 0.6};
    p.specular = 0.25;
    p.shininess = 40;
    p.seed = 103;
    auto m = standing("ball", "ball", std::make_shared<FruitShape>(p), {{"shape", "sphere"}, {"colours", "yellow/blue gores"}});
    out.push_back(m);
  }
  {  // bottle1: bottle0's shape, another colour
    RevolveParams p = bottleProfile(false);
    p.body_hsv = {215, 0.65, 0.55};
    p.bands = {band(0.186, 0.3, {0, 0.85, 0.7}), band(0.045, 0.115, {50, 0.8, 0.88}, true)};
    p.seed = 104;
    out.push_back(standing("others", "bottle1", std::make_shared<RevolveShape>(p),
                           {{"shape", "bottle (as bottle0)"}, {"colours", "blue body, yellow label, red cap"}}));
  }
  {  // bottle2: similar shape; bottle0's label on one half, an orange label on the other
    RevolveParams p = bottleProfile(true);
    p.body_hsv = green;
    const double h = kPi / 2;
    p.bands = {band(0.179, 0.3, cap), band(0.06, 0.09, red, true, -h, h), band(0.04, 0.11, white, true, -h, h),
               band(0.04, 0.11, {30, 0.85, 0.82}, true)};
    p.seed = 105;
    out.push_back(standing("others", "bottle2", std::make_shared<RevolveShape>(p),
                           {{"shape", "bottle (slimmer, shorter)"},
                            {"colours", "green body; bottle0's label on the +x half, orange label on the other"}}));
  }
  {  // box: cup-sized, two faces printed like the cup (white, red band at the cup's height)
    BoxParams p;
    p.size = {0.08, 0.08, 0.1};
    FacePrint cupface;
    cupface.background_hsv = cupface.gradient_hsv = white;
    PrintElement redband;
    redband.kind = PrintElement::Stripe;
    redband.v0 = 1 - 0.062 / 0.1;
    redband.v1 = 1 - 0.03 / 0.1;
    redband.hsv = red;
    cupface.elements = {redband};
    FacePrint brown;
    brown.background_hsv = {30, 0.5, 0.5};
    brown.gradient_hsv = {28, 0.55, 0.42};
    PrintElement text;
    text.kind = PrintElement::Text;
    text.u0 = 0.1; text.u1 = 0.9; text.v0 = 0.2; text.v1 = 0.8; text.line = 0.06;
    text.hsv = {0, 0, 0.12};
    text.seed = 7;
    brown.elements = {text};
    p.faces[0] = p.faces[1] = cupface;
    p.faces[2] = p.faces[3] = brown;
    p.faces[4] = p.faces[5] = cupface;
    p.faces[4].elements.clear();
    p.faces[5].elements.clear();
    p.specular = 0.1;
    p.seed = 106;
    out.push_back(standing("others", "box", std::make_shared<BoxShape>(p),
                           {{"shape", "box 8 x 8 x 10 cm"}, {"colours", "two faces like the cup, two brown with text"}}));
  }
  return out;
}

std::vector<ObjectModel> distractorModels() {
  std::vector<ObjectModel> out;
  auto plainFace = [](Vec3 hsv) {
    FacePrint f;
    f.background_hsv = hsv;
    f.gradient_hsv = {hsv.x(), hsv.y(), hsv.z() * 0.85};
    return f;
  };
  {  // book: a purple cover with white text, lying flat (wider and flatter than any class)
    BoxParams p;
    p.size = {0.21, 0.15, 0.035};
    for (auto& f : p.faces) f = plainFace({280, 0.6, 0.45});
    PrintElement text;
    text.kind = PrintElement::Text;
    text.u0 = 0.15; text.u1 = 0.85; text.v0 = 0.2; text.v1 = 0.5; text.line = 0.08;
    text.hsv = {0, 0, 0.9};
    text.seed = 11;
    p.faces[4].elements = {text};
    p.seed = 201;
    out.push_back(standing(io::kUnknownLabel, "book", std::make_shared<BoxShape>(p),
                           {{"shape", "book 21 x 15 x 3.5 cm, lying flat"}, {"colours", "purple, white text"}}));
  }
  {  // vase: widening then narrowing, teal, taller than the cup and wider than the bottles
    RevolveParams p;
    p.profile_z = {0, 0.005, 0.07, 0.15, 0.2};
    p.profile_r = {0.035, 0.04, 0.058, 0.038, 0.05};
    p.body_hsv = {175, 0.6, 0.45};
    p.top_hsv = {175, 0.5, 0.15};
    p.specular = 0.35;
    p.shininess = 60;
    p.seed = 202;
    out.push_back(standing(io::kUnknownLabel, "vase", std::make_shared<RevolveShape>(p),
                           {{"shape", "vase, 20 cm"}, {"colours", "teal"}}));
  }
  {  // tin: a plain cylinder, magenta with a silver band
    RevolveParams p;
    p.profile_z = {0, 0.002, 0.118, 0.12};
    p.profile_r = {0.04, 0.042, 0.042, 0.04};
    p.body_hsv = {320, 0.7, 0.7};
    p.bands = {band(0.1, 0.12, {0, 0, 0.75})};
    p.top_hsv = {0, 0, 0.7};
    p.seed = 203;
    out.push_back(standing(io::kUnknownLabel, "tin", std::make_shared<RevolveShape>(p),
                           {{"shape", "cylinder 8.4 x 12 cm"}, {"colours", "magenta, silver band"}}));
  }
  {  // pencil case: a long, low box, dark slate
    BoxParams p;
    p.size = {0.2, 0.05, 0.045};
    for (auto& f : p.faces) f = plainFace({230, 0.3, 0.3});
    p.seed = 204;
    out.push_back(standing(io::kUnknownLabel, "pencil_case", std::make_shared<BoxShape>(p),
                           {{"shape", "box 20 x 5 x 4.5 cm"}, {"colours", "slate"}}));
  }
  return out;
}

}  // namespace ccvfh::synth
