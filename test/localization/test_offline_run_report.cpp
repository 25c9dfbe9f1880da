#include <gtest/gtest.h>

#include <string>

#include "wheelchair_nav/localization/fusion/ekf_config_reader.hpp"
#include "wheelchair_nav/localization/offline_run_report.hpp"

namespace wheelchair_nav {
namespace {

// What the JSON says must be what config/ekf_correction.yaml would write for the same filter:
// record_replay_complete compares the two.
TEST(OfflineRunReport, TheFilterIsNamedAsTheParameterFileSpellsIt) {
  const EkfCorrectionNodeConfig node;
  EXPECT_EQ(offlineFilterJson(node.ekf, node.encoder_model).str(),
            R"({"measurement_covariance": "registration", "encoder_covariance": "model", "self_calibrate": true})");
  EXPECT_EQ(offlineFilterSummary(node.ekf, node.encoder_model), "V registration, W model, learning on");

  IncrementEkfConfig ekf;
  ekf.measurement_covariance = MeasurementCovarianceSource::kCalibrated;
  EncoderModelConfig model;
  model.modelled_noise = false;
  model.self_calibrate = false;
  EXPECT_EQ(offlineFilterSummary(ekf, model), "V calibrated, W calibrated, learning off");
  // Each name reads back as the same choice.
  MeasurementCovarianceSource parsed = MeasurementCovarianceSource::kRegistration;
  ASSERT_TRUE(parseMeasurementCovarianceSource(measurementCovarianceSourceName(ekf.measurement_covariance), &parsed));
  EXPECT_EQ(parsed, MeasurementCovarianceSource::kCalibrated);
}

TEST(OfflineRunReport, FrozenFramesAreMentionedOnlyWhenThereAreSome) {
  OfflineOdometryResult r;
  EXPECT_EQ(frozenFramesNote(r), "");
  r.frozen_frames = 7;
  EXPECT_NE(frozenFramesNote(r).find("7 refused"), std::string::npos) << frozenFramesNote(r);
}

TEST(OfflineRunReport, ErrorsKeepTheirFigures) {
  TrajectoryErrors e;
  e.final_pos_err_m = e.rpe_rot_deg_per_m = 0.25;
  e.heading_err_deg = e.rpe_trans_per_m = 1.5;
  EXPECT_EQ(offlineErrorsJson(e).str(),
            R"({"final_pos_err_m": 0.25, "heading_err_deg": 1.5, "rpe_trans_per_m": 1.5, "rpe_rot_deg_per_m": 0.25})");
  EXPECT_NE(offlineErrorsLine("encoder", e).find("final 0.250 m"), std::string::npos) << offlineErrorsLine("encoder", e);
}

}  // namespace
}  // namespace wheelchair_nav

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
