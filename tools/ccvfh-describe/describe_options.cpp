#include "describe_options.hpp"

#include "io/input_error.hpp"

namespace ccvfh::tools {

void addDescriptorOptions(CLI::App& app, DescriptorFlags& f) {
  auto& o = f.options;
  std::string names;
  for (const auto& n : describe::descriptorNames()) names += (names.empty() ? "" : "|") + n;
  app.add_option("--descriptor", o.descriptor, names)->capture_default_str();
  app.add_option("--cvfh-impl", f.impl, "ours|pcl: our CVFH, or stock pcl::CVFHEstimation / VFHEstimation "
                 "(same as the *-pcl descriptor names)")->check(CLI::IsMember({"ours", "pcl"}))->capture_default_str();
  app.add_option("--cvfh-reduction", o.reduction, "largest|mean|weighted-mean|max: one vector from CVFH's regions")
      ->capture_default_str();
  app.add_option("--color-outline-trim", o.color_outline_trim,
                 "pixels: leave the points this close to the object's image outline out of the colour part "
                 "(needs a pixel grid; 0 = the paper's Color-CVFH)")->capture_default_str();
  app.add_option("--color-value-norm", o.color_value_norm,
                 "none|median: scale each point's V by 128 / the object's median V before binning (none = the "
                 "paper's Color-CVFH)")->capture_default_str();
  app.add_option("--voxel-size", o.voxel_size, "metres; > 0 voxel-downsamples the shape part first")->capture_default_str();
  app.add_option("--normal-radius", o.normal_radius, "metres, surface normal neighbourhood")->capture_default_str();
  app.add_flag("--no-pixel-normals", f.no_pixel_normals,
               "ignore the pixel grid (Washington imX/imY, organised clouds): exact radius neighbours");
  app.add_option("--eps-angle", o.cvfh.eps_angle, "radians, CVFH smooth-region normal deviation")->capture_default_str();
  app.add_option("--curvature-threshold", o.cvfh.curvature_threshold, "CVFH: max curvature of region points")
      ->capture_default_str();
  app.add_option("--cluster-tolerance", o.cvfh.cluster_tolerance, "metres, CVFH region growing radius")->capture_default_str();
  app.add_option("--region-normal-radius", o.cvfh.region_normal_radius, "metres, CVFH region normals radius")
      ->capture_default_str();
  app.add_option("--min-region-points", o.cvfh.min_region_points, "CVFH: smaller regions are dropped")->capture_default_str();
}

describe::DescribeOptions DescriptorFlags::resolved() const {
  describe::DescribeOptions o = options;
  o.pixel_normals = !no_pixel_normals;
  if (impl == "pcl") {
    const bool has_stock = o.descriptor == "cvfh" || o.descriptor == "color-cvfh" || o.descriptor == "vfh";
    const bool is_stock = o.descriptor.size() > 4 && o.descriptor.compare(o.descriptor.size() - 4, 4, "-pcl") == 0;
    if (!has_stock && !is_stock)
      throw io::InputError("--cvfh-impl pcl applies to cvfh, color-cvfh and vfh only, not " + o.descriptor);
    if (has_stock) o.descriptor += "-pcl";
  }
  o.check();
  return o;
}

}  // namespace ccvfh::tools
