#pragma once
// calibrate_from_bag --steps-csv: one row per increment of an offline run (what the
// registration constrained, what the filter and the learning made of it, the truth when the
// run has it), to see where a room starves ICP.
#include <string>

#include "wheelchair_nav/localization/offline_odometry.hpp"

namespace wheelchair_nav {

/// Header t0,t1,registered,icp_used,learned,constrained_directions,fraction_x,fraction_yaw,
/// encoder_x,encoder_yaw,icp_x,icp_yaw,fused_x,fused_yaw,truth_x,truth_yaw (empty without
/// truth),wheelbase_scale_in_use,mahalanobis2,noise_scale. Throws std::runtime_error when the
/// file cannot be written.
void writeOfflineStepsCsv(const std::string& path, const OfflineOdometryResult& result);

}  // namespace wheelchair_nav
