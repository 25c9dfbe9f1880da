#pragma once
// The evaluator's parameter names: the estimates, the truth, where the figures go.
#include <string>
#include <vector>

#include "wheelchair_nav/common/same_named_members.hpp"
#include "wheelchair_nav/common/param_checks.hpp"

namespace wheelchair_nav {

struct EvaluatorConfig {
  std::vector<NamedTopic> estimates;  // name, topic
  std::string ground_truth_topic = "ground_truth";
  std::string output_dir;   // empty: no files, only the messages
  std::string prefix = "run";
  std::string json_path;    // empty: <output_dir>/<prefix>.json
  double rpe_segment_m = 1.0;
  std::string metadata_json = "{}";  // copied into the JSON under "experiment"
  // Optional pipeline statistics (empty: not recorded): the clouds the ICP gets, its results,
  // and the EKF's verdicts.
  std::string cloud_topic;
  std::string icp_increment_topic;
  std::string fusion_topic;
  bool finish_on_shutdown = false;  // evaluate and write when unloaded, if ~finish was not called
};

/// `Params` as for readIcpConfig() (ParamReader or YamlParamReader).
template <typename Params>
EvaluatorConfig readEvaluatorConfig(const Params& p) {
  EvaluatorConfig c;
  c.estimates = p.namedTopics("estimates", {"encoder:odom"});
  c.ground_truth_topic = p.nonEmpty("ground_truth_topic", c.ground_truth_topic);
  c.prefix = p.nonEmpty("prefix", c.prefix);
  c.rpe_segment_m = p.positive("rpe_segment_m", c.rpe_segment_m);
  WHEELCHAIR_NAV_READ_SAME_NAMED(p, c, output_dir, json_path, metadata_json, cloud_topic, icp_increment_topic,
                                 fusion_topic, finish_on_shutdown);
  return c;
}

}  // namespace wheelchair_nav
