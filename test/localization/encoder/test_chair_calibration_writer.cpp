// Saving a learned calibration (saveChairCalibration / saveChairCalibrationAs, the EKF's
// ~save_calibration into calibration_output): a save that cannot complete (a full disk, an
// unreadable profile, a missing or non-directory parent) throws naming the file and why, and
// the file saved before stays byte for byte, with no temporary file beside it.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "paper_like_chair.hpp"
#include "scratch_files.hpp"
#include "wheelchair_nav/localization/encoder/chair_profile.hpp"

namespace wheelchair_nav {
namespace {

using namespace testing_files;

using testing_chairs::kPaperLike;

EncoderCalibration learned(double wheelbase_scale) {
  EncoderCalibration c;
  c.wheelbase_scale = wheelbase_scale;
  c.wheelbase_scale_sigma = 0.003;
  return c;
}

class ChairCalibrationWriter : public ScratchDirTest {
 protected:
  void SetUp() override {
    ScratchDirTest::SetUp();
    chair_ = path("chair.yaml");
    output_ = path("learned.yaml");
    writeBytes(chair_, kPaperLike);
    saveChairCalibrationAs(chair_, output_, learned(1.05), {{"source", "first"}});
    saved_ = readBytes(output_);
    ASSERT_NE(saved_.find("wheelbase_scale: 1.05"), std::string::npos) << saved_;
  }
  std::string chair_, output_, saved_;
};

// The copy of the profile went through a plain ofstream that truncated calibration_output
// first: a full disk left it empty.
TEST_F(ChairCalibrationWriter, FullDiskKeepsTheSavedCalibration) {
  std::string error;
  {
    FileSizeLimit full(64);  // smaller than the profile: writes past 64 bytes fail (EFBIG)
    ASSERT_TRUE(full.ok());
    error = errorOf([&] { saveChairCalibrationAs(chair_, output_, learned(1.07), {{"source", "second"}}); });
  }
  EXPECT_NE(error.find("File too large"), std::string::npos) << "'" << error << "'";
  EXPECT_NE(error.find(output_), std::string::npos) << error;
  EXPECT_TRUE(holdsBytes(output_, saved_));
  EXPECT_TRUE(holdsBytes(chair_, kPaperLike));
  EXPECT_EQ(namesIn(dir_), (std::set<std::string>{"chair.yaml", "learned.yaml"}));
}

// The profile to copy cannot be read: nothing is written, the old output stays.
TEST_F(ChairCalibrationWriter, UnreadableProfileKeepsTheSavedCalibration) {
  const std::string error =
      errorOf([&] { saveChairCalibrationAs(path("no_such_chair.yaml"), output_, learned(1.07), {}); });
  EXPECT_NE(error.find("no_such_chair.yaml"), std::string::npos) << "'" << error << "'";
  EXPECT_TRUE(holdsBytes(output_, saved_));
  EXPECT_EQ(namesIn(dir_), (std::set<std::string>{"chair.yaml", "learned.yaml"}));
}

TEST_F(ChairCalibrationWriter, UnwritableOutputIsRefusedWithTheReason) {
  writeBytes(path("plain_file"), "x");
  const std::string not_dir =
      errorOf([&] { saveChairCalibrationAs(chair_, path("plain_file/learned.yaml"), learned(1.07), {}); });
  EXPECT_NE(not_dir.find("Not a directory"), std::string::npos) << "'" << not_dir << "'";
  EXPECT_NE(not_dir.find("plain_file/learned.yaml"), std::string::npos) << not_dir;
  const std::string missing =
      errorOf([&] { saveChairCalibrationAs(chair_, path("missing/learned.yaml"), learned(1.07), {}); });
  EXPECT_NE(missing.find("No such file or directory"), std::string::npos) << "'" << missing << "'";
  EXPECT_EQ(namesIn(dir_), (std::set<std::string>{"chair.yaml", "learned.yaml", "plain_file"}));
  EXPECT_TRUE(holdsBytes(chair_, kPaperLike));
}

// In place (no calibration_output): the profile itself is rewritten; a full disk keeps it.
TEST_F(ChairCalibrationWriter, FullDiskKeepsTheProfileInPlace) {
  std::string error;
  {
    FileSizeLimit full(64);
    ASSERT_TRUE(full.ok());
    error = errorOf([&] { saveChairCalibrationAs(output_, "", learned(1.07), {{"source", "second"}}); });
  }
  EXPECT_NE(error.find("File too large"), std::string::npos) << "'" << error << "'";
  EXPECT_TRUE(holdsBytes(output_, saved_));
  EXPECT_EQ(namesIn(dir_), (std::set<std::string>{"chair.yaml", "learned.yaml"}));
}

TEST_F(ChairCalibrationWriter, SavesIntoANewOutputAndKeepsTheProfile) {
  const std::string fresh = path("fresh.yaml");
  saveChairCalibrationAs(chair_, fresh, learned(1.07), {{"source", "second"}});
  const std::string text = readBytes(fresh);
  EXPECT_EQ(text.rfind(kPaperLike, 0), 0u) << text;
  EXPECT_NE(text.find("wheelbase_scale: 1.07"), std::string::npos) << text;
  EXPECT_TRUE(loadChairProfile(fresh).has_calibration);
  EXPECT_TRUE(holdsBytes(chair_, kPaperLike));
  EXPECT_EQ(namesIn(dir_), (std::set<std::string>{"chair.yaml", "fresh.yaml", "learned.yaml"}));
}

}  // namespace
}  // namespace wheelchair_nav

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
