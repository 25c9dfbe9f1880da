// fakenect recordings: the files and INDEX.txt fakenect reads (names it parses with
// "%c-%lf-%u-%*s", a one-line PGM header, raw uint16 pixels), and a simulated recording whose
// frames decode back to the rendered depth and whose poses follow the script.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <unistd.h>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "wheelchair_nav/localization/encoder/chair_profile.hpp"
#include "wheelchair_nav/sensors/fakenect_dump_writer.hpp"
#include "wheelchair_nav/simulation/simulated_fakenect_recording.hpp"
#include "wheelchair_nav/simulation/world.hpp"

using namespace wheelchair_nav;

namespace {

std::string tempDir(const std::string& name) {
  const std::string dir = (std::filesystem::temp_directory_path() / (name + "_" + std::to_string(::getpid()))).string();
  std::filesystem::remove_all(dir);
  return dir;
}

std::vector<std::string> indexLines(const std::string& dir) {
  std::ifstream in(dir + "/INDEX.txt");
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

/// The pixels of one dump file after its header line.
std::vector<uint16_t> pixelsOf(const std::string& path, std::string& header) {
  std::ifstream in(path, std::ios::binary);
  std::getline(in, header);
  std::stringstream rest;
  rest << in.rdbuf();
  const std::string bytes = rest.str();
  std::vector<uint16_t> pixels(bytes.size() / 2);
  std::memcpy(pixels.data(), bytes.data(), pixels.size() * 2);
  return pixels;
}

}  // namespace

TEST(FakenectDumpWriter, FilesAndIndexAsFakenectReadsThem) {
  const std::string dir = tempDir("fakenect_writer");
  FakenectDumpWriter dump(dir);
  std::vector<uint16_t> raw(4 * 3, kKinectRawNoValue);
  raw[5] = 700;
  dump.addDepth(1000.0, 7, raw, 4, 3);
  dump.addDepth(1000.0 + 1.0 / 30.0, 8, raw, 4, 3);
  EXPECT_EQ(dump.frames(), 2u);
  const std::vector<std::string> lines = indexLines(dir);
  ASSERT_EQ(lines.size(), 2u);
  char type = 0;
  double time = 0.0;
  unsigned timestamp = 0;
  // fakenect's own parse of the name.
  ASSERT_EQ(std::sscanf(lines[1].c_str(), "%c-%lf-%u-%*s", &type, &time, &timestamp), 3);
  EXPECT_EQ(type, 'd');
  EXPECT_NEAR(time, 1000.0 + 1.0 / 30.0, 1e-6);
  EXPECT_EQ(timestamp, 8u);
  std::string header;
  const std::vector<uint16_t> pixels = pixelsOf(dir + "/" + lines[0], header);
  EXPECT_EQ(header, "P5 4 3 65535");
  EXPECT_EQ(pixels, raw);
  EXPECT_THROW(dump.addDepth(1000.0, 9, raw, 4, 3), std::invalid_argument);  // time not increasing
  EXPECT_THROW(dump.addDepth(1001.0, 9, raw, 5, 3), std::invalid_argument);  // wrong size
  std::filesystem::remove_all(dir);
}

TEST(SimulatedFakenectRecording, FramesFollowTheScriptAndDecodeToRange) {
  const World world = loadWorldYaml(WHEELCHAIR_NAV_SOURCE_DIR "/worlds/mocap_lab.yaml");
  const ChairProfile chair = loadChairProfile(WHEELCHAIR_NAV_SOURCE_DIR "/config/chairs/paper.yaml");
  SimulatedRecordingOptions options;
  options.camera = *chair.camera("odom_camera");
  options.camera.intrinsics = kinectV1DepthIntrinsics();
  options.frame_rate = 10.0;
  options.script = stillDriveStill(0.1, DriveSegment{0.3, 0.5, 0.2}, 0.1);  // 0.5 s: 6 frames
  const std::string dir = tempDir("fakenect_recording");
  const std::vector<StampedPose2D> truth = recordSimulatedFakenectDump(world, options, dir);
  ASSERT_EQ(truth.size(), 6u);
  ASSERT_EQ(indexLines(dir).size(), 6u);
  // Still, then 0.3 s at 0.5 m/s and 0.2 rad/s (an arc of 0.15 m, 0.06 rad), still.
  const Pose2D start{world.start_pose.x(), world.start_pose.y(), world.start_pose.z()};
  const Pose2D first = start.inverse() * truth[1].pose;
  EXPECT_NEAR(std::hypot(first.x, first.y), 0.0, 1e-9);  // t = 0.1: the drive just starts
  const Pose2D end = start.inverse() * truth.back().pose;
  const double R = 0.5 / 0.2;
  EXPECT_NEAR(end.x, R * std::sin(0.06), 1e-9);
  EXPECT_NEAR(end.y, R * (1.0 - std::cos(0.06)), 1e-9);
  EXPECT_NEAR(end.yaw, 0.06, 1e-9);
  EXPECT_NEAR(truth[1].t - truth[0].t, 0.1, 1e-9);

  // The frames are 11-bit disparity of the lab: most pixels have a return, within the
  // Kinect's range once decoded.
  std::string header;
  const std::vector<uint16_t> raw = pixelsOf(dir + "/" + indexLines(dir)[0], header);
  EXPECT_EQ(header, "P5 640 480 65535");
  ASSERT_EQ(raw.size(), 640u * 480u);
  const KinectDisparityModel model;
  size_t valid = 0;
  for (uint16_t r : raw) {
    if (r == kKinectRawNoValue) continue;
    ASSERT_LT(r, kKinectRawNoValue);
    const double z = model.metres(r);
    EXPECT_GT(z, 0.45);
    EXPECT_LT(z, 4.6);
    ++valid;
  }
  EXPECT_GT(valid, raw.size() / 2);
  std::filesystem::remove_all(dir);
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
