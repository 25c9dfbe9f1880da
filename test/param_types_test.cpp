// ParamReader's typed reads: a string where a number is expected, a double where an int or a
// bool is expected, a list where a scalar is expected is a ParameterError naming the parameter
// and both types; an int where a double is expected is that double. readConfigOrFail of a real
// nodelet config (the base controller's) fails naming a wrong-typed parameter.
#include <gtest/gtest.h>
#include <ros/ros.h>

#include <string>
#include <vector>

#include "throw_expectations.hpp"
#include "wheelchair_nav/control/base_controller_config_reader.hpp"
#include "wheelchair_nav/ros/common/package_directory.hpp"
#include "wheelchair_nav/ros/common/param_reader.hpp"

namespace wheelchair_nav {
namespace {

using test::throwsMentioning;

XmlRpc::XmlRpcValue list(std::initializer_list<XmlRpc::XmlRpcValue> items) {
  XmlRpc::XmlRpcValue v;
  v.setSize(static_cast<int>(items.size()));
  int i = 0;
  for (const auto& item : items) v[i++] = item;
  return v;
}

TEST(ParamTypes, WrongTypesFailNamingTheParameterAndBothTypes) {
  ros::NodeHandle pnh("~reader");
  pnh.setParam("rate", std::string("fast"));
  pnh.setParam("queue_size", 2.5);
  pnh.setParam("enabled", 1.0);
  pnh.setParam("frame", list({XmlRpc::XmlRpcValue("a"), XmlRpc::XmlRpcValue("b")}));
  pnh.setParam("rate_list", list({XmlRpc::XmlRpcValue(1.0)}));
  const ParamReader p(pnh);
  EXPECT_TRUE(throwsMentioning<ParameterError>([&] { p.get("rate", 5.0); }, {"reader/rate", "string", "double"}));
  EXPECT_TRUE(throwsMentioning<ParameterError>([&] { p.get("queue_size", 2); }, {"reader/queue_size", "double", "int"}));
  EXPECT_TRUE(throwsMentioning<ParameterError>([&] { p.get("enabled", true); }, {"reader/enabled", "double", "bool"}));
  EXPECT_TRUE(throwsMentioning<ParameterError>([&] { p.get<std::string>("frame", "odom"); }, {"reader/frame", "list", "string"}));
  EXPECT_TRUE(throwsMentioning<ParameterError>([&] { p.get("rate_list", 5.0); }, {"reader/rate_list", "list", "double"}));
  // The checked reads go through get: they fail the same way.
  EXPECT_TRUE(throwsMentioning<ParameterError>([&] { p.positive("rate", 5.0); }, {"reader/rate", "string"}));
}

TEST(ParamTypes, RightTypesAndMissingParametersRead) {
  ros::NodeHandle pnh("~good");
  pnh.setParam("rate", 20);  // an int where a double is expected: 20.0
  pnh.setParam("queue_size", 3);
  pnh.setParam("enabled", false);
  pnh.setParam("frame", std::string("map"));
  pnh.setParam("names", list({XmlRpc::XmlRpcValue("a:b"), XmlRpc::XmlRpcValue("c:d")}));
  pnh.setParam("mixed_names", list({XmlRpc::XmlRpcValue("a:b"), XmlRpc::XmlRpcValue(3)}));
  const ParamReader p(pnh);
  EXPECT_EQ(p.get("rate", 5.0), 20.0);
  EXPECT_EQ(p.get("queue_size", 1), 3);
  EXPECT_EQ(p.get("enabled", true), false);
  EXPECT_EQ(p.get<std::string>("frame", "odom"), "map");
  EXPECT_EQ(p.get("names", std::vector<std::string>{}), (std::vector<std::string>{"a:b", "c:d"}));
  EXPECT_TRUE(throwsMentioning<ParameterError>([&] { p.get("mixed_names", std::vector<std::string>{}); },
                                               {"good/mixed_names", "int", "string"}));
  EXPECT_EQ(p.get("absent", 7.5), 7.5);
  EXPECT_EQ(p.get<std::string>("absent", "x"), "x");
}

TEST(ParamTypes, ANodeletConfigWithAWrongTypedParameterIsAFatalError) {
  ros::NodeHandle pnh("~base_controller");
  pnh.setParam("control_rate", std::string("20 Hz"));
  const auto read = [](const ParamReader& p) { return readBaseControllerConfig(p, packageDirectory()); };
  EXPECT_TRUE(throwsMentioning<ParameterError>([&] { readConfigOrFail(pnh, "base_controller", read); },
                                               {"base_controller/control_rate", "string"}));
  pnh.setParam("control_rate", 20);
  pnh.setParam("rotate_tolerance", std::string("small"));
  EXPECT_TRUE(throwsMentioning<ParameterError>([&] { readConfigOrFail(pnh, "base_controller", read); },
                                               {"base_controller/rotate_tolerance", "string"}));
  pnh.deleteParam("rotate_tolerance");
  EXPECT_NO_THROW(readConfigOrFail(pnh, "base_controller", read));
}

}  // namespace
}  // namespace wheelchair_nav

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "param_types_test");
  ros::NodeHandle nh;  // the master, before any test
  return RUN_ALL_TESTS();
}
