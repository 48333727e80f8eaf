// What a trained or loaded model does with features: refuse those it was not trained for, and
// classify the others from its decision functions and novelty (no OpenCV).
#include <stdexcept>

#include "io/input_error.hpp"
#include "learn/svm_classifier.hpp"

namespace ccvfh::learn {

void SvmClassifier::checkCompatible(const io::FeatureTable& t, const std::string& file) const {
  if (t.descriptor != descriptor || t.dimension != dimension)
    throw io::InputError(file, "holds " + t.descriptor + " features of dimension " + std::to_string(t.dimension) +
                                   " but the model was trained on " + descriptor + " of dimension " +
                                   std::to_string(dimension),
                         "describe the objects with --descriptor " + descriptor + " or use a model trained on " +
                             t.descriptor);
  if (t.parameters != parameters)
    throw io::InputError(file, "descriptor parameters " + t.parameters.dump() + " differ from the model's " +
                                   parameters.dump(),
                         "describe the objects with the same settings as the training set");
}

std::vector<Prediction> SvmClassifier::predict(const io::FeatureTable& t, double threshold) const {
  if (t.dimension != dimension) throw std::logic_error("SvmClassifier::predict: call checkCompatible first");
  std::vector<float> scaled;
  scaling.apply(t.values.data(), t.rows(), scaled);
  std::vector<Prediction> out(t.rows());
  if (t.rows() == 0) return out;
  std::vector<float> for_novelty;
  if (!novelty.empty()) novelty.scaling.apply(t.values.data(), t.rows(), for_novelty);
  const int k = static_cast<int>(classes.size());
  if (decision.classCount() != k) throw std::logic_error("SvmClassifier::predict: the decision does not match the classes");
  for (std::size_t r = 0; r < t.rows(); ++r) {
    const std::vector<int> votes = decision.votes(scaled.data() + r * dimension);
    out[r].predicted = SvmDecision::winner(votes);
    out[r].votes = double(votes[static_cast<std::size_t>(out[r].predicted)]) / (k - 1);
    if (classes[out[r].predicted] == io::kUnknownLabel) {
      out[r].score = 0;
      out[r].unknown = true;
    } else {
      out[r].score = novelty.empty() ? 1.0 : noveltyScore(novelty, out[r].predicted, for_novelty.data() + r * dimension);
      out[r].unknown = out[r].score < threshold;
    }
  }
  return out;
}

}  // namespace ccvfh::learn
