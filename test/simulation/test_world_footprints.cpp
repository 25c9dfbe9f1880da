// Footprint rasterisation (conservative: every footprint point in an occupied cell),
// clearance to footprints, and the seeded random clutter.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

#include "wheelchair_nav/mapping/grid2d.hpp"
#include "wheelchair_nav/simulation/random_clutter.hpp"
#include "wheelchair_nav/simulation/world_footprints.hpp"

using namespace wheelchair_nav;

TEST(WorldFootprints, EveryFootprintPointLiesInAnOccupiedCell) {
  ClutterConfig config;
  const World world = randomClutterWorld(config, 9);
  Grid2D grid(200, 200, 0.05, Eigen::Vector2d(0.0, 0.0), Grid2D::kFree);
  rasterizeFootprints(world, grid);
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> coordinate(0.0, 9.9999);
  int inside = 0;
  for (int i = 0; i < 200000; ++i) {
    const Eigen::Vector2d p(coordinate(rng), coordinate(rng));
    if (footprintClearance(world, p) > 0.0) continue;
    ++inside;
    EXPECT_EQ(grid.at(grid.cellOf(p)), Grid2D::kOccupied) << p.transpose();
  }
  EXPECT_GT(inside, 10000);
  // And no cell is marked that the footprints do not reach (its centre within half a diagonal).
  for (int i = 0; i < static_cast<int>(grid.size()); ++i)
    if (grid.cells[i] == Grid2D::kOccupied) EXPECT_LE(footprintClearance(world, grid.cellCenter(i)), 0.5 * std::sqrt(2.0) * 0.05 + 1e-9);
}

TEST(WorldFootprints, ClearanceOfBoxesAndCylinders) {
  World world;
  Box box;
  box.center = Eigen::Vector3d(0.0, 0.0, 0.5);
  box.size = Eigen::Vector3d(2.0, 1.0, 1.0);
  box.yaw = 0.5 * 3.14159265358979323846;  // long side along y
  world.boxes.push_back(box);
  Cylinder cylinder;
  cylinder.center = Eigen::Vector2d(5.0, 0.0);
  cylinder.radius = 0.5;
  world.cylinders.push_back(cylinder);
  EXPECT_NEAR(footprintClearance(world, Eigen::Vector2d(1.5, 0.0)), 1.0, 1e-9);
  EXPECT_NEAR(footprintClearance(world, Eigen::Vector2d(0.0, 2.0)), 1.0, 1e-9);
  EXPECT_NEAR(footprintClearance(world, Eigen::Vector2d(1.5, 2.0)), std::hypot(1.0, 1.0), 1e-9);
  EXPECT_EQ(footprintClearance(world, Eigen::Vector2d(0.2, 0.9)), 0.0);
  EXPECT_NEAR(footprintClearance(world, Eigen::Vector2d(3.5, 0.0)), 1.0, 1e-9);
  EXPECT_TRUE(std::isinf(footprintClearance(World{}, Eigen::Vector2d(0.0, 0.0))));
}

TEST(RandomClutter, SeededAndValidated) {
  ClutterConfig config;
  const World a = randomClutterWorld(config, 4), b = randomClutterWorld(config, 4), c = randomClutterWorld(config, 5);
  ASSERT_EQ(a.boxes.size(), 12u);
  ASSERT_EQ(a.cylinders.size(), 8u);
  EXPECT_EQ(a.boxes[3].center, b.boxes[3].center);
  EXPECT_EQ(a.cylinders[7].radius, b.cylinders[7].radius);
  EXPECT_NE(a.boxes[0].center, c.boxes[0].center);
  for (const Box& box : a.boxes) {
    EXPECT_GE(box.size.x(), config.box_side_min);
    EXPECT_LE(box.size.y(), config.box_side_max);
    EXPECT_GE(box.center.x(), 0.0);
    EXPECT_LE(box.center.y(), 10.0);
  }
  config.box_side_max = 0.1;
  try {
    randomClutterWorld(config, 1);
    ADD_FAILURE() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("box_side"), std::string::npos) << e.what();
  }
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
