// Chair profiles (config/chairs/*.yaml): every shipped one loads and agrees with its simulated
// truth where the user measured it (the mounts); a calibration round-trips through
// saveChairCalibration / loadChairProfile keeping every header line byte for byte; bad files
// are refused naming the file and the key.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <unistd.h>

#include "validation_expectations.hpp"
#include "paper_like_chair.hpp"
#include "wheelchair_nav/localization/encoder/chair_profile.hpp"
#include "wheelchair_nav/localization/encoder/encoder_odometry.hpp"
#include "wheelchair_nav/localization/encoder/encoder_odometry_config_reader.hpp"
#include "wheelchair_nav/simulation/platform_model.hpp"

namespace wheelchair_nav {
namespace {

namespace fs = std::filesystem;

std::string configPath(const std::string& name) { return std::string(WHEELCHAIR_NAV_SOURCE_DIR) + "/config/" + name; }

std::string readText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}
void writeText(const std::string& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

using testing_chairs::kPaperLike;

/// A temporary directory for one test, removed after it.
class ChairProfileFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("test_chair_profile_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  fs::path dir_;
};

void expectRefused(const std::string& yaml, const std::string& key) {
  try {
    parseChairProfile(yaml, "bad.yaml");
    FAIL() << "accepted, expected a complaint about '" << key << "':\n" << yaml;
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("'" + key + "'"), std::string::npos) << what;
    EXPECT_NE(what.find("bad.yaml"), std::string::npos) << what;
  }
}

/// kPaperLike with the line starting with `prefix` replaced (or removed when empty).
std::string withLine(const std::string& prefix, const std::string& replacement) {
  std::istringstream in(kPaperLike);
  std::string out, line;
  while (std::getline(in, line)) {
    if (line.rfind(prefix, 0) == 0) {
      if (!replacement.empty()) out += replacement + "\n";
    } else {
      out += line + "\n";
    }
  }
  return out;
}

TEST(ChairProfile, EveryShippedProfileLoads) {
  size_t loaded = 0;
  for (const auto& entry : fs::directory_iterator(configPath("chairs"))) {
    if (entry.path().extension() != ".yaml") continue;
    SCOPED_TRACE(entry.path().string());
    const ChairProfile chair = loadChairProfile(entry.path().string());
    EXPECT_EQ(chair.name, entry.path().stem().string());
    EXPECT_EQ(chair.validate(), "");
    EXPECT_FALSE(chair.has_calibration) << "a fresh user's chair is nominal";
    ASSERT_NE(chair.camera("odom_camera"), nullptr);
    ASSERT_NE(chair.camera("obstacle_camera"), nullptr);
    // The user measured the mounts: they agree with the simulated truth's, when there is one.
    const std::string platform = configPath("platform_" + chair.name + ".yaml");
    if (fs::exists(platform)) {
      const PlatformModel truth = loadPlatformYaml(platform);
      EXPECT_DOUBLE_EQ(chair.wheel_radius_m, truth.wheel_radius_m);
      EXPECT_DOUBLE_EQ(chair.wheelbase_m, truth.wheelbase_m);
      EXPECT_EQ(chair.ticks_per_revolution, truth.ticks_per_revolution);
      for (const CameraMount& m : truth.cameras) {
        const CameraMount* told = chair.camera(m.name);
        ASSERT_NE(told, nullptr) << m.name;
        EXPECT_TRUE(told->T_base_link.isApprox(m.T_base_link, 1e-6)) << m.name;
      }
    }
    ++loaded;
  }
  EXPECT_GE(loaded, 3u);

  const ChairProfile paper = loadChairProfile(configPath("chairs/paper.yaml"));
  EXPECT_DOUBLE_EQ(paper.wheel_radius_m, 0.17);
  EXPECT_DOUBLE_EQ(paper.wheelbase_m, 0.56);
  EXPECT_EQ(paper.ticks_per_revolution, 4096);
  EXPECT_EQ(paper.counter_bits, 32);
  EXPECT_DOUBLE_EQ(paper.controller.max_linear_velocity, 0.3);
  EXPECT_DOUBLE_EQ(paper.controller.max_angular_velocity, 0.5);
  EXPECT_DOUBLE_EQ(paper.controller.max_linear_acceleration, 0.3);
  EXPECT_DOUBLE_EQ(paper.controller.max_angular_acceleration, 0.8);
  EXPECT_DOUBLE_EQ(paper.effectiveWheelbase(), 0.56);
  EXPECT_TRUE(paper.camera("odom_camera")->T_base_link.translation().isApprox(Eigen::Vector3d(0.30, 0.0, 1.10)));
  EXPECT_EQ(loadChairProfile(configPath("chairs/opposite_bias.yaml")).ticks_per_revolution, 2048);
}

TEST_F(ChairProfileFiles, CalibrationRoundTripKeepsTheHeader) {
  const std::string shipped = readText(configPath("chairs/paper.yaml"));
  const std::string file = path("chair.yaml");
  writeText(file, shipped);

  EncoderCalibration c;
  c.wheelbase_scale = 1.0876543210123;
  c.left_radius_scale = 0.9998;
  c.right_radius_scale = 1.0002;
  c.wheelbase_scale_sigma = 0.0031;
  c.radius_ratio_sigma = 1.5e-4;
  c.distance_scale_sigma = 0.002;
  const std::map<std::string, std::string> meta = {
      {"source", "self-calibration \"online\", seed 3: 12 loops"}, {"date", "2024-05-01T10:00:00Z"}};
  saveChairCalibration(file, c, meta);

  const std::string saved = readText(file);
  ASSERT_EQ(saved.compare(0, shipped.size(), shipped), 0) << "the lines before the block changed:\n" << saved;
  ChairProfile loaded = loadChairProfile(file);
  ASSERT_TRUE(loaded.has_calibration);
  EXPECT_EQ(loaded.calibration.wheelbase_scale, c.wheelbase_scale);  // exactly: shortest round-trip digits
  EXPECT_EQ(loaded.calibration.left_radius_scale, c.left_radius_scale);
  EXPECT_EQ(loaded.calibration.right_radius_scale, c.right_radius_scale);
  EXPECT_EQ(loaded.calibration.wheelbase_scale_sigma, c.wheelbase_scale_sigma);
  EXPECT_EQ(loaded.calibration.radius_ratio_sigma, c.radius_ratio_sigma);
  EXPECT_EQ(loaded.calibration.distance_scale_sigma, c.distance_scale_sigma);
  EXPECT_EQ(loaded.calibration_metadata, meta);
  EXPECT_DOUBLE_EQ(loaded.effectiveWheelbase(), 0.56 * c.wheelbase_scale);
  EXPECT_DOUBLE_EQ(loaded.leftWheelRadius(), 0.17 * 0.9998);
  EXPECT_NE(loaded.calibrationSummary().find("self-calibration"), std::string::npos);

  // Saving again replaces the block (one block, the header still byte for byte).
  c.wheelbase_scale = 1.05;
  saveChairCalibration(file, c, {{"source", "second"}});
  const std::string again = readText(file);
  EXPECT_EQ(again.compare(0, shipped.size(), shipped), 0);
  EXPECT_EQ(again.find("calibration:"), again.rfind("calibration:"));
  loaded = loadChairProfile(file);
  EXPECT_EQ(loaded.calibration.wheelbase_scale, 1.05);
  EXPECT_EQ(loaded.calibration_metadata.at("source"), "second");
  EXPECT_EQ(loaded.calibration_metadata.size(), 1u);
  // No temporary file left behind.
  size_t files = 0;
  for (const auto& entry : fs::directory_iterator(dir_)) files += entry.is_regular_file();
  EXPECT_EQ(files, 1u);

  // A profile without the marker gets it, after its own last line (even one without a newline).
  const std::string bare = std::string(kPaperLike) + "# my own comment";
  writeText(file, bare);
  saveChairCalibration(file, c, {});
  const std::string marked = readText(file);
  EXPECT_EQ(marked.compare(0, bare.size(), bare), 0);
  EXPECT_NE(marked.find(kChairCalibrationMarker), std::string::npos);
  EXPECT_TRUE(loadChairProfile(file).has_calibration);
}

TEST_F(ChairProfileFiles, SaveRefusesAndLeavesTheFileAlone) {
  const std::string file = path("chair.yaml");
  EXPECT_THROW(saveChairCalibration(path("missing.yaml"), EncoderCalibration{}, {}), std::runtime_error);

  // A key after the calibration block would be lost: refused.
  const std::string trailing = std::string(kPaperLike) +
                               "calibration:\n  wheelbase_scale: 1.0\n  left_radius_scale: 1.0\n"
                               "  right_radius_scale: 1.0\nextra_key_after: 1\n";
  writeText(file, trailing);
  try {
    saveChairCalibration(file, EncoderCalibration{}, {});
    FAIL() << "saved over a block that is not the last";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(file), std::string::npos) << e.what();
  }
  EXPECT_EQ(readText(file), trailing);

  // An absurd calibration is not written.
  writeText(file, kPaperLike);
  EncoderCalibration absurd;
  absurd.wheelbase_scale = 7.0;
  try {
    saveChairCalibration(file, absurd, {});
    FAIL() << "saved an absurd calibration";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("wheelbase_scale"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(file), std::string::npos) << e.what();
  }
  EXPECT_THROW(saveChairCalibration(file, EncoderCalibration{}, {{"bad key: x", "v"}}), std::runtime_error);
  EXPECT_EQ(readText(file), kPaperLike);
}

TEST(ChairProfile, BadFilesAreRefusedNamingTheKey) {
  EXPECT_NO_THROW(parseChairProfile(kPaperLike, "good.yaml"));
  // Missing keys.
  for (const char* key : {"name", "wheel_radius", "wheelbase", "ticks_per_revolution", "counter_bits", "cameras",
                          "controller"})
    expectRefused(withLine(std::string(key) + ":", ""), key);
  expectRefused(withLine("odom_camera:", ""), "odom_camera");
  expectRefused(withLine("odom_camera:", "odom_camera: {xyz: [0.3, 0, 1.1]}"), "odom_camera.rpy");
  expectRefused(withLine("controller:", "controller: {max_linear_velocity: 0.3, max_angular_velocity: 0.5, "
                                        "max_linear_acceleration: 0.3}"),
                "controller.max_angular_acceleration");
  // Unknown keys.
  expectRefused(std::string(kPaperLike) + "wheel_radious: 0.2\n", "wheel_radious");
  expectRefused(withLine("odom_camera:", "odom_camera: {xyz: [0.3, 0, 1.1], rpy: [0, 0, 0], fov: 1}"),
                "odom_camera.fov");
  expectRefused(std::string(kPaperLike) + "calibration: {wheelbase_scale: 1, left_radius_scale: 1, "
                                          "right_radius_scale: 1, wheelbase_skale_sigma: 0}\n",
                "calibration.wheelbase_skale_sigma");
  // Out of range, of the wrong type.
  expectRefused(withLine("wheelbase:", "wheelbase: -0.56"), "wheelbase");
  expectRefused(withLine("wheel_radius:", "wheel_radius: abc"), "wheel_radius");
  expectRefused(withLine("ticks_per_revolution:", "ticks_per_revolution: 4096.5"), "ticks_per_revolution");
  expectRefused(withLine("ticks_per_revolution:", "ticks_per_revolution: -1"), "ticks_per_revolution");
  expectRefused(withLine("counter_bits:", "counter_bits: 64"), "counter_bits");
  expectRefused(withLine("odom_camera:", "odom_camera: {xyz: [0.3, 0, .nan], rpy: [0, 0, 0]}"), "odom_camera.xyz");
  expectRefused(withLine("odom_camera:", "odom_camera: {xyz: [0.3, 0], rpy: [0, 0, 0]}"), "odom_camera.xyz");
  expectRefused(withLine("controller:", "controller: {max_linear_velocity: 9, max_angular_velocity: 0.5, "
                                        "max_linear_acceleration: 0.3, max_angular_acceleration: 0.8}"),
                "controller.max_linear_velocity");
  expectRefused(std::string(kPaperLike) + "calibration: {wheelbase_scale: 3, left_radius_scale: 1, "
                                          "right_radius_scale: 1}\n",
                "calibration.wheelbase_scale");
  expectRefused(std::string(kPaperLike) + "calibration: {wheelbase_scale: 1, left_radius_scale: 1}\n",
                "calibration.right_radius_scale");
  try {
    parseChairProfile("cameras: [\n", "bad.yaml");
    FAIL() << "accepted a file that is not YAML";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("bad.yaml"), std::string::npos) << e.what();
  }
  try {
    loadChairProfile("/nonexistent/chair.yaml");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/chair.yaml"), std::string::npos);
  }
}

TEST(ChairProfile, EncoderOdometryIntegratesWithTheCalibration) {
  ChairProfile chair = parseChairProfile(std::string(kPaperLike) +
                                             "calibration:\n  wheelbase_scale: 1.1\n  left_radius_scale: 0.99\n"
                                             "  right_radius_scale: 1.01\n",
                                         "calibrated.yaml");
  const EncoderOdometryConfig config = encoderOdometryConfigFromChair(chair);
  EXPECT_EQ(config.validate(), "");
  EXPECT_DOUBLE_EQ(config.leftRadius(), 0.17 * 0.99);
  EXPECT_DOUBLE_EQ(config.rightRadius(), 0.17 * 1.01);
  EXPECT_DOUBLE_EQ(config.effectiveWheelbase(), 0.56 * 1.1);

  // One revolution of each wheel, in 100 steps: the travels are the effective radii's.
  EncoderOdometry odo(config), nominal(encoderOdometryConfigFromChair(parseChairProfile(kPaperLike, "nominal.yaml")));
  for (int i = 0; i <= 100; ++i) {
    odo.update(0.01 * i, 4096 * i / 100, 4096 * i / 100, 4096);
    nominal.update(0.01 * i, 4096 * i / 100, 4096 * i / 100, 4096);
  }
  const double left = 2.0 * M_PI * 0.17 * 0.99, right = 2.0 * M_PI * 0.17 * 1.01;
  EXPECT_NEAR(odo.pose().yaw, (right - left) / (0.56 * 1.1), 1e-9);
  EXPECT_NEAR(std::hypot(odo.pose().x, odo.pose().y), 0.5 * (left + right), 1e-3);
  EXPECT_NEAR(nominal.pose().yaw, 0.0, 1e-12);
  EXPECT_NEAR(nominal.pose().x, 2.0 * M_PI * 0.17, 1e-9);

  test::expectProblemsName(config, test::KeyAt::kAnywhere, {
      {"left_radius_scale", [](auto& c) { c.calibration.left_radius_scale = 0.1; }},
  });
}

}  // namespace
}  // namespace wheelchair_nav

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
