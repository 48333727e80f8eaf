#pragma once
// The object models: the six Table I categories of the Washington RGB-D dataset (drawn per seed)
// and the six objects of the paper's own Table II experiment (fixed, so that the training
// captures and the scenes always show the same physical objects).
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "synth/shapes.hpp"

namespace ccvfh::synth {

struct ObjectModel {
  std::string category;   // folder name: apple, ..., food_box; bottle0, cup, ball, others
  std::string instance;   // apple_1, ...; bottle0, cup, ball, bottle1, bottle2, box
  std::shared_ptr<const Shape> shape;
  // How the object rests on the turntable / table: rotation applied before the turntable angle
  // (fruit lie slightly tilted) and the height of the object frame's origin above the surface.
  Eigen::Matrix3d rest_rotation = Eigen::Matrix3d::Identity();
  double rest_height = 0;
  nlohmann::json description;  // the drawn parameters, for the manifest
};

// Real instance counts of the Washington dataset: 5 apples, 8 tomatoes, 4 limes, 4 oranges,
// 5 cereal boxes, 12 food boxes.
std::vector<std::string> table1Categories();
std::vector<ObjectModel> table1Models(std::uint64_t seed);

// Classes bottle0, cup, ball, others (instances bottle1, bottle2, box).
std::vector<std::string> table2Categories();
std::vector<ObjectModel> table2Models();

// Shapes and colours that belong to no Table II class (a book, a vase, a tin, a pencil case),
// for the open-set check (`ccvfh-synth scenes --distractors N`); their class is io::kUnknownLabel,
// what a classifier should call them.
std::vector<ObjectModel> distractorModels();

}  // namespace ccvfh::synth
