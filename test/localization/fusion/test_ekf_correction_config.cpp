// readEkfCorrectionNodeConfig (here through YamlParamReader): where W comes from, and the
// encoder noise model's keys, each bad value refused naming its parameter.
#include <gtest/gtest.h>

#include <fstream>

#include "validation_expectations.hpp"
#include "wheelchair_nav/common/yaml_param_reader.hpp"
#include "wheelchair_nav/localization/fusion/ekf_config_reader.hpp"

namespace wheelchair_nav {
namespace {

const std::string kChair = std::string(WHEELCHAIR_NAV_SOURCE_DIR) + "/config/chairs/opposite_bias.yaml";

EkfCorrectionNodeConfig readYaml(const std::string& yaml) {
  const std::string path = testing::TempDir() + "/ekf_correction_params.yaml";
  std::ofstream(path) << "chair_file: " << kChair << "\n" << yaml;
  return readEkfCorrectionNodeConfig(YamlParamReader(path));
}

TEST(EkfCorrectionConfig, NoFittedCovarianceUnlessOneIsAskedFor) {
  const EkfCorrectionNodeConfig defaults = readYaml("");
  EXPECT_TRUE(defaults.encoder_model.modelled_noise);
  EXPECT_EQ(defaults.ekf.measurement_covariance, MeasurementCovarianceSource::kRegistration);
  EXPECT_FALSE(readYaml("encoder_covariance: calibrated\n").encoder_model.modelled_noise);
  const EkfCorrectionNodeConfig c = readYaml("encoder_covariance: model\nencoder_noise_wheelbase_scale_sigma: 0.03\n");
  EXPECT_TRUE(c.encoder_model.modelled_noise);
  EXPECT_EQ(c.encoder_model.noise.wheelbase_scale_sigma, 0.03);
}

TEST(EkfCorrectionConfig, TheModelTakesTheChairsGeometryAndCounters) {
  const ChairProfile chair = loadChairProfile(kChair);
  const EncoderNoiseModelConfig& n = readYaml("encoder_covariance: model\n").encoder_model.noise;
  EXPECT_EQ(n.nominal_wheelbase_m, chair.wheelbase_m);
  EXPECT_EQ(n.wheel_radius_m, chair.wheel_radius_m);
  EXPECT_EQ(n.ticks_per_revolution, chair.ticks_per_revolution);
}

TEST(EkfCorrectionConfig, BadValuesAreRefusedNamingTheParameter) {
  auto read = [](const std::string& y) { readYaml(y); };
  test::expectReadRefusesNaming(read, "encoder_covariance: fitted\n", "encoder_covariance");
  for (const std::string key : {"wheelbase_scale_sigma", "radius_ratio_sigma", "distance_scale_sigma",
                                "turn_onset_sigma", "systematic_correlation", "floor_sigma", "wheel_noise_per_sqrt_m"})
    test::expectReadRefusesNaming(read, "encoder_covariance: model\nencoder_noise_" + key + ": -1\n",
                                  "encoder_noise_" + key);
}

}  // namespace
}  // namespace wheelchair_nav

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
