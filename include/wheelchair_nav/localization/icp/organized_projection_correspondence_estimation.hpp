#pragma once
// Projective data association against an organised target (as in KinectFusion): a source
// point, already moved into the target camera's frame, is matched to the target pixel it
// projects onto. O(1) per point, no kd-tree.
#include <pcl/point_types.h>
#include <pcl/registration/correspondence_estimation.h>

#include "wheelchair_nav/sensors/camera_intrinsics.hpp"

namespace wheelchair_nav {

/// Unlike pcl::registration::CorrespondenceEstimationOrganizedProjection it matches the
/// target surface AT the projected sub-pixel position (bilinear in the 2 x 2 pixels around
/// it when they all have normals and agree; else the nearest pixel; PCL truncates to a
/// pixel), requires a target normal, rejects pairs whose normals disagree (a surface seen
/// from its other side, or an edge), and never builds a kd-tree.
///
/// Sub-pixel matching matters on a strided grid: every source point of a frame falls at
/// nearly the same sub-pixel offset (the image moves as a whole), so nearest-pixel
/// matches are all shifted the same way, and where normals are blurred (near creases) that
/// coherent shift becomes a motion bias.
///
/// Because the matched surface points are interpolated, a correspondence's index_match
/// indexes matchedTargets(), not the target cloud.
class OrganizedProjectionCorrespondenceEstimation
    : public pcl::registration::CorrespondenceEstimationBase<pcl::PointNormal, pcl::PointNormal, float> {
 public:
  using Base = pcl::registration::CorrespondenceEstimationBase<pcl::PointNormal, pcl::PointNormal, float>;
  using Ptr = pcl::shared_ptr<OrganizedProjectionCorrespondenceEstimation>;

  OrganizedProjectionCorrespondenceEstimation();

  /// Intrinsics of the target's pixel grid (its width and height must match the target).
  void setTargetIntrinsics(const CameraIntrinsics& intrinsics) { intrinsics_ = intrinsics; }
  /// Source and target normals must be within this angle; a source point without a normal
  /// is matched on distance alone.
  void setMaxNormalAngle(double radians);

  /// Correspondences (source index, index into matchedTargets(), point distance) closer
  /// than max_distance. Source points must already be in the target's camera frame.
  void determineCorrespondences(pcl::Correspondences& correspondences, double max_distance) override;
  /// Projection gives at most one target per source point: the same as above.
  void determineReciprocalCorrespondences(pcl::Correspondences& correspondences, double max_distance) override;
  Base::Ptr clone() const override { return Base::Ptr(new OrganizedProjectionCorrespondenceEstimation(*this)); }

  /// Target surface points (with normals) of the last correspondences, one per correspondence.
  const pcl::PointCloud<pcl::PointNormal>& matchedTargets() const { return matched_; }

 protected:
  bool initCompute();

 private:
  /// The target surface at grid position (u, v) (pixel centres at integers); false where
  /// the nearest pixel has no normal.
  bool surfaceAt(float u, float v, pcl::PointNormal& surface) const;

  CameraIntrinsics intrinsics_;
  float min_normal_cosine_;
  pcl::PointCloud<pcl::PointNormal> matched_;
};

}  // namespace wheelchair_nav
