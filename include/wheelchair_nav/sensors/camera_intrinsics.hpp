#pragma once
// A depth camera's pinhole intrinsics: what camera_info's K holds, the drivers publish, the
// simulator renders with and the ICP projects with.

namespace wheelchair_nav {

/// Pinhole intrinsics; the defaults are the usual Kinect v1 depth camera values.
struct CameraIntrinsics {
  int width = 640;
  int height = 480;
  double fx = 525.0;
  double fy = 525.0;
  double cx = 319.5;
  double cy = 239.5;
};

}  // namespace wheelchair_nav
