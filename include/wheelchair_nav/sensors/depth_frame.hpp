#pragma once
// An ideal (noise-free) depth image with the incidence of each return: what a renderer sees
// and what KinectNoiseModel turns into a Kinect's output.
#include <vector>

namespace wheelchair_nav {

/// One depth image, row-major, width * height pixels.
struct DepthFrame {
  int width = 0;
  int height = 0;
  std::vector<float> depth;          ///< metres along the optical z axis, 0 = no return
  std::vector<float> cos_incidence;  ///< |n . ray_dir| of the surface hit, 0 where no hit
};

}  // namespace wheelchair_nav
