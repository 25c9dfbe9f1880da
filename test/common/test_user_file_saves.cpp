// Every writer of the user's files (TUM trajectories, CSVs, JSON reports, YAML results, chair
// profiles, fakenect and TUM RGB-D frames) saves through common/atomic_file: a full disk
// (RLIMIT_FSIZE, writes past it fail with EFBIG) gives an error saying why, the file saved
// before stays byte for byte, and no temporary file is left beside it.
#include <gtest/gtest.h>

#include <functional>
#include <string>

#include "scratch_files.hpp"
#include "wheelchair_nav/common/json_writer.hpp"
#include "wheelchair_nav/evaluation/tum_io.hpp"
#include "wheelchair_nav/localization/encoder/chair_profile.hpp"
#include "wheelchair_nav/localization/fusion/motion_covariances.hpp"
#include "wheelchair_nav/localization/icp_parameter_search.hpp"
#include "wheelchair_nav/localization/offline_steps_csv.hpp"
#include "wheelchair_nav/localization/self_calibration_report.hpp"
#include "wheelchair_nav/sensors/fakenect_dump_writer.hpp"
#include "wheelchair_nav/sensors/tum_rgbd_writer.hpp"

namespace wheelchair_nav {
namespace {

using namespace testing_files;

class UserFileSaves : public ScratchDirTest {
 protected:
  /// Saves with `save(first)` normally, then with `save(false)` on a disk that is full after
  /// `limit` bytes: the error must say why and the first file must be intact.
  void expectFullDiskKeepsTheOldFile(const std::string& file, const std::function<void(bool first)>& save,
                                     rlim_t limit = 8) {
    save(true);
    const std::string old = readBytes(file);
    ASSERT_GT(old.size(), limit) << file << ": the test needs a first file larger than the limit";
    const std::set<std::string> names = namesIn(dir_);
    std::string error;
    {
      FileSizeLimit full(limit);
      ASSERT_TRUE(full.ok());
      error = errorOf<std::exception>([&] { save(false); });
    }
    EXPECT_NE(error.find("File too large"), std::string::npos) << file << ": no error, or not why: '" << error << "'";
    EXPECT_NE(error.find(file), std::string::npos) << "the error does not name the file: " << error;
    EXPECT_TRUE(holdsBytes(file, old));
    EXPECT_EQ(namesIn(dir_), names);
  }
};

std::vector<StampedPose2D> trajectory(int n) {
  std::vector<StampedPose2D> poses(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) poses[static_cast<size_t>(i)].t = i, poses[static_cast<size_t>(i)].pose.x = 0.1 * i;
  return poses;
}

TEST_F(UserFileSaves, TumTrajectory) {
  const std::string file = path("estimate.tum");
  expectFullDiskKeepsTheOldFile(file, [&](bool first) { writeTumTrajectory(file, trajectory(first ? 3 : 30)); });
}

TEST_F(UserFileSaves, ErrorSeriesCsv) {
  const std::string file = path("errors.csv");
  expectFullDiskKeepsTheOldFile(file, [&](bool first) {
    writeErrorSeriesCsv(file, std::vector<ErrorSample>(first ? 2 : 20, ErrorSample{1.0, 2.0, 0.1, 3.0}));
  });
}

TEST_F(UserFileSaves, JsonReport) {
  const std::string file = path("report.json");
  expectFullDiskKeepsTheOldFile(file, [&](bool first) {
    JsonObject o;
    o.add("frames", first ? 3 : 300).add("name", "a longer report");
    writeJsonFile(file, o);
  });
}

TEST_F(UserFileSaves, OfflineStepsCsv) {
  const std::string file = path("steps.csv");
  expectFullDiskKeepsTheOldFile(file, [&](bool first) {
    OfflineOdometryResult r;
    r.steps.resize(first ? 1 : 5);
    writeOfflineStepsCsv(file, r);
  });
}

TEST_F(UserFileSaves, IcpCalibrationYaml) {
  const std::string file = path("icp_calibrated.yaml");
  expectFullDiskKeepsTheOldFile(file, [&](bool first) {
    writeIcpCalibrationYaml(file, IcpConfig{}, first ? "first search" : "second search");
  });
}

TEST_F(UserFileSaves, MotionCovariancesYaml) {
  const std::string file = path("covariances.yaml");
  expectFullDiskKeepsTheOldFile(file, [&](bool first) {
    saveMotionCovariancesYaml(file, MotionCovariances{}, {{"source", first ? "first" : "second"}});
  });
}

// calibrate_from_bag --self-calibrate's profile: the copy went through a truncating ofstream.
TEST_F(UserFileSaves, SelfCalibratedChair) {
  const std::string chair = path("chair.yaml"), file = path("learned.yaml");
  writeBytes(chair,
             "name: test\nwheel_radius: 0.17\nwheelbase: 0.56\nticks_per_revolution: 4096\ncounter_bits: 32\n"
             "cameras: []\ncontroller: {max_linear_velocity: 0.3, max_angular_velocity: 0.5, "
             "max_linear_acceleration: 0.3, max_angular_acceleration: 0.8}\n");
  expectFullDiskKeepsTheOldFile(file, [&](bool first) {
    EncoderCalibration c;
    c.wheelbase_scale = first ? 1.05 : 1.07;
    saveSelfCalibratedChair(chair, file, c, OfflineSelfCalibrationStats{}, "run.bag");
  });
}

// A small frame fits in the stream's buffer: its error shows only at the close, and the frame
// must then not be listed in INDEX.txt.
TEST_F(UserFileSaves, FakenectFrameOnAFullDiskIsReported) {
  FakenectDumpWriter writer(path("dump"));
  std::string error;
  {
    FileSizeLimit full(30);  // the 45-byte frame does not fit, its 17-byte INDEX line does
    ASSERT_TRUE(full.ok());
    error = errorOf<std::exception>([&] { writer.addDepth(1.0, 0, std::vector<uint16_t>(16, 100), 4, 4); });
  }
  EXPECT_NE(error.find("File too large"), std::string::npos) << "'" << error << "'";
  EXPECT_EQ(readBytes(path("dump/INDEX.txt")), "");
  EXPECT_EQ(namesIn(dir_ / "dump"), (std::set<std::string>{"INDEX.txt"}));
}

// A TUM RGB-D export: a depth PNG that does not fit is an error and is not listed.
TEST_F(UserFileSaves, TumRgbdFrameOnAFullDiskIsReported) {
  std::string error;
  {
    TumRgbdWriter writer(path("tum"));
    DepthImage depth;
    depth.width = depth.height = 64;
    depth.values.resize(64 * 64);
    for (size_t i = 0; i < depth.values.size(); ++i) depth.values[i] = static_cast<uint16_t>(500 + (i * 7919) % 3000);
    FileSizeLimit full(2000);  // the ~8 kB PNG does not fit, the lists' lines do
    ASSERT_TRUE(full.ok());
    error = errorOf<std::exception>([&] { writer.addFrame(1.0, depth, Eigen::Isometry3d::Identity()); });
  }
  EXPECT_NE(error.find("File too large"), std::string::npos) << "'" << error << "'";
  EXPECT_EQ(readBytes(path("tum/depth.txt")).find("1.000000"), std::string::npos) << "the lost frame is listed";
  EXPECT_TRUE(fs::is_empty(path("tum/depth"))) << "a partial PNG was left";
}

}  // namespace
}  // namespace wheelchair_nav

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
