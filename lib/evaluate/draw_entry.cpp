// The one exported function of libccvfh_evaluate_draw.so (draw_module.hpp says why it exists).
#include "evaluate/confusion_image.hpp"
#include "evaluate/draw_module.hpp"
#include "evaluate/grasp_overlay.hpp"
#include "io/bgr_raster.hpp"
#include "segment/overlay.hpp"

namespace {
ccvfh::io::RasterImage confusion(const ccvfh::evaluate::ClassificationMetrics& m, const std::string& title) {
  return ccvfh::io::rasterFromBgr(ccvfh::evaluate::renderConfusionMatrix(m, title));
}

ccvfh::io::RasterImage overlay(const ccvfh::io::Cloud& cloud, const ccvfh::segment::Segmentation& seg,
                               const std::vector<std::string>& captions, const std::vector<bool>& greyed,
                               ccvfh::evaluate::GraspsToDraw* grasps) {
  cv::Mat image = ccvfh::segment::renderOverlay(cloud, seg, captions, greyed);
  if (grasps && grasps->plan)
    grasps->drawn = ccvfh::evaluate::renderGrasps(image, *grasps->plan, grasps->plan_name, grasps->input_path, grasps->camera);
  return ccvfh::io::rasterFromBgr(image);
}
}  // namespace

extern "C" __attribute__((visibility("default"))) const ccvfh::evaluate::EvaluateDrawModule*
ccvfh_evaluate_draw_module() {
  static const ccvfh::evaluate::EvaluateDrawModule m{sizeof(ccvfh::evaluate::ClassificationMetrics), &confusion,
                                                     &overlay};
  return &m;
}
