#pragma once
// A depth camera's pinhole intrinsics: what camera_info's K holds, the drivers publish, the
// simulator renders with and the ICP projects with.

namespace wheelchair_nav {

/// Pinhole intrinsics; the defaults are the usual Kinect v1 depth camera values.
struct CameraIntrinsics {
  int width = 640, height = 480;  // pixels
  double fx = 525.0, fy = 525.0;  // focal lengths, pixels
  double cx = 319.5, cy = 239.5;  // principal point, pixels
};

}  // namespace wheelchair_nav
