#include "agarre/vision/simulated_stereo_head.hpp"

namespace agarre::vision {

StereoHead simulated_stereo_head() {
  StereoHead head;
  head.left = CameraIntrinsics::centred(0.004, 6e-6, 640, 480);
  head.right = head.left;
  head.baseline_m = 0.06;
  return head;
}

}  // namespace agarre::vision
