// ICP odometry: PCL's conventions (bun0 -> bun4 as PCL's own ICP test), consistency on real
// Kinect-class frames, accuracy and covariance on simulated frames, degeneracy on a blank
// wall, and bad input.
#include <gtest/gtest.h>

#include <pcl/common/io.h>
#include <pcl/io/pcd_io.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "wheelchair_nav/localization/icp/cloud_preprocessor.hpp"
#include "wheelchair_nav/localization/icp/icp_odometry.hpp"
#include "wheelchair_nav/simulation/simulated_kinect.hpp"
#include "wheelchair_nav/simulation/triangle_mesh.hpp"
#include "wheelchair_nav/sensors/depth_decoding.hpp"
#include "wheelchair_nav/simulation/world.hpp"

using namespace wheelchair_nav;

namespace {

constexpr double kPi = 3.14159265358979323846;
const std::string kData = WHEELCHAIR_NAV_SOURCE_DIR "/test/data/pcl/";
using Cloud = pcl::PointCloud<pcl::PointXYZ>;

Cloud::Ptr loadXyz(const std::string& name) {
  Cloud::Ptr cloud(new Cloud);
  if (pcl::io::loadPCDFile(kData + name, *cloud) != 0) ADD_FAILURE() << "cannot read " << kData + name;
  return cloud;
}

/// The real frames are x y z rgba; only the geometry matters here.
Cloud::Ptr loadRealFrame(const std::string& name) {
  pcl::PointCloud<pcl::PointXYZRGBA> rgba;
  if (pcl::io::loadPCDFile(kData + name, rgba) != 0) ADD_FAILURE() << "cannot read " << kData + name;
  Cloud::Ptr cloud(new Cloud);
  pcl::copyPointCloud(rgba, *cloud);
  return cloud;
}

double angleDeg(const Eigen::Isometry3d& T) { return Eigen::AngleAxisd(T.linear()).angle() * 180.0 / kPi; }

/// The odometry Kinect of the platform profiles: xyz (0.30, 0, 1.10), pitched 0.2 rad down.
SimulatedKinect makeKinect(const std::string& world_file, uint64_t seed = 7) {
  const World world = loadWorldYaml(WHEELCHAIR_NAV_SOURCE_DIR "/worlds/" + world_file);
  return SimulatedKinect(triangulateWorld(world), CameraIntrinsics{}, KinectNoiseParams{},
                         poseFromXyzRpy({0.30, 0.0, 1.10}, {0.0, 0.20, 0.0}), seed);
}

Cloud::Ptr capture(SimulatedKinect& kinect, const Pose2D& base) {
  DepthImage depth;
  depth.width = kinect.intrinsics().width;
  depth.height = kinect.intrinsics().height;
  depth.units_per_metre = 1000.0;
  depth.values = kinect.capture(base);
  return depthImageToCloud(depth, kinect.intrinsics());
}

Eigen::Isometry3d cameraMotion(const SimulatedKinect& kinect, const Pose2D& from, const Pose2D& to) {
  return kinect.baseToOptical().inverse() * planarToIsometry(from.inverse() * to) * kinect.baseToOptical();
}

void expectSane(const RegistrationResult& r) {
  EXPECT_TRUE(r.T_prev_curr.matrix().allFinite());
  EXPECT_TRUE(r.T_target_curr.matrix().allFinite());
  EXPECT_TRUE(r.covariance.allFinite());
  EXPECT_TRUE(r.information.allFinite());
  EXPECT_TRUE(std::isfinite(r.fitness));
  EXPECT_TRUE(std::isfinite(r.inlier_ratio));
}

}  // namespace

TEST(IcpConfig, DefaultsAndPresetsValidateAndErrorsNameTheParameter) {
  EXPECT_EQ(IcpConfig().validate(), "");
  EXPECT_EQ(IcpConfig::paperPointToPoint().validate(), "");
  EXPECT_EQ(IcpConfig::pclGeneralized().validate(), "");
  EXPECT_EQ(IcpConfig::pclPointToPlane().validate(), "");
  IcpConfig config;
  config.max_iterations = 0;
  EXPECT_EQ(config.validate().rfind("max_iterations: ", 0), 0u) << config.validate();
  config = IcpConfig();
  config.preprocess.stride = 0;
  EXPECT_EQ(config.validate().rfind("preprocess.stride: ", 0), 0u) << config.validate();
  config = IcpConfig();
  config.preprocess.downsample = DownsampleMode::kVoxel;  // the organised method needs a grid
  EXPECT_EQ(config.validate().rfind("preprocess.downsample: ", 0), 0u) << config.validate();
  config = IcpConfig();
  config.preprocess.max_range_m = 0.1;  // below min_range_m
  EXPECT_EQ(config.validate().rfind("preprocess.max_range_m: ", 0), 0u) << config.validate();
  EXPECT_THROW(IcpOdometry odometry(config), std::invalid_argument);
  IcpMethod method;
  EXPECT_TRUE(parseIcpMethod("gicp", method));
  EXPECT_EQ(method, IcpMethod::kGeneralized);
  EXPECT_FALSE(parseIcpMethod("ndt", method));
}

TEST(CloudPreprocessor, StrideKeepsTheGridAndScalesTheIntrinsics) {
  SimulatedKinect kinect = makeKinect("mocap_lab.yaml");
  const Cloud::Ptr cloud = capture(kinect, Pose2D{1.0, 0.0, 0.0});
  PreprocessConfig config;
  config.stride = 4;
  CloudPreprocessor preprocessor(config);
  const PreprocessedCloud out = preprocessor.process(*cloud);
  ASSERT_EQ(out.failure, "");
  ASSERT_TRUE(out.organized);
  EXPECT_EQ(out.cloud->width, 160u);
  EXPECT_EQ(out.cloud->height, 120u);
  EXPECT_DOUBLE_EQ(out.intrinsics.fx, 525.0 / 4);
  EXPECT_DOUBLE_EQ(out.intrinsics.cx, 319.5 / 4);
  EXPECT_GT(out.normal_points, out.valid_points / 2);
  size_t checked = 0;
  for (uint32_t v = 0; v < out.cloud->height; ++v) {
    for (uint32_t u = 0; u < out.cloud->width; ++u) {
      const pcl::PointNormal& p = out.cloud->at(u, v);
      if (!std::isfinite(p.x)) continue;
      // The grid pixel is the input pixel (4u, 4v), within the range limits...
      const pcl::PointXYZ& q = cloud->at(4 * u, 4 * v);
      ASSERT_EQ(p.x, q.x);
      ASSERT_EQ(p.z, q.z);
      const double range = p.getVector3fMap().norm();
      ASSERT_GE(range, config.min_range_m);
      ASSERT_LE(range, config.max_range_m);
      // ... and it projects back onto itself with the scaled intrinsics.
      ASSERT_NEAR(out.intrinsics.fx * p.x / p.z + out.intrinsics.cx, u, 1e-3);
      ASSERT_NEAR(out.intrinsics.fy * p.y / p.z + out.intrinsics.cy, v, 1e-3);
      if (std::isfinite(p.normal_x)) {
        // Unit normals facing the camera.
        ASSERT_NEAR(p.getNormalVector3fMap().norm(), 1.0, 1e-4);
        ASSERT_LT(p.getNormalVector3fMap().dot(p.getVector3fMap()), 0.0f);
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 5000u);
}

TEST(IcpOdometry, PointToPointReproducesPclsOwnBunnyResult) {
  // PCL's test_registration ICP case: source bun0, target bun4, identity start, 50
  // iterations, transformation epsilon 1e-8, maximum correspondence distance 5 cm, all points.
  IcpConfig config = IcpConfig::paperPointToPoint();
  config.preprocess.downsample = DownsampleMode::kNone;
  config.preprocess.min_range_m = 0.0;
  config.preprocess.max_range_m = 1e9;
  config.max_iterations = 50;
  config.transformation_epsilon = 1e-8;
  config.max_correspondence_distance_m = 0.05;
  IcpOdometry odometry(config);
  const RegistrationResult first = odometry.registerCloud(loadXyz("bun4.pcd"), Eigen::Isometry3d::Identity());
  EXPECT_TRUE(first.first_frame);
  EXPECT_FALSE(first.converged);
  EXPECT_EQ(first.failure, "");
  const RegistrationResult r = odometry.registerCloud(loadXyz("bun0.pcd"), Eigen::Isometry3d::Identity());
  ASSERT_TRUE(r.converged) << r.failure;
  EXPECT_FALSE(r.first_frame);
  EXPECT_EQ(r.source_points, 397u);
  EXPECT_EQ(r.target_points, 361u);
  const double expected[3][4] = {{0.8806, 0.03648, -0.4724, 0.03453},
                                 {-0.02354, 0.9992, 0.03326, -0.001519},
                                 {0.4732, -0.01817, 0.8808, 0.04116}};
  const Eigen::Matrix4d T = r.T_prev_curr.matrix();
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 4; ++j) EXPECT_NEAR(T(i, j), expected[i][j], i == 1 && j == 1 ? 1e-2 : 1e-3) << i << "," << j;
  expectSane(r);
}

TEST(IcpOdometry, RealFramesComposeConsistentlyInTheDefaultMode) {
  const Cloud::Ptr a = loadRealFrame("frame_20121214T142255.814212.pcd");
  const Cloud::Ptr b = loadRealFrame("frame_20121214T142256.068683.pcd");
  const Cloud::Ptr c = loadRealFrame("frame_20121214T142256.332395.pcd");
  ASSERT_TRUE(a->isOrganized());
  IcpConfig config;  // default: organised point-to-plane
  // These frames were reprojected with the principal point at the image centre.
  config.preprocess.intrinsics.cx = 320.0;
  config.preprocess.intrinsics.cy = 240.0;
  const Eigen::Isometry3d identity = Eigen::Isometry3d::Identity();
  IcpOdometry chained(config);
  chained.registerCloud(a, identity);
  const RegistrationResult ab = chained.registerCloud(b, identity);
  const RegistrationResult bc = chained.registerCloud(c, identity);
  IcpOdometry direct(config);
  direct.registerCloud(a, identity);
  const RegistrationResult ac = direct.registerCloud(c, identity);
  ASSERT_TRUE(ab.converged) << ab.failure;
  ASSERT_TRUE(bc.converged) << bc.failure;
  ASSERT_TRUE(ac.converged) << ac.failure;
  const Eigen::Isometry3d loop = (ab.T_prev_curr * bc.T_prev_curr).inverse() * ac.T_prev_curr;
  EXPECT_LT(loop.translation().norm(), 0.01) << "A->C " << ac.T_prev_curr.translation().transpose();
  EXPECT_LT(angleDeg(loop), 0.5);
  for (const RegistrationResult* r : {&ab, &bc, &ac}) {
    expectSane(*r);
    EXPECT_GT(r->inlier_ratio, 0.5);
    EXPECT_EQ(r->degenerate_directions, 0);
  }
}

TEST(IcpOdometry, RecoversSimulatedMotionFromAPerturbedPriorWithAVaryingCovariance) {
  SimulatedKinect kinect = makeKinect("mocap_lab.yaml");
  // Driving, then turning in place (as along the square), 30 Hz steps at 0.3 m/s, 0.5 rad/s.
  const std::vector<Pose2D> path = {{1.00, 0.0, 0.0},    {1.01, 0.0, 0.0},    {1.02, 0.0, 0.0},
                                    {1.02, 0.0, -0.0167}, {1.02, 0.0, -0.0333}, {1.02, 0.0, -0.05}};
  IcpOdometry odometry{IcpConfig()};
  std::vector<Matrix6d> covariances;
  for (size_t i = 0; i < path.size(); ++i) {
    const Cloud::Ptr cloud = capture(kinect, path[i]);
    Eigen::Isometry3d prior = Eigen::Isometry3d::Identity();
    Eigen::Isometry3d truth = Eigen::Isometry3d::Identity();
    if (i > 0) {
      truth = cameraMotion(kinect, path[i - 1], path[i]);
      // Encoder-like scaling plus an offset of 1 cm and 0.5 deg.
      const Pose2D delta = path[i - 1].inverse() * path[i];
      const Pose2D encoders{1.02 * delta.x + 0.01, 0.005, 0.92 * delta.yaw + 0.5 * kPi / 180.0};
      prior = kinect.baseToOptical().inverse() * planarToIsometry(encoders) * kinect.baseToOptical();
    }
    const RegistrationResult r = odometry.registerCloud(cloud, prior);
    if (i == 0) {
      EXPECT_TRUE(r.first_frame);
      continue;
    }
    ASSERT_TRUE(r.converged) << "step " << i << ": " << r.failure;
    const Eigen::Isometry3d error = truth.inverse() * r.T_prev_curr;
    EXPECT_LT(error.translation().norm(), 0.003) << "step " << i;
    EXPECT_LT(angleDeg(error), 0.2) << "step " << i;
    expectSane(r);
    EXPECT_EQ(r.degenerate_directions, 0);
    EXPECT_GT(r.inlier_ratio, 0.8);
    EXPECT_GT(r.iterations, 0);
    EXPECT_GT(r.fitness, 0.0);
    const Eigen::SelfAdjointEigenSolver<Matrix6d> eigen(r.covariance);
    EXPECT_GT(eigen.eigenvalues().minCoeff(), 0.0) << "step " << i;
    EXPECT_LT((r.covariance * r.information - Matrix6d::Identity()).norm(), 1e-6);
    // Millimetre-level translation, hundredths of a degree: what a Kinect can resolve.
    EXPECT_LT(std::sqrt(r.covariance.topLeftCorner<3, 3>().trace()), 0.005);
    covariances.push_back(r.covariance);
  }
  // Derived from each registration, not a constant.
  for (size_t i = 1; i < covariances.size(); ++i)
    EXPECT_GT((covariances[i] - covariances[0]).norm(), 0.01 * covariances[0].norm()) << "step " << i + 1;
}

TEST(IcpOdometry, EveryMethodRecoversASimulatedStep) {
  SimulatedKinect kinect = makeKinect("mocap_lab.yaml");
  const Pose2D before{1.0, 0.0, 0.0}, after{1.01, 0.0, -0.017};
  const Cloud::Ptr first = capture(kinect, before), second = capture(kinect, after);
  const Eigen::Isometry3d truth = cameraMotion(kinect, before, after);
  // As the uncalibrated encoders would see it (the stock methods need a prior that close).
  const Pose2D delta = before.inverse() * after;
  const Eigen::Isometry3d prior = kinect.baseToOptical().inverse() *
                                  planarToIsometry(Pose2D{1.02 * delta.x, 1.02 * delta.y, 0.92 * delta.yaw}) *
                                  kinect.baseToOptical();
  for (const IcpConfig& config : {IcpConfig(), IcpConfig::paperPointToPoint(), IcpConfig::pclPointToPlane(),
                                  IcpConfig::pclGeneralized()}) {
    IcpOdometry odometry(config);
    odometry.registerCloud(first, Eigen::Isometry3d::Identity());
    const RegistrationResult r = odometry.registerCloud(second, prior);
    ASSERT_TRUE(r.converged) << toString(config.method) << ": " << r.failure;
    const Eigen::Isometry3d error = truth.inverse() * r.T_prev_curr;
    EXPECT_LT(error.translation().norm(), 0.01) << toString(config.method);
    EXPECT_LT(angleDeg(error), 0.5) << toString(config.method);
    expectSane(r);
    EXPECT_GT(r.registration_ms, 0.0);
    EXPECT_GT(r.inliers, 1000u);
  }
}

TEST(IcpOdometry, IdentityPriorConvergesFromSeveralDegreesAndAWrongMinimumIsRejected) {
  SimulatedKinect kinect = makeKinect("mocap_lab.yaml");
  const Pose2D start{1.0, 0.0, 0.0};
  const Cloud::Ptr first = capture(kinect, start);
  // Without odometry (identity prior): 8 deg and 10 cm in one frame still converge ...
  const Pose2D near{1.1, 0.0, -8.0 * kPi / 180.0};
  IcpOdometry odometry{IcpConfig()};
  odometry.registerCloud(first, Eigen::Isometry3d::Identity());
  const RegistrationResult r = odometry.registerCloud(capture(kinect, near), Eigen::Isometry3d::Identity());
  ASSERT_TRUE(r.converged) << r.failure;
  const Eigen::Isometry3d error = cameraMotion(kinect, start, near).inverse() * r.T_prev_curr;
  EXPECT_LT(error.translation().norm(), 0.003);
  EXPECT_LT(angleDeg(error), 0.1);
  // ... 12 deg and 10 cm end in a wrong minimum, which keeps too few inliers to be accepted.
  const Pose2D far{1.1, 0.0, -12.0 * kPi / 180.0};
  IcpOdometry too_far{IcpConfig()};
  too_far.registerCloud(first, Eigen::Isometry3d::Identity());
  const RegistrationResult wrong = too_far.registerCloud(capture(kinect, far), Eigen::Isometry3d::Identity());
  EXPECT_FALSE(wrong.converged);
  EXPECT_NE(wrong.failure.find("inlier ratio"), std::string::npos) << wrong.failure;
  EXPECT_TRUE(wrong.T_prev_curr.isApprox(Eigen::Isometry3d::Identity()));
}

TEST(IcpOdometry, BlankWallLeavesTheInPlaneTranslationsUnconstrained) {
  // empty_wall: from (2, 0) facing +x the camera sees nothing but the wall x = 3.45.
  SimulatedKinect kinect = makeKinect("empty_wall.yaml");
  const Pose2D before{1.99, 0.0, 0.0}, after{2.0, 0.0, 0.0};
  IcpOdometry odometry{IcpConfig()};
  odometry.registerCloud(capture(kinect, before), Eigen::Isometry3d::Identity());
  const Eigen::Isometry3d truth = cameraMotion(kinect, before, after);
  const RegistrationResult r = odometry.registerCloud(capture(kinect, after), truth);
  ASSERT_TRUE(r.converged) << r.failure;
  expectSane(r);
  // Sliding sideways, up and down, and turning about the wall's normal: three directions,
  // far below the other three.
  EXPECT_EQ(r.degenerate_directions, 3);
  const double ratio = IcpConfig().degeneracy_eigenvalue_ratio;
  EXPECT_LT(r.hessian_eigenvalues(2), ratio * r.hessian_eigenvalues(5));
  EXPECT_GT(r.hessian_eigenvalues(3), 0.05 * r.hessian_eigenvalues(5));
  // In the camera frame: the wall's normal (world x) and its in-plane axes (world y, z).
  const Eigen::Matrix3d R_camera_world = kinect.baseToOptical().linear().transpose();
  auto information_along = [&](const Eigen::Vector3d& world_direction) {
    Vector6d d = Vector6d::Zero();
    d.head<3>() = R_camera_world * world_direction;
    return d.dot(r.information * d);
  };
  // Not measured: the solver kept the prior there, so no information is reported that a filter
  // could mistake for a measurement of it (zero but for the noisy normals' leakage).
  const double normal = information_along(Eigen::Vector3d::UnitX());
  EXPECT_GT(normal, 0.0);
  EXPECT_LT(information_along(Eigen::Vector3d::UnitY()), 1e-4 * normal);
  EXPECT_LT(information_along(Eigen::Vector3d::UnitZ()), 1e-4 * normal);
  // Along the normal the registration still measures the motion.
  const Eigen::Isometry3d error = truth.inverse() * r.T_prev_curr;
  EXPECT_LT(std::abs((R_camera_world * Eigen::Vector3d::UnitX()).dot(error.translation())), 0.002);

  // The furnished lab, for contrast, constrains everything.
  SimulatedKinect lab = makeKinect("mocap_lab.yaml");
  IcpOdometry lab_odometry{IcpConfig()};
  lab_odometry.registerCloud(capture(lab, before), Eigen::Isometry3d::Identity());
  const RegistrationResult furnished = lab_odometry.registerCloud(capture(lab, after), truth);
  ASSERT_TRUE(furnished.converged) << furnished.failure;
  EXPECT_EQ(furnished.degenerate_directions, 0);
}

TEST(IcpOdometry, BadInputFailsWithAReasonAndNeverThrows) {
  IcpOdometry odometry{IcpConfig()};
  const Eigen::Isometry3d prior = Eigen::Isometry3d(Eigen::Translation3d(0.01, 0.0, 0.0));
  auto expectFailure = [&](const Cloud::ConstPtr& cloud, const std::string& what) {
    RegistrationResult r;
    EXPECT_NO_THROW(r = odometry.registerCloud(cloud, prior)) << what;
    EXPECT_FALSE(r.converged) << what;
    EXPECT_FALSE(r.first_frame) << what;
    EXPECT_FALSE(r.failure.empty()) << what;
    EXPECT_TRUE(r.T_prev_curr.isApprox(prior)) << what << ": the prior stands in";
    expectSane(r);
    return r.failure;
  };
  const Cloud::Ptr empty(new Cloud);
  Cloud::Ptr all_nan(new Cloud(640, 480));
  for (pcl::PointXYZ& p : all_nan->points) p.x = p.y = p.z = std::numeric_limits<float>::quiet_NaN();
  Cloud::Ptr unorganised(new Cloud);
  for (int i = 0; i < 5000; ++i) unorganised->push_back(pcl::PointXYZ(0.001f * i, 0.0f, 2.0f));
  Cloud::Ptr sparse(new Cloud(*all_nan));
  for (int i = 0; i < 10; ++i) sparse->at(100 + 4 * i, 100) = pcl::PointXYZ(0.0f, 0.0f, 2.0f);
  Cloud::Ptr wrong_size(new Cloud(320, 240));

  for (int round = 0; round < 2; ++round) {  // before and after a target exists
    EXPECT_NE(expectFailure(nullptr, "null").find("null"), std::string::npos);
    EXPECT_NE(expectFailure(empty, "empty").find("empty"), std::string::npos);
    EXPECT_NE(expectFailure(all_nan, "all NaN").find("no finite point"), std::string::npos);
    EXPECT_NE(expectFailure(unorganised, "unorganised").find("not organised"), std::string::npos);
    EXPECT_NE(expectFailure(sparse, "sparse").find("too few"), std::string::npos);
    EXPECT_NE(expectFailure(wrong_size, "wrong size").find("intrinsics"), std::string::npos);
    if (round == 0) {
      SimulatedKinect kinect = makeKinect("mocap_lab.yaml");
      const RegistrationResult first = odometry.registerCloud(capture(kinect, Pose2D{1.0, 0.0, 0.0}), prior);
      EXPECT_TRUE(first.first_frame) << "the first usable cloud, after bad ones, is the first frame";
      EXPECT_TRUE(odometry.hasTarget());
    }
  }
  Eigen::Isometry3d nan_prior = Eigen::Isometry3d::Identity();
  nan_prior(0, 3) = std::numeric_limits<double>::quiet_NaN();
  const RegistrationResult r = odometry.registerCloud(all_nan, nan_prior);
  EXPECT_FALSE(r.converged);
  EXPECT_TRUE(r.T_prev_curr.matrix().allFinite());
  odometry.reset();
  EXPECT_FALSE(odometry.hasTarget());

  // The stock methods fail as gracefully on too few points.
  IcpOdometry stock{IcpConfig::paperPointToPoint()};
  Cloud::Ptr few(new Cloud);
  for (int i = 0; i < 20; ++i) few->push_back(pcl::PointXYZ(0.1f * i, 0.0f, 2.0f));
  RegistrationResult s;
  EXPECT_NO_THROW(s = stock.registerCloud(few, prior));
  EXPECT_FALSE(s.converged);
  EXPECT_NE(s.failure.find("too few"), std::string::npos) << s.failure;
}

TEST(IcpOdometry, KeyframeTargetIsKeptUntilTheMotionExceedsItsThresholds) {
  SimulatedKinect kinect = makeKinect("mocap_lab.yaml");
  IcpConfig config;
  config.target = IcpTarget::kKeyframe;
  config.keyframe_distance_m = 0.025;
  IcpOdometry odometry(config);
  Pose2D previous{1.0, 0.0, 0.0};
  EXPECT_TRUE(odometry.registerCloud(capture(kinect, previous), Eigen::Isometry3d::Identity()).new_keyframe);
  std::vector<bool> keyframes;
  for (int i = 1; i <= 4; ++i) {
    const Pose2D pose{1.0 + 0.01 * i, 0.0, 0.0};
    const Eigen::Isometry3d truth = cameraMotion(kinect, previous, pose);
    const RegistrationResult r = odometry.registerCloud(capture(kinect, pose), truth);
    ASSERT_TRUE(r.converged) << r.failure;
    const Eigen::Isometry3d error = truth.inverse() * r.T_prev_curr;
    EXPECT_LT(error.translation().norm(), 0.003);
    EXPECT_EQ(r.keyframe_target, i == 2 || i == 3) << i;  // the target is older than the previous frame
    keyframes.push_back(r.new_keyframe);
    previous = pose;
  }
  // 1 cm steps against a 2.5 cm threshold: the keyframe is replaced every third frame.
  EXPECT_EQ(keyframes, (std::vector<bool>{false, false, true, false}));
}

TEST(IcpOdometry, LiveRetuningKeepsTheTargetAndRefusesBadThresholds) {
  SimulatedKinect kinect = makeKinect("mocap_lab.yaml");
  IcpOdometry odometry{IcpConfig()};
  const Pose2D start{1.0, 0.0, 0.0}, next{1.01, 0.0, 0.0};
  odometry.registerCloud(capture(kinect, start), Eigen::Isometry3d::Identity());
  IcpConfig tuned = odometry.config();
  tuned.max_iterations = 5;
  tuned.min_inlier_ratio = 0.99;  // stricter than this frame pair can give
  tuned.method = IcpMethod::kPointToPoint;  // ignored: the method is fixed while running
  odometry.retune(tuned);
  EXPECT_TRUE(odometry.hasTarget());
  EXPECT_EQ(odometry.config().method, IcpMethod::kOrganizedPointToPlane);
  EXPECT_EQ(odometry.config().max_iterations, 5);
  const RegistrationResult strict = odometry.registerCloud(capture(kinect, next), cameraMotion(kinect, start, next));
  EXPECT_FALSE(strict.first_frame);  // the old target was used ...
  EXPECT_FALSE(strict.converged);    // ... under the new threshold
  EXPECT_NE(strict.failure.find("inlier ratio"), std::string::npos) << strict.failure;
  IcpConfig bad = odometry.config();
  bad.max_correspondence_distance_m = -1.0;
  EXPECT_THROW(odometry.retune(bad), std::invalid_argument);
  EXPECT_DOUBLE_EQ(odometry.config().min_inlier_ratio, 0.99);  // the old ones kept
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
