#pragma once
// The depth-to-cloud converter's parameter names.
#include <string>

namespace wheelchair_nav {

struct DepthToCloudConfig {
  // Two: online, a late image is dropped rather than queued; a replay that must keep every
  // image (a test) raises it.
  int queue_size = 2;
};

/// `Params` as for readIcpConfig() (ParamReader or YamlParamReader).
template <typename Params>
DepthToCloudConfig readDepthToCloudConfig(const Params& p) {
  DepthToCloudConfig c;
  c.queue_size = p.intInRange("queue_size", c.queue_size, 1, 10000);
  return c;
}

}  // namespace wheelchair_nav
