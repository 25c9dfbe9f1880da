// Depth rasterisation against analytic geometry, the Kinect noise model's statistics and
// gates, and the default world's visibility of structure along the square loops.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "wheelchair_nav/simulation/depth_renderer.hpp"
#include "wheelchair_nav/sensors/kinect_noise_model.hpp"
#include "wheelchair_nav/simulation/triangle_mesh.hpp"
#include "wheelchair_nav/simulation/world.hpp"

using namespace wheelchair_nav;

namespace {

constexpr double kPi = 3.14159265358979323846;

/// Optical frame of a camera at `position` whose view direction has heading `yaw` and is
/// tilted down by `pitch_down` (both radians).
Eigen::Isometry3d cameraPose(const Eigen::Vector3d& position, double yaw, double pitch_down = 0.0) {
  Eigen::Matrix3d base_R_optical;  // optical z forward = x, optical x right = -y, optical y down = -z
  base_R_optical.col(0) = -Eigen::Vector3d::UnitY();
  base_R_optical.col(1) = -Eigen::Vector3d::UnitZ();
  base_R_optical.col(2) = Eigen::Vector3d::UnitX();
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix() *
               Eigen::AngleAxisd(pitch_down, Eigen::Vector3d::UnitY()).toRotationMatrix() * base_R_optical;
  T.translation() = position;
  return T;
}

/// depth_image_proc's point_cloud_xyz: pixel (u, v) with depth z -> optical-frame point.
Eigen::Vector3d reproject(const CameraIntrinsics& k, int u, int v, double z) {
  return {z * (u - k.cx) / k.fx, z * (v - k.cy) / k.fy, z};
}

World emptyWorld() {
  World w;
  w.has_floor = false;
  return w;
}

DepthFrame constantFrame(float depth, float cos_incidence, int width = 640, int height = 480) {
  DepthFrame f;
  f.width = width;
  f.height = height;
  f.depth.assign(static_cast<size_t>(width) * height, depth);
  f.cos_incidence.assign(f.depth.size(), cos_incidence);
  return f;
}

double validFraction(const std::vector<uint16_t>& mm) {
  size_t valid = 0;
  for (uint16_t d : mm) valid += d > 0;
  return static_cast<double>(valid) / mm.size();
}

KinectNoiseParams noDropout() {
  KinectNoiseParams p;
  p.random_dropout = 0.0;
  return p;
}

double normalCdf(double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); }

}  // namespace

// ---------------------------------------------------------------- DepthRenderer

TEST(DepthRenderer, FrontalPlaneHasConstantOpticalDepth) {
  World w = emptyWorld();
  w.boxes.push_back(Box{{2.5, 0.0, 1.0}, {1.0, 30.0, 30.0}, 0.0});  // face at x = 2.0
  const DepthRenderer renderer(triangulateWorld(w), CameraIntrinsics{});
  DepthFrame frame;
  renderer.render(cameraPose({0.0, 0.0, 1.0}, 0.0), frame);
  ASSERT_EQ(frame.width, 640);
  ASSERT_EQ(frame.height, 480);
  ASSERT_EQ(frame.depth.size(), 640u * 480u);
  for (size_t i = 0; i < frame.depth.size(); ++i) {
    ASSERT_NEAR(frame.depth[i], 2.0f, 1e-5f) << "pixel " << i << ": depth must be along optical z, not the ray";
  }
  // cos(incidence) of a frontal plane is 1/|ray|: 1 at the centre, smaller at the corners.
  const CameraIntrinsics& k = renderer.intrinsics();
  for (int v : {0, 240, 479})
    for (int u : {0, 320, 639}) {
      const double expected = 1.0 / reproject(k, u, v, 1.0).norm();
      EXPECT_NEAR(frame.cos_incidence[v * 640 + u], expected, 1e-5) << u << "," << v;
    }
}

TEST(DepthRenderer, SlantedPlaneReprojectsOntoItself) {
  World w = emptyWorld();
  const double box_yaw = 0.6;
  const Box box{{3.0, 0.5, 1.0}, {0.5, 30.0, 30.0}, box_yaw};
  w.boxes.push_back(box);
  const DepthRenderer renderer(triangulateWorld(w), CameraIntrinsics{});
  const Eigen::Isometry3d T = cameraPose({0.0, 0.0, 1.2}, 0.15, 0.2);
  DepthFrame frame;
  renderer.render(T, frame);

  // The face towards the camera: outward normal -x of the box frame.
  const Eigen::Vector3d normal(-std::cos(box_yaw), -std::sin(box_yaw), 0.0);
  const Eigen::Vector3d on_plane = box.center + 0.5 * box.size.x() * normal;
  const CameraIntrinsics& k = renderer.intrinsics();
  size_t valid = 0;
  double worst = 0.0, worst_cos_error = 0.0;
  for (int v = 0; v < k.height; ++v)
    for (int u = 0; u < k.width; ++u) {
      const float z = frame.depth[v * k.width + u];
      if (z <= 0.0f) continue;
      ++valid;
      const Eigen::Vector3d p = T * reproject(k, u, v, z);
      worst = std::max(worst, std::abs(normal.dot(p - on_plane)));
      const Eigen::Vector3d ray = (T.linear() * reproject(k, u, v, 1.0)).normalized();
      worst_cos_error = std::max(worst_cos_error, std::abs(std::abs(ray.dot(normal)) - frame.cos_incidence[v * k.width + u]));
    }
  EXPECT_EQ(valid, frame.depth.size()) << "the plane fills the whole view";
  EXPECT_LT(worst, 1e-3) << "reprojected points must lie on the plane within 1 mm";
  EXPECT_LT(worst_cos_error, 1e-4);
}

TEST(DepthRenderer, BoxAppearsAtTheRightPixels) {
  // Front face at x = 2.9 spanning y in [-0.1, 0.9] (left of the view), z in [-0.1, 0.5]
  // relative to the camera (upper part): u = cx + fx * (-y) / 2.9, v = cy + fy * (-z) / 2.9.
  World w = emptyWorld();
  w.boxes.push_back(Box{{3.0, 0.4, 1.2}, {0.2, 1.0, 0.6}, 0.0});
  const DepthRenderer renderer(triangulateWorld(w), CameraIntrinsics{});
  DepthFrame frame;
  renderer.render(cameraPose({0.0, 0.0, 1.0}, 0.0), frame);
  const CameraIntrinsics& k = renderer.intrinsics();
  const double u_min = k.cx - k.fx * 0.9 / 2.9, u_max = k.cx + k.fx * 0.1 / 2.9;
  const double v_min = k.cy - k.fy * 0.5 / 2.9, v_max = k.cy + k.fy * 0.1 / 2.9;
  size_t inside = 0, wrong = 0;
  for (int v = 0; v < k.height; ++v)
    for (int u = 0; u < k.width; ++u) {
      // Pixel centres within 1e-3 px of the outline could go either way.
      const double margin = std::min({std::abs(u - u_min), std::abs(u - u_max), std::abs(v - v_min), std::abs(v - v_max)});
      if (margin < 1e-3) continue;
      const bool expected = u > u_min && u < u_max && v > v_min && v < v_max;
      const float z = frame.depth[v * k.width + u];
      if (expected) {
        ++inside;
        wrong += std::abs(z - 2.9f) > 1e-4f;
      } else {
        wrong += z != 0.0f;
      }
    }
  EXPECT_EQ(wrong, 0u);
  // About 181 x 109 pixels.
  EXPECT_GT(inside, 19000u);
  EXPECT_LT(inside, 20500u);
  EXPECT_GT(frame.depth[200 * k.width + 200], 0.0f) << "box must be up-left of the centre";
  EXPECT_EQ(frame.depth[300 * k.width + 450], 0.0f);
}

TEST(DepthRenderer, NearerSurfaceWinsWhateverTheOrder) {
  World w = emptyWorld();
  w.boxes.push_back(Box{{4.0, 0.0, 1.0}, {0.2, 10.0, 10.0}, 0.0});  // far, listed first
  w.boxes.push_back(Box{{2.0, 0.0, 1.0}, {0.2, 0.5, 0.5}, 0.0});  // near, small
  const DepthRenderer renderer(triangulateWorld(w), CameraIntrinsics{});
  DepthFrame frame;
  renderer.render(cameraPose({0.0, 0.0, 1.0}, 0.0), frame);
  EXPECT_NEAR(frame.depth[240 * 640 + 320], 1.9f, 1e-5f);
  EXPECT_NEAR(frame.depth[20 * 640 + 20], 3.9f, 1e-5f);
}

TEST(DepthRenderer, FloorMatchesAnalyticDepthAndIsClippedAtNearAndFar) {
  // The floor quad reaches behind the camera, so it needs near-plane clipping to render.
  World w;
  const double max_range = 6.0;
  const DepthRenderer renderer(triangulateWorld(w), CameraIntrinsics{}, max_range);
  DepthFrame frame;
  renderer.render(cameraPose({0.3, -0.2, 1.0}, 0.4), frame);
  const CameraIntrinsics& k = renderer.intrinsics();
  for (int v = 0; v < k.height; ++v) {
    // Level camera 1 m up: the floor at row v (below the horizon) is at z = fy / (v - cy).
    const double expected = v > k.cy ? k.fy * 1.0 / (v - k.cy) : 0.0;
    for (int u = 0; u < k.width; u += 7) {
      const float z = frame.depth[v * k.width + u];
      if (expected > max_range * (1 + 1e-6) || expected == 0.0) {
        ASSERT_EQ(z, 0.0f) << "row " << v << " is beyond range or above the horizon";
      } else if (expected < max_range * (1 - 1e-6)) {
        ASSERT_NEAR(z, expected, 1e-4 * expected) << "row " << v;
      }
    }
  }
  // Tilted towards the floor: every reprojected point lies on z = 0 within 1 mm.
  const Eigen::Isometry3d T = cameraPose({1.0, 2.0, 0.8}, -2.0, 0.7);
  renderer.render(T, frame);
  size_t valid = 0;
  for (int v = 0; v < k.height; ++v)
    for (int u = 0; u < k.width; ++u) {
      const float z = frame.depth[v * k.width + u];
      if (z <= 0.0f) continue;
      ++valid;
      ASSERT_NEAR((T * reproject(k, u, v, z)).z(), 0.0, 1e-3);
    }
  EXPECT_GT(valid, frame.depth.size() / 2);
}

TEST(DepthRenderer, FacesAreOneSidedAndBuffersAreReused) {
  World w = emptyWorld();
  w.boxes.push_back(Box{{0.0, 0.0, 1.0}, {4.0, 4.0, 4.0}, 0.0});
  const DepthRenderer renderer(triangulateWorld(w), CameraIntrinsics{});
  DepthFrame frame;
  renderer.render(cameraPose({0.0, 0.0, 1.0}, 0.0), frame);  // inside the box
  for (float z : frame.depth) ASSERT_EQ(z, 0.0f);
  const float* depth = frame.depth.data();
  const float* cosine = frame.cos_incidence.data();
  renderer.render(cameraPose({-5.0, 0.0, 1.0}, 0.0), frame);  // outside, looking at it
  EXPECT_NEAR(frame.depth[240 * 640 + 320], 3.0f, 1e-5f);
  EXPECT_EQ(frame.depth.data(), depth);
  EXPECT_EQ(frame.cos_incidence.data(), cosine);
}

TEST(DepthRenderer, RejectsBadArguments) {
  CameraIntrinsics bad;
  bad.width = 0;
  EXPECT_THROW(DepthRenderer(TriangleMesh{}, bad), std::invalid_argument);
  EXPECT_THROW(DepthRenderer(TriangleMesh{}, CameraIntrinsics{}, 0.0), std::invalid_argument);
  TriangleMesh broken;
  broken.vertices.emplace_back(0.0f, 0.0f, 0.0f);
  broken.triangles.emplace_back(0, 1, 2);
  broken.normals.emplace_back(0.0f, 0.0f, 1.0f);
  EXPECT_THROW(DepthRenderer(broken, CameraIntrinsics{}), std::invalid_argument);
}

// ---------------------------------------------------------------- KinectNoiseModel

namespace {

/// A uniform frame (one depth, one incidence) and the fraction of its pixels a gate keeps.
struct GateCase {
  float depth;
  float cos_incidence;
  double kept;
  const char* why;
};

/// Applies one model (no random dropout, seed 1) to the uniform frames in turn, expecting each
/// to keep the whole VGA frame or none of it as its case says.
void expectGateKeeps(const std::vector<GateCase>& cases) {
  KinectNoiseModel model(noDropout(), 1);
  std::vector<uint16_t> mm;
  for (const GateCase& c : cases) {
    model.apply(constantFrame(c.depth, c.cos_incidence), mm);
    ASSERT_EQ(mm.size(), 640u * 480u);
    EXPECT_EQ(validFraction(mm), c.kept) << c.why << " (" << c.depth << " m, cos " << c.cos_incidence << ")";
  }
}

}  // namespace

TEST(KinectNoiseModel, RangeGate) {
  expectGateKeeps({
      {0.45f, 1.0f, 0.0, "nearer than min_range"},
      {4.6f, 1.0f, 0.0, "farther than max_range"},
      {0.0f, 0.0f, 0.0, "no hit"},
      {0.55f, 1.0f, 1.0, "beyond min_range"},
      {4.4f, 1.0f, 1.0, "within max_range"},
  });
}

TEST(KinectNoiseModel, GrazingGate) {
  expectGateKeeps({
      {2.0f, 0.14f, 0.0, "grazing: below min_cos_incidence"},
      {2.0f, 0.16f, 1.0, "above min_cos_incidence"},
  });
}

TEST(KinectNoiseModel, EdgeHolesAtDepthJumps) {
  KinectNoiseModel model(noDropout(), 1);
  std::vector<uint16_t> mm;
  // Vertical step at column 300 and horizontal step at row 200.
  auto step_frame = [](float near_z, float far_z) {
    DepthFrame f = constantFrame(near_z, 1.0f);
    for (int v = 0; v < f.height; ++v)
      for (int u = 0; u < f.width; ++u)
        if (u >= 300 || v >= 200) f.depth[v * f.width + u] = far_z;
    return f;
  };
  model.apply(step_frame(1.0f, 1.5f), mm);
  for (int v = 0; v < 480; ++v)
    for (int u = 0; u < 640; ++u) {
      const bool at_edge = (v < 200 && (u == 299 || u == 300)) || (u < 300 && (v == 199 || v == 200));
      ASSERT_EQ(mm[v * 640 + u] == 0, at_edge) << "pixel " << u << "," << v;
    }
  // Jumps below the thresholds leave no holes: 8 cm (absolute 10 cm), and 12 cm at 3 m
  // (relative 5 %: 15 cm) ...
  model.apply(step_frame(1.0f, 1.08f), mm);
  EXPECT_EQ(validFraction(mm), 1.0);
  model.apply(step_frame(3.0f, 3.12f), mm);
  EXPECT_EQ(validFraction(mm), 1.0);
  // ... but 12 cm at 1 m does.
  model.apply(step_frame(1.0f, 1.12f), mm);
  EXPECT_LT(validFraction(mm), 1.0);
  // A pixel next to one with no hit is an edge too.
  DepthFrame isolated = constantFrame(2.0f, 1.0f);
  isolated.depth[100 * 640 + 100] = 0.0f;
  model.apply(isolated, mm);
  EXPECT_EQ(mm[100 * 640 + 101], 0);
  EXPECT_EQ(mm[99 * 640 + 100], 0);
  EXPECT_GT(mm[100 * 640 + 102], 0);
}

TEST(KinectNoiseModel, AxialNoiseSigmaAtTwoMetres) {
  const KinectNoiseParams params = noDropout();
  KinectNoiseModel model(params, 7);
  const double z0 = 2.0;
  double sum = 0.0, sum_sq = 0.0;
  size_t count = 0;
  std::vector<uint16_t> mm;
  for (int frame = 0; frame < 3; ++frame) {
    model.apply(constantFrame(static_cast<float>(z0), 1.0f), mm);
    for (uint16_t d : mm) {
      ASSERT_GT(d, 0);
      const double e = d * 1e-3 - z0;
      sum += e;
      sum_sq += e * e;
      ++count;
    }
  }
  const double mean = sum / count;
  const double rms = std::sqrt(sum_sq / count);
  const double nominal = params.axial_sigma_coeff * z0 * z0;  // 5.7 mm
  EXPECT_NEAR(model.axialSigma(z0), nominal, 1e-15);
  EXPECT_LT(std::abs(mean), 0.5e-3) << "noise must be unbiased";
  EXPECT_NEAR(rms, nominal, 0.15 * nominal) << "rms error after quantisation, nominal sigma " << nominal;

  // Sharper: the exact rms of Gaussian noise followed by rounding to disparity levels.
  const double levels_times_z = params.focal_px * params.baseline_m / params.disparity_subpixel;
  double expected_sq = 0.0;
  for (int level = 1; level < 2000; ++level) {
    const double z_far = levels_times_z / (level - 0.5), z_near = levels_times_z / (level + 0.5);
    const double p = normalCdf((z_far - z0) / nominal) - normalCdf((z_near - z0) / nominal);
    const double e = std::round(1000.0 * levels_times_z / level) * 1e-3 - z0;
    expected_sq += p * e * e;
  }
  EXPECT_NEAR(rms, std::sqrt(expected_sq), 0.03 * std::sqrt(expected_sq));
}

TEST(KinectNoiseModel, DisparityQuantisation) {
  KinectNoiseParams params = noDropout();
  params.axial_sigma_coeff = 0.0;
  KinectNoiseModel model(params, 1);
  std::vector<uint16_t> mm;
  // 2 m is exactly disparity level 174 (f b / subpixel = 348): it stays 2000 mm.
  model.apply(constantFrame(2.0f, 1.0f), mm);
  EXPECT_EQ(mm[1000], 2000);
  // 2.5 m -> level 139.2 -> 139 -> 2.50360 m.
  model.apply(constantFrame(2.5f, 1.0f), mm);
  EXPECT_EQ(mm[1000], 2504);
  // A smooth ramp from 3.0 to 3.2 m comes out in steps of about z^2 * subpixel / (f b) = 2.6 cm.
  DepthFrame ramp = constantFrame(3.0f, 1.0f, 640, 4);
  for (int v = 0; v < 4; ++v)
    for (int u = 0; u < 640; ++u) ramp.depth[v * 640 + u] = 3.0f + 0.2f * u / 640.0f;
  model.apply(ramp, mm);
  std::vector<int> distinct;
  for (int u = 0; u < 640; ++u)
    if (distinct.empty() || distinct.back() != mm[640 + u]) distinct.push_back(mm[640 + u]);
  ASSERT_GE(distinct.size(), 7u);
  EXPECT_NEAR(model.quantisationStep(3.1), 0.0276, 0.0001);
  for (size_t i = 1; i < distinct.size(); ++i) {
    const double step = model.quantisationStep(0.5e-3 * (distinct[i] + distinct[i - 1]));
    EXPECT_NEAR((distinct[i] - distinct[i - 1]) * 1e-3, step, 0.02 * step + 1e-3);  // + mm rounding
  }
}

TEST(KinectNoiseModel, DropoutRate) {
  KinectNoiseParams params;
  params.random_dropout = 0.1;
  KinectNoiseModel model(params, 3);
  std::vector<uint16_t> mm;
  model.apply(constantFrame(2.0f, 1.0f), mm);
  EXPECT_NEAR(1.0 - validFraction(mm), 0.1, 0.005);
}

TEST(KinectNoiseModel, DeterministicPerSeed) {
  const DepthFrame ideal = constantFrame(2.0f, 1.0f);
  KinectNoiseModel a(KinectNoiseParams{}, 123), b(KinectNoiseParams{}, 123), c(KinectNoiseParams{}, 124);
  std::vector<uint16_t> a1, a2, b1, b2, c1;
  a.apply(ideal, a1);
  a.apply(ideal, a2);
  b.apply(ideal, b1);
  b.apply(ideal, b2);
  c.apply(ideal, c1);
  EXPECT_EQ(a1, b1);
  EXPECT_EQ(a2, b2);
  EXPECT_NE(a1, a2) << "consecutive frames get fresh noise";
  EXPECT_NE(a1, c1) << "another seed, other noise";
}

TEST(KinectNoiseModel, RejectsBadInput) {
  KinectNoiseParams bad;
  bad.min_range = 5.0;
  EXPECT_THROW(KinectNoiseModel(bad, 1), std::invalid_argument);
  KinectNoiseModel model(KinectNoiseParams{}, 1);
  DepthFrame broken = constantFrame(2.0f, 1.0f);
  broken.cos_incidence.pop_back();
  std::vector<uint16_t> mm;
  EXPECT_THROW(model.apply(broken, mm), std::invalid_argument);
}

// ---------------------------------------------------------------- default world

namespace {

/// Share of the image showing non-floor surfaces 0.5 - 4.5 m away, and the smallest
/// eigenvalue of the sum of n n^T over their horizontal normals (per image pixel): how well
/// point-to-plane ICP pins x, y. Every other pixel in both directions, for speed.
struct ViewStructure {
  double fraction = 0.0;
  double min_eigenvalue = 0.0;
};

ViewStructure viewStructure(const DepthRenderer& renderer, const Eigen::Isometry3d& T, DepthFrame& frame) {
  renderer.render(T, frame);
  const CameraIntrinsics& k = renderer.intrinsics();
  auto point = [&](int u, int v) { return (T * reproject(k, u, v, frame.depth[v * k.width + u])).eval(); };
  size_t structure = 0, samples = 0;
  Eigen::Matrix2d scatter = Eigen::Matrix2d::Zero();
  for (int v = 0; v + 1 < k.height; v += 2)
    for (int u = 0; u + 1 < k.width; u += 2) {
      ++samples;
      const float z = frame.depth[v * k.width + u];
      if (z < 0.5f || z > 4.5f) continue;
      const Eigen::Vector3d p = point(u, v);
      if (p.z() < 0.05) continue;  // floor
      ++structure;
      const float right = frame.depth[v * k.width + u + 1], below = frame.depth[(v + 1) * k.width + u];
      if (std::abs(right - z) > 0.05f || std::abs(below - z) > 0.05f) continue;
      const Eigen::Vector3d n = (point(u + 1, v) - p).cross(point(u, v + 1) - p).normalized();
      scatter += n.head<2>() * n.head<2>().transpose();
    }
  ViewStructure s;
  s.fraction = static_cast<double>(structure) / samples;
  // Smaller eigenvalue of the symmetric 2x2 matrix [a b; b c].
  const double a = scatter(0, 0) / samples, b = scatter(0, 1) / samples, c = scatter(1, 1) / samples;
  s.min_eigenvalue = 0.5 * (a + c) - std::sqrt(0.25 * (a - c) * (a - c) + b * b);
  return s;
}

}  // namespace

TEST(DefaultWorld, StructureInRangeFromEveryPointAndHeadingOfTheLoopArea) {
  const World world = loadWorldYaml(std::string(WHEELCHAIR_NAV_SOURCE_DIR) + "/worlds/mocap_lab.yaml");
  const DepthRenderer renderer(triangulateWorld(world), CameraIntrinsics{});
  DepthFrame frame;
  for (double x = -0.6; x <= 2.61; x += 0.8)
    for (double y = -2.6; y <= 2.61; y += 0.8)
      for (int heading = 0; heading < 360; heading += 30) {
        const ViewStructure s = viewStructure(renderer, cameraPose({x, y, 1.0}, heading * kPi / 180.0), frame);
        EXPECT_GT(s.fraction, 0.015) << "little structure seen from (" << x << ", " << y << ") heading " << heading;
      }
}

TEST(DefaultWorld, IcpIsWellConditionedAlongTheSquareLoops) {
  const World world = loadWorldYaml(std::string(WHEELCHAIR_NAV_SOURCE_DIR) + "/worlds/mocap_lab.yaml");
  const DepthRenderer renderer(triangulateWorld(world), CameraIntrinsics{});
  DepthFrame frame;
  // A view of one flat wall has a near-zero eigenvalue; these views must see at least
  // two clearly different horizontal surface directions.
  auto check = [&](double x, double y, double heading_deg) {
    const ViewStructure s = viewStructure(renderer, cameraPose({x, y, 1.0}, heading_deg * kPi / 180.0), frame);
    EXPECT_GT(s.min_eigenvalue, 0.01) << "at (" << x << ", " << y << ") heading " << heading_deg;
  };
  for (double s = 0.0; s <= 2.0; s += 0.25) {
    check(s, 0.0, 0.0);          // shared first side
    check(2.0, -s, -90.0);       // clockwise square
    check(2.0 - s, -2.0, 180.0);
    check(0.0, -2.0 + s, 90.0);
    check(2.0, s, 90.0);         // counter-clockwise square
    check(2.0 - s, 2.0, 180.0);
    check(0.0, 2.0 - s, 270.0);
  }
  // Turns in place at the corners: (x, y, from heading, to heading).
  const double turns[][4] = {{2, 0, 0, -90}, {2, -2, -90, -180}, {0, -2, 180, 90}, {0, 0, 90, 0},
                             {2, 0, 0, 90},  {2, 2, 90, 180},    {0, 2, 180, 270}, {0, 0, 270, 360}};
  for (const auto& t : turns)
    for (int i = 0; i <= 6; ++i) check(t[0], t[1], t[2] + (t[3] - t[2]) * i / 6.0);
}

TEST(DefaultWorld, EmptyWallViewIsASinglePlane) {
  const World world = loadWorldYaml(std::string(WHEELCHAIR_NAV_SOURCE_DIR) + "/worlds/empty_wall.yaml");
  const DepthRenderer renderer(triangulateWorld(world), CameraIntrinsics{});
  DepthFrame frame;
  const ViewStructure s = viewStructure(renderer, cameraPose({2.0, 0.0, 1.0}, 0.0), frame);
  EXPECT_GT(s.fraction, 0.99);
  EXPECT_LT(s.min_eigenvalue, 1e-4);
  for (float z : frame.depth) ASSERT_NEAR(z, 1.45f, 1e-4f);
}

TEST(DefaultWorld, NoisyFrameFromTheStartPoseSeesEnough) {
  const World world = loadWorldYaml(std::string(WHEELCHAIR_NAV_SOURCE_DIR) + "/worlds/mocap_lab.yaml");
  const DepthRenderer renderer(triangulateWorld(world), CameraIntrinsics{});
  KinectNoiseModel model(KinectNoiseParams{}, 5);
  DepthFrame frame;
  std::vector<uint16_t> mm;
  renderer.render(cameraPose({world.start_pose.x(), world.start_pose.y(), 1.0}, world.start_pose.z()), frame);
  model.apply(frame, mm);
  // The far wall (4.95 m) is out of range; furniture and floor fill about half the image.
  EXPECT_GT(validFraction(mm), 0.3);
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
