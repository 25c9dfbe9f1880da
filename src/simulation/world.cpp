#include "wheelchair_nav/simulation/world.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <initializer_list>
#include <stdexcept>
#include <string>
#include <vector>

namespace wheelchair_nav {
namespace {

constexpr double kTableTopThickness = 0.04;
constexpr double kTableLegWidth = 0.05;

/// Where a value came from, for error messages: the source (file name) and the key path.
struct Where {
  const std::string& source;
  std::string key;

  Where child(const std::string& sub) const { return Where{source, key.empty() ? sub : key + "." + sub}; }
};

[[noreturn]] void fail(const Where& where, const YAML::Node& near, const std::string& what) {
  std::string line;
  // yaml-cpp marks are 0-based; undefined nodes have no mark (-1).
  if (near.IsDefined() && near.Mark().line >= 0) line = ":" + std::to_string(near.Mark().line + 1);
  throw std::runtime_error("world '" + where.source + "'" + line + ": key '" + where.key + "': " + what);
}

void checkKeys(const YAML::Node& map, const Where& where, std::initializer_list<const char*> allowed) {
  for (const auto& entry : map) {
    const std::string key = entry.first.as<std::string>();
    bool known = false;
    for (const char* a : allowed) known = known || key == a;
    if (!known) fail(where.child(key), entry.first, "unknown key");
  }
}

YAML::Node required(const YAML::Node& map, const char* key, const Where& where) {
  const YAML::Node node = map[key];
  if (!node.IsDefined() || node.IsNull()) fail(where.child(key), map, "missing");
  return node;
}

double toNumber(const YAML::Node& node, const Where& where) {
  if (!node.IsScalar()) fail(where, node, "expected a number");
  double value = 0.0;
  try {
    value = node.as<double>();
  } catch (const YAML::Exception&) {
    fail(where, node, "expected a number, got '" + node.Scalar() + "'");
  }
  if (!std::isfinite(value)) fail(where, node, "must be finite");
  return value;
}

double readNumber(const YAML::Node& map, const char* key, const Where& where) {
  return toNumber(required(map, key, where), where.child(key));
}

double readNumberOr(const YAML::Node& map, const char* key, const Where& where, double fallback) {
  const YAML::Node node = map[key];
  if (!node.IsDefined() || node.IsNull()) return fallback;
  return toNumber(node, where.child(key));
}

double readPositive(const YAML::Node& map, const char* key, const Where& where) {
  const double value = readNumber(map, key, where);
  if (value <= 0.0) fail(where.child(key), map[key], "must be > 0");
  return value;
}

std::vector<double> readNumbers(const YAML::Node& map, const char* key, const Where& where, size_t count) {
  const YAML::Node node = required(map, key, where);
  const Where at = where.child(key);
  if (!node.IsSequence() || node.size() != count)
    fail(at, node, "expected a list of " + std::to_string(count) + " numbers");
  std::vector<double> values;
  for (size_t i = 0; i < count; ++i) values.push_back(toNumber(node[i], at));
  return values;
}

std::vector<double> readPositives(const YAML::Node& map, const char* key, const Where& where, size_t count) {
  std::vector<double> values = readNumbers(map, key, where, count);
  for (double v : values)
    if (v <= 0.0) fail(where.child(key), map[key], "all entries must be > 0");
  return values;
}

void addBox(const YAML::Node& obj, const Where& where, World& world) {
  checkKeys(obj, where, {"type", "center", "size", "yaw"});
  const std::vector<double> c = readNumbers(obj, "center", where, 3);
  const std::vector<double> s = readPositives(obj, "size", where, 3);
  world.boxes.push_back(Box{{c[0], c[1], c[2]}, {s[0], s[1], s[2]}, readNumberOr(obj, "yaw", where, 0.0)});
}

void addCylinder(const YAML::Node& obj, const Where& where, World& world) {
  checkKeys(obj, where, {"type", "center", "z", "radius"});
  const std::vector<double> c = readNumbers(obj, "center", where, 2);
  const std::vector<double> z = readNumbers(obj, "z", where, 2);
  if (z[1] <= z[0]) fail(where.child("z"), obj["z"], "needs z_min < z_max");
  world.cylinders.push_back(Cylinder{{c[0], c[1]}, z[0], z[1], readPositive(obj, "radius", where)});
}

void addTable(const YAML::Node& obj, const Where& where, World& world) {
  checkKeys(obj, where, {"type", "center", "size", "height", "yaw"});
  const std::vector<double> c = readNumbers(obj, "center", where, 2);
  const std::vector<double> s = readPositives(obj, "size", where, 2);
  const double height = readPositive(obj, "height", where);
  const double yaw = readNumberOr(obj, "yaw", where, 0.0);
  if (s[0] < 2.0 * kTableLegWidth || s[1] < 2.0 * kTableLegWidth)
    fail(where.child("size"), obj["size"], "a table needs at least 0.1 m per side for its legs");
  if (height <= kTableTopThickness)
    fail(where.child("height"), obj["height"], "a table must be higher than its 0.04 m top");

  const double top_z = world.floor_z + height;
  world.boxes.push_back(Box{{c[0], c[1], top_z - 0.5 * kTableTopThickness}, {s[0], s[1], kTableTopThickness}, yaw});
  const double leg_height = height - kTableTopThickness;
  const double ox = 0.5 * (s[0] - kTableLegWidth);
  const double oy = 0.5 * (s[1] - kTableLegWidth);
  const double cs = std::cos(yaw), sn = std::sin(yaw);
  for (double sx : {-1.0, 1.0}) {
    for (double sy : {-1.0, 1.0}) {
      const double lx = sx * ox, ly = sy * oy;
      world.boxes.push_back(Box{{c[0] + cs * lx - sn * ly, c[1] + sn * lx + cs * ly, world.floor_z + 0.5 * leg_height},
                                {kTableLegWidth, kTableLegWidth, leg_height},
                                yaw});
    }
  }
}

void addWall(const YAML::Node& obj, const Where& where, World& world) {
  checkKeys(obj, where, {"type", "from", "to", "height", "thickness"});
  const std::vector<double> a = readNumbers(obj, "from", where, 2);
  const std::vector<double> b = readNumbers(obj, "to", where, 2);
  const double height = readPositive(obj, "height", where);
  const double thickness = readPositive(obj, "thickness", where);
  const double dx = b[0] - a[0], dy = b[1] - a[1];
  const double length = std::hypot(dx, dy);
  if (length <= 0.0) fail(where.child("to"), obj["to"], "a wall needs from != to");
  world.boxes.push_back(Box{{0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1]), world.floor_z + 0.5 * height},
                            {length + thickness, thickness, height},
                            std::atan2(dy, dx)});
}

void addObject(const YAML::Node& obj, const Where& where, World& world) {
  if (!obj.IsMap()) fail(where, obj, "expected a map with a 'type'");
  const YAML::Node type_node = required(obj, "type", where);
  const std::string type = type_node.IsScalar() ? type_node.Scalar() : std::string();
  if (type == "box") {
    addBox(obj, where, world);
  } else if (type == "cylinder") {
    addCylinder(obj, where, world);
  } else if (type == "table") {
    addTable(obj, where, world);
  } else if (type == "wall") {
    addWall(obj, where, world);
  } else {
    fail(where.child("type"), type_node, "unknown type '" + type + "' (known: box, cylinder, table, wall)");
  }
}

World parseRoot(const YAML::Node& root, const std::string& source) {
  const Where top{source, ""};
  if (!root.IsMap()) fail(Where{source, "<top level>"}, root, "expected a map");
  checkKeys(root, top, {"name", "floor_z", "has_floor", "ceiling_z", "start", "objects"});

  World world;
  world.name = "unnamed";
  if (root["name"].IsDefined() && !root["name"].IsNull()) {
    if (!root["name"].IsScalar()) fail(top.child("name"), root["name"], "expected a string");
    world.name = root["name"].Scalar();
  }
  world.floor_z = readNumberOr(root, "floor_z", top, 0.0);
  world.ceiling_z = readNumberOr(root, "ceiling_z", top, world.floor_z);
  if (root["has_floor"].IsDefined() && !root["has_floor"].IsNull()) {
    try {
      world.has_floor = root["has_floor"].as<bool>();
    } catch (const YAML::Exception&) {
      fail(top.child("has_floor"), root["has_floor"], "expected true or false");
    }
  }

  const YAML::Node start = root["start"];
  if (start.IsDefined() && !start.IsNull()) {
    const Where at = top.child("start");
    if (!start.IsMap()) fail(at, start, "expected {x: .., y: .., yaw: ..}");
    checkKeys(start, at, {"x", "y", "yaw"});
    world.start_pose = {readNumberOr(start, "x", at, 0.0), readNumberOr(start, "y", at, 0.0),
                        readNumberOr(start, "yaw", at, 0.0)};
  }

  const YAML::Node objects = root["objects"];
  if (objects.IsDefined() && !objects.IsNull()) {
    if (!objects.IsSequence()) fail(top.child("objects"), objects, "expected a list");
    for (size_t i = 0; i < objects.size(); ++i)
      addObject(objects[i], top.child("objects[" + std::to_string(i) + "]"), world);
  }
  return world;
}

}  // namespace

World loadWorldYaml(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw std::runtime_error("world '" + path + "': cannot open file");
  } catch (const YAML::Exception& e) {
    throw std::runtime_error("world '" + path + "': YAML syntax error: " + e.what());
  }
  return parseRoot(root, path);
}

World parseWorldYaml(const std::string& yaml_text) {
  const std::string source = "<string>";
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw std::runtime_error("world '" + source + "': YAML syntax error: " + e.what());
  }
  return parseRoot(root, source);
}

}  // namespace wheelchair_nav
