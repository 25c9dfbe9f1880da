#include "wheelchair_nav/localization/offline_steps_csv.hpp"

#include <sstream>

#include "wheelchair_nav/common/atomic_file.hpp"

namespace wheelchair_nav {

void writeOfflineStepsCsv(const std::string& path, const OfflineOdometryResult& r) {
  std::ostringstream out;
  out << "t0,t1,registered,icp_used,learned,constrained_directions,fraction_x,fraction_yaw,encoder_x,encoder_yaw,"
         "icp_x,icp_yaw,fused_x,fused_yaw,truth_x,truth_yaw,wheelbase_scale_in_use,mahalanobis2,noise_scale,x_alone_sigma,yaw_alone_sigma\n";
  out.precision(9);
  for (const OfflineStepTrace& s : r.steps) {
    out << s.t0 << ',' << s.t1 << ',' << s.registered << ',' << s.icp_used << ',' << s.learned << ','
        << s.constrained_directions << ',' << s.constrained_fraction[kIncX] << ',' << s.constrained_fraction[kIncYaw]
        << ',' << s.encoder[kIncX] << ',' << s.encoder[kIncYaw] << ',' << s.icp[kIncX] << ',' << s.icp[kIncYaw] << ','
        << s.fused[kIncX] << ',' << s.fused[kIncYaw] << ',';
    if (s.truth) out << (*s.truth)[kIncX] << ',' << (*s.truth)[kIncYaw];
    else out << ',';
    out << ',' << s.wheelbase_scale_in_use << ',' << s.mahalanobis2 << ',' << s.noise_scale << ',' << s.axis_alone_sigma[kIncX]
        << ',' << s.axis_alone_sigma[kIncYaw] << '\n';
  }
  writeFileAtomically(path, out.str());  // FileSaveError saying why
}

}  // namespace wheelchair_nav
