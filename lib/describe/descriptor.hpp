#pragma once
// One object cloud -> one descriptor vector, for every descriptor ccvfh-describe offers.
// Names, dimensions, layouts and defaults: docs/describe.md.
#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "describe/cvfh.hpp"
#include "io/cloud_io.hpp"

namespace ccvfh::describe {

// How CVFH's one-histogram-per-smooth-region becomes one vector per object.
//  largest        the region with the most points
//  mean           unweighted mean of the regions' histograms
//  weighted-mean  mean weighted by region size
//  max            bin-wise maximum, each block then renormalised to 100
const std::vector<std::string>& reductionNames();

struct DescribeOptions {
  std::string descriptor = "color-cvfh";  // one of descriptorNames()
  float voxel_size = 0.0f;                // m; > 0 downsamples the shape part first (0 = full resolution)
  float normal_radius = 0.02f;            // m: neighbourhood of the surface normals
  bool pixel_normals = true;              // Washington imX/imY: neighbours from the pixel grid
  std::string reduction = "weighted-mean";  // one of reductionNames(); chosen by measurement (docs/describe.md)
  int color_outline_trim = 0;             // pixels of the outline left out of the colour part (0: the paper's)
  std::string color_value_norm = "none";  // none (the paper's) | median: V scaled to the object's median
  CvfhOptions cvfh;
  void check() const;  // throws io::InputError naming the option
};

const std::vector<std::string>& descriptorNames();
std::size_t descriptorDimension(const std::string& descriptor);
bool descriptorUsesColor(const std::string& descriptor);
// True for the descriptors that give the same numbers on every run (all but PCL's ESF, which
// seeds rand() from the clock inside compute()).
bool descriptorIsDeterministic(const std::string& descriptor);

// Named index ranges of a descriptor's vector (e.g. H [0, 90)), for plots and docs.
struct DescriptorPart {
  std::string name;
  std::size_t begin = 0, size = 0;
};
std::vector<DescriptorPart> descriptorParts(const std::string& descriptor);

// Where descriptor `part` lies inside `whole`'s vector when `whole` is built as a concatenation
// that contains it with the same options: Color-CVFH is the 192-bin colour histogram followed by
// CVFH (the paper's definition), so color-hist starts at 0 and cvfh at 192 of color-cvfh, and
// likewise for the stock-PCL variants. Those bins are the same numbers, bit for bit, as
// describing `part` alone. Empty when `part` is not such a part of `whole`.
std::optional<std::size_t> descriptorPartOffset(const std::string& whole, const std::string& part);

// Everything that changes the numbers, for the features.csv.json sidecar (ccvfh-train refuses
// a mismatch). Only the settings the chosen descriptor uses are listed.
nlohmann::json descriptorParameters(const DescribeOptions& opt);

// A cloud this descriptor cannot describe (no finite point, no normal, no colour): the batch
// skips it with a warning or, with --strict, stops. `what` says why, without the file name.
class UnusableCloud : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The descriptor of one cloud; never contains NaN. Pure function, safe from many threads.
std::vector<float> describeCloud(const io::LoadedCloud& cloud, const DescribeOptions& opt);

// One vector from CVFH's per-region histograms (weights = region sizes).
CvfhHistogram reduceRegions(const std::vector<CvfhHistogram>& hists, const std::vector<std::size_t>& sizes,
                            const std::string& reduction);

}  // namespace ccvfh::describe
