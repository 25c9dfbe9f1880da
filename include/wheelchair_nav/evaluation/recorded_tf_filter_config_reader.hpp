#pragma once
// The recorded tf filter's parameter names: the frames whose transforms a replay computes anew.
#include <string>

namespace wheelchair_nav {

struct RecordedTfFilterConfig {
  std::string map_frame = "map", odom_frame = "odom", base_frame = "base_link";
};

/// `Params` as for readIcpConfig() (ParamReader or YamlParamReader).
template <typename Params>
RecordedTfFilterConfig readRecordedTfFilterConfig(const Params& p) {
  RecordedTfFilterConfig c;
  p.uniqueFrames({{"map_frame", c.map_frame}, {"odom_frame", c.odom_frame}, {"base_frame", c.base_frame}});
  return c;
}

}  // namespace wheelchair_nav
