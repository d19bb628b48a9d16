#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <memory>
#include <vector>

#include "engine/random.hpp"
#include "support/golden_csv.hpp"
#include "support/thread_identity.hpp"
#include "tasks/hardmaze/exact_divisor.hpp"
#include "tasks/hardmaze/hardmaze_evaluator.hpp"
#include "tasks/hardmaze/maze_batch.hpp"

namespace serene::hardmaze {
namespace {

using serene::testing::read_golden;

std::shared_ptr<const MazeMap> golden_map() {
  static const auto map = std::make_shared<const MazeMap>(read_pbm(default_map_path()), kWorldSize);
  return map;
}

TEST(HardmazeGolden, TrajectoriesAndSensorsStepByStep) {
  const auto golden = read_golden("hardmaze_golden.csv");
  const auto trajectory = read_golden("hardmaze_golden_traj.csv");
  const GenomeMatrix genomes = golden.genomes();
  const Controller controller(kNetwork);
  std::vector<double> scratch(controller.scratch_size());
  MazeBatch robots(*golden_map(), MazeScene(HardmazeTask{}), 4);
  double observation[kObservationSize], actions[2];
  std::vector<int> steps_done(4, 0);
  for (std::size_t row = 0; row < trajectory.rows.size(); ++row) {
    const std::size_t id = static_cast<std::size_t>(trajectory.number(row, "id"));
    const int step = static_cast<int>(trajectory.number(row, "step"));
    for (; steps_done[id] < step; ++steps_done[id]) {
      robots.observe(id, observation);
      controller.forward(genomes.row(id), observation, actions, scratch.data());
      robots.step(id, actions);
    }
    SCOPED_TRACE("id " + std::to_string(id) + " step " + std::to_string(step));
    const Pose pose = robots.pose(id);
    robots.observe(id, observation);
    ASSERT_EQ(pose.x, static_cast<float>(trajectory.number(row, "x")));
    ASSERT_EQ(pose.y, static_cast<float>(trajectory.number(row, "y")));
    ASSERT_EQ(pose.theta, static_cast<float>(trajectory.number(row, "theta")));
    for (int k = 0; k < kLasers; ++k)
      ASSERT_EQ(observation[k], static_cast<float>(trajectory.number(row, "laser" + std::to_string(k))));
    ASSERT_EQ(observation[3], trajectory.number(row, "bump_l"));
    ASSERT_EQ(observation[4], trajectory.number(row, "bump_r"));
  }
}


TEST(HardmazeGolden, FinalPosesAndRewardsOfAll32Genomes) {
  // Exact equality: tests/data/README.md, "HardMaze", shows that a 1-ulp change of one wheel
  // moves 325 of 400 final poses (by up to 131 units). Matching libfastsim's
  // float semantics leaves no room for a tolerance.
  const auto golden = read_golden("hardmaze_golden.csv");
  HardmazeEvaluator evaluator(golden_map(), HardmazeTask{}, HardmazeSettings{});
  Evaluations out;
  evaluator.evaluate(golden.genomes(), out);
  ASSERT_EQ(out.size(), golden.rows.size());
  for (std::size_t r = 0; r < out.size(); ++r) {
    SCOPED_TRACE("genome id " + golden.text(r, "id"));
    const float x = static_cast<float>(golden.number(r, "x")), y = static_cast<float>(golden.number(r, "y"));
    EXPECT_EQ(out.final_state[3 * r], x);
    EXPECT_EQ(out.final_state[3 * r + 1], y);
    EXPECT_EQ(out.final_state[3 * r + 2], static_cast<float>(golden.number(r, "theta")));
    EXPECT_EQ(out.bd[2 * r], x / 600.0);
    EXPECT_EQ(out.bd[2 * r + 1], y / 600.0);
    EXPECT_EQ(out.area[r], golden.number(r, "area"));
    EXPECT_DOUBLE_EQ(out.reward[r], golden.number(r, "reward"));
  }
}

TEST(HardmazeEvaluator, OneAndTwoThreadsAreBitIdentical) {
  serene::testing::expect_same_outcomes_on_one_and_two_threads(
      serene::testing::normal_genomes(37, kNetwork.genome_size(), 4, 2.0), [](int threads) {
        HardmazeSettings settings;
        settings.episode_steps = 400;
        settings.threads = threads;
        return std::make_unique<HardmazeEvaluator>(golden_map(), HardmazeTask{}, settings);
      });
}

TEST(HardmazeEvaluator, StartsWithTheZeroMoveReading) {
  MazeBatch robots(*golden_map(), MazeScene(HardmazeTask{}), 1);
  double observation[kObservationSize];
  robots.observe(0, observation);
  EXPECT_EQ(std::vector<double>(observation, observation + kObservationSize),
            (std::vector<double>{100, 100, 100, 0, 0}));
  EXPECT_EQ(robots.pose(0).x, 60.0f);
  EXPECT_EQ(robots.pose(0).y, 450.0f);
  EXPECT_EQ(robots.pose(0).theta, 0.785398185f);
}

// --- kernels on their own -------------------------------------------------

TEST(ArcMove, StraightSpinAndArc) {
  const Pose facing_x{100, 100, 0};
  const Pose straight = arc_move(facing_x, 1, 1);
  EXPECT_FLOAT_EQ(straight.x, 101);
  EXPECT_FLOAT_EQ(straight.y, 100);
  EXPECT_EQ(straight.theta, 0);
  // Wheels in opposite directions turn on the spot by (dr - dl)/20.
  const Pose spin = arc_move(facing_x, -0.5f, 0.5f);
  EXPECT_FLOAT_EQ(spin.x, 100);
  EXPECT_FLOAT_EQ(spin.y, 100);
  EXPECT_FLOAT_EQ(spin.theta, 0.05f);
  // One wheel still: the centre turns by (dr - dl)/20 on a circle of radius
  // 10 about that wheel, here at (100, 110) (heading grows towards +y).
  const Pose pivot = arc_move(facing_x, 0, 1);
  const double a = 1.0 / 20;
  EXPECT_NEAR(pivot.x, 100 + 10 * std::sin(a), 1e-4);
  EXPECT_NEAR(pivot.y, 110 - 10 * std::cos(a), 1e-4);
  EXPECT_FLOAT_EQ(pivot.theta, 0.05f);
}

TEST(ArcMove, HeadingStaysInMinusPiToPi) {
  const Pose near_pi{100, 100, 3.13f};
  const Pose turned = arc_move(near_pi, -0.5f, 0.5f);
  EXPECT_LT(turned.theta, 0);
  EXPECT_NEAR(turned.theta, 3.13 + 0.05 - 2 * M_PI, 1e-6);
  // The loop compares with the double pi: float(pi) is above it and wraps.
  EXPECT_LT(normalize_angle(static_cast<float>(M_PI)), 0);
  EXPECT_FLOAT_EQ(normalize_angle(3.5f), static_cast<float>(3.5 - 2 * M_PI));
  EXPECT_EQ(normalize_angle(-1.0f), -1.0f);
}

// A 64 x 64 map over a 192-unit world (3 units a pixel, like HardMaze).
MazeMap drawn_map(const std::vector<std::pair<int, int>>& walls) {
  PbmImage image;
  image.width = image.height = 64;
  image.pixels.assign(64 * 64, 0);
  for (auto [x, y] : walls) image.pixels[y * 64 + x] = 1;
  return MazeMap(image, 192.0f);
}

TEST(Collision, DiscOfThreePixelsAndBumperSides) {
  // Robot at pixel (30, 30), facing +x. y points down: +y is its right.
  const float x = 90, y = 90;
  EXPECT_FALSE(check_collision(drawn_map({}), x, y, 0).collided);
  EXPECT_FALSE(check_collision(drawn_map({{34, 30}}), x, y, 0).collided);  // 4 pixels away
  EXPECT_FALSE(check_collision(drawn_map({{33, 31}}), x, y, 0).collided);  // 9 + 1 > 9
  const Contact right = check_collision(drawn_map({{32, 31}}), x, y, 0);
  EXPECT_TRUE(right.collided);
  EXPECT_TRUE(right.right_bumper);
  EXPECT_FALSE(right.left_bumper);
  const Contact left = check_collision(drawn_map({{32, 29}}), x, y, 0);
  EXPECT_TRUE(left.left_bumper);
  EXPECT_FALSE(left.right_bumper);
  const Contact behind = check_collision(drawn_map({{27, 30}}), x, y, 0);
  EXPECT_TRUE(behind.collided);
  EXPECT_FALSE(behind.left_bumper || behind.right_bumper);
  // Straight ahead (bearing 0) presses neither bumper; facing -y turns the
  // pixel that was on the left to the robot's right side.
  const Contact ahead = check_collision(drawn_map({{33, 30}}), x, y, 0);
  EXPECT_TRUE(ahead.collided);
  EXPECT_FALSE(ahead.left_bumper || ahead.right_bumper);
  const Contact turned = check_collision(drawn_map({{32, 29}}), x, y, static_cast<float>(-M_PI / 2));
  EXPECT_TRUE(turned.right_bumper);
  EXPECT_FALSE(turned.left_bumper);
}

TEST(Collision, ThePixelDiscAlwaysFitsLibfastsimsScanBox) {
  // libfastsim only looks for wall pixels in [round((x-14)/3), round((x+14)/3));
  // the kernel tests the disc alone, which is exact only if the box holds it.
  const MazeMap map = drawn_map({});
  for (float x = 0; x < 600; x += 0.0137f) {
    for (float v : {x, std::nextafter(x, 0.0f), std::nextafter(x, 600.0f)}) {
      const int pixel = map.to_pixel(v);
      const float box = v - kRobotRadius - 4;
      ASSERT_LE(map.to_pixel(box), pixel - 3) << v;
      ASSERT_GE(map.to_pixel(box + 28) - 1, pixel + 3) << v;
    }
  }
}

TEST(Collision, MoveRevertsThePositionButKeepsTheNewHeading) {
  const MazeMap map = drawn_map({{33, 30}});
  Pose pose{90, 90, 0};
  const Contact contact = move_robot(map, pose, 0.5f, 1.0f);
  EXPECT_TRUE(contact.collided);
  EXPECT_EQ(pose.x, 90);
  EXPECT_EQ(pose.y, 90);
  EXPECT_FLOAT_EQ(pose.theta, 0.025f);
}

TEST(Laser, DistanceToTheFirstWallPixel) {
  // A wall column at pixel x = 40; robot at pixel (30, 30).
  std::vector<std::pair<int, int>> column;
  for (int y = 0; y < 64; ++y) column.push_back({40, y});
  const MazeMap map = drawn_map(column);
  const float x = 90.5f, y = 90;
  EXPECT_FLOAT_EQ(laser_distance(map, x, y, 0, 0), 40 / map.pixels_per_unit() - x);
  // At +45 degrees (down-right, y down) the diagonal walk meets the column
  // through the side pixel (40, 39) of the step onto (40, 40).
  const float wall = 40 / map.pixels_per_unit();
  const float dx = x - wall, dy = y - wall;
  EXPECT_FLOAT_EQ(laser_distance(map, x, y, 0, kLaserAngles[0]), std::sqrt(dx * dx + dy * dy));
  // Along the column nothing is hit within 100 units (33 pixels).
  EXPECT_EQ(laser_distance(map, x, y, static_cast<float>(M_PI / 2), 0), -1.0f);
}

TEST(Laser, SupercoverCatchesADiagonalGap) {
  // Walls at (1, 0) and (0, 1) only: a plain Bresenham diagonal from (0, 0)
  // slips between them, libfastsim's walk tests both side pixels.
  const MazeMap map = drawn_map({{11, 10}, {10, 11}});
  int hx = 0, hy = 0;
  ASSERT_TRUE(first_wall_on_line(map, 10, 10, 15, 15, hx, hy));
  EXPECT_EQ(hx, 11);  // reported at the main pixel of that step
  EXPECT_EQ(hy, 11);
  EXPECT_FALSE(first_wall_on_line(drawn_map({}), 10, 10, 15, 15, hx, hy));
  // Off-diagonal: only the side pixel the line crosses is tested.
  const MazeMap side = drawn_map({{11, 10}});
  EXPECT_TRUE(first_wall_on_line(side, 10, 10, 14, 12, hx, hy));
  EXPECT_FALSE(first_wall_on_line(drawn_map({{10, 11}}), 10, 10, 14, 12, hx, hy));
}

TEST(Laser, AWallAtTheStartPixelCountsFromTheFirstStep) {
  const MazeMap map = drawn_map({{10, 10}});
  int hx = 0, hy = 0;
  EXPECT_FALSE(first_wall_on_line(map, 10, 10, 10, 10, hx, hy));  // no step: no hit
  ASSERT_TRUE(first_wall_on_line(map, 10, 10, 20, 10, hx, hy));
  EXPECT_EQ(hx, 11);
  EXPECT_EQ(hy, 10);
}

// --- the map ---------------------------------------------------------------

TEST(Pbm, ParsesHeaderCommentsAndBits) {
  const std::string bytes = std::string("P4\n# a comment\n16 2\n") + '\xA0' + '\x01' + '\xFF' + '\x00';
  const PbmImage image = parse_pbm(bytes, "test");
  ASSERT_EQ(image.width, 16);
  ASSERT_EQ(image.height, 2);
  EXPECT_TRUE(image.at(0, 0));
  EXPECT_FALSE(image.at(1, 0));
  EXPECT_TRUE(image.at(2, 0));
  EXPECT_TRUE(image.at(15, 0));
  EXPECT_FALSE(image.at(14, 0));
  for (int x = 0; x < 8; ++x) EXPECT_TRUE(image.at(x, 1));
  for (int x = 8; x < 16; ++x) EXPECT_FALSE(image.at(x, 1));
}

TEST(Pbm, RejectsMalformedFiles) {
  auto error_of = [](const std::string& bytes) {
    try {
      parse_pbm(bytes, "bad.pbm");
    } catch (const std::runtime_error& error) {
      return std::string(error.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(error_of("P1\n8 1\n0").find("P4"), std::string::npos);
  EXPECT_NE(error_of("P4\n8\n").find("height"), std::string::npos);
  EXPECT_NE(error_of("P4\n0 1\n\x01").find("positive"), std::string::npos);
  EXPECT_NE(error_of("P4\n16 2\n\x01\x02\x03").find("truncated"), std::string::npos);
  EXPECT_NE(error_of("P4\n8 1").find("whitespace"), std::string::npos);
  EXPECT_EQ(error_of("P4\n8 1\n\x01").rfind("accepted", 0), 0u);
  EXPECT_THROW(read_pbm("/nonexistent/maze.pbm"), std::runtime_error);
}

TEST(MazeMap, LibfastsimsGridOfTheShippedMaze) {
  const MazeMap& map = *golden_map();
  EXPECT_EQ(map.pixels(), 200);
  EXPECT_EQ(map.pixels_per_unit(), 0.333333343f);
  EXPECT_EQ(map.to_pixel(-84.0f), -28);  // signed, as libfastsim on x86-64
  EXPECT_EQ(map.to_pixel(450.0f), 150);
  EXPECT_TRUE(map.wall(-1, 50));    // outside the image
  EXPECT_TRUE(map.wall(0, 0));      // the border
  EXPECT_FALSE(map.wall(20, 150));  // the start compartment, at (60, 450)
  // libfastsim's reader leaves the raster's last 8 pixels free.
  EXPECT_FALSE(map.wall(199, 199));
  EXPECT_FALSE(map.wall(192, 199));
  EXPECT_TRUE(map.wall(191, 199));
  PbmImage not_square;
  not_square.width = 16;
  not_square.height = 8;
  not_square.pixels.assign(128, 0);
  EXPECT_THROW(MazeMap(not_square, 600), std::runtime_error);
}

TEST(MazeMap, ToWorldIsLibfastsimsPixelToRealOverTheWholeGrid) {
  const MazeMap& map = *golden_map();
  for (int i = -MazeMap::kMargin; i < map.pixels() + MazeMap::kMargin; ++i)
    ASSERT_EQ(map.to_world(i), static_cast<float>(static_cast<unsigned>(i)) / map.pixels_per_unit()) << i;
  EXPECT_GT(map.to_world(-1), 1e9f);  // negative pixels wrap, as libfastsim's (unsigned) cast does
}

}  // namespace
}  // namespace serene::hardmaze

namespace serene::hardmaze {
namespace {

TEST(Laser, SkippingFreeSpaceFindsWhatTheStepwiseWalkFinds) {
  // Random rays of every length up to the laser's reach, from every kind of
  // place in the shipped maze (walls, corridors, near the border).
  const MazeMap& map = *golden_map();
  Random random(12);
  int hits = 0;
  for (int ray = 0; ray < 200000; ++ray) {
    const int x1 = static_cast<int>(random.below(200)), y1 = static_cast<int>(random.below(200));
    const int x2 = x1 + static_cast<int>(random.below(71)) - 35, y2 = y1 + static_cast<int>(random.below(71)) - 35;
    int fx = -7, fy = -7, sx = -7, sy = -7;
    const bool fast = first_wall_on_line(map, x1, y1, x2, y2, fx, fy);
    const bool stepwise = first_wall_on_line_stepwise(map, x1, y1, x2, y2, sx, sy);
    ASSERT_EQ(fast, stepwise) << x1 << "," << y1 << " -> " << x2 << "," << y2;
    ASSERT_EQ(fx, sx);
    ASSERT_EQ(fy, sy);
    hits += fast;
  }
  EXPECT_GT(hits, 50000);   // both outcomes are well represented
  EXPECT_LT(hits, 190000);
}

TEST(MazeMap, ClearanceIsTheChebyshevDistanceToTheNearestWall) {
  const MazeMap& map = *golden_map();
  Random random(13);
  for (int probe = 0; probe < 300; ++probe) {
    const int x = static_cast<int>(random.below(200)), y = static_cast<int>(random.below(200));
    int nearest = 1 << 20;
    for (int j = -MazeMap::kMargin; j < 200 + MazeMap::kMargin; ++j)
      for (int i = -MazeMap::kMargin; i < 200 + MazeMap::kMargin; ++i)
        if (map.wall(i, j)) nearest = std::min(nearest, std::max(std::abs(i - x), std::abs(j - y)));
    ASSERT_EQ(map.clearance_at(map.cell(x, y)), std::min(nearest, 255)) << x << "," << y;
  }
}

TEST(MazeMap, RoundHalfAwayIsRoundf) {
  Random random(14);
  for (int n = 0; n < 1000000; ++n) {
    const float v = static_cast<float>((random.uniform() - 0.5) * 2000);
    ASSERT_EQ(round_half_away(v), static_cast<int>(std::roundf(v))) << v;
  }
  for (float v : {0.5f, -0.5f, 1.5f, -2.5f, 0.49999997f, -0.49999997f, 8388607.5f, 8388608.0f, 0.0f, -0.0f})
    EXPECT_EQ(round_half_away(v), static_cast<int>(std::roundf(v))) << v;
}

}  // namespace
}  // namespace serene::hardmaze

namespace serene::hardmaze {
namespace {

TEST(ExactDivisor, MatchesDivisionOnEveryNumeratorTheLaserWalkMakes) {
  // The walk divides major - 1 + 2 steps minor by 2 major, steps and minor in [0, major].
  for (std::uint32_t major = 1; major <= 160; ++major) {
    const ExactDivisor divisor(2 * major);
    for (std::uint32_t minor = 0; minor <= major; ++minor)
      for (std::uint32_t steps = 0; steps <= major; ++steps) {
        const std::uint32_t n = major - 1 + 2 * steps * minor;
        ASSERT_EQ(divisor.divide(n), n / (2 * major)) << n << " / " << 2 * major;
      }
  }
}

TEST(ExactDivisor, ExactUpToItsBoundAtTheQuotientsEdges) {
  // Just below and at each multiple of the divisor, where a reciprocal that
  // rounds the wrong way would be one off, up to n d < 2^32.
  Random random(15);
  for (int trial = 0; trial < 2000; ++trial) {
    const std::uint32_t d = 1 + static_cast<std::uint32_t>(random.below(5000));
    const ExactDivisor divisor(d);
    const std::uint64_t limit = ((std::uint64_t{1} << 32) - 1) / d;  // n * d < 2^32
    for (int probe = 0; probe < 200; ++probe) {
      const std::uint64_t q = random.below(limit / d + 1);
      for (std::uint64_t n : {q * d, q * d + d - 1, q * d - (q > 0)})
        if (n <= limit) {
          ASSERT_EQ(divisor.divide(static_cast<std::uint32_t>(n)), n / d) << n << " / " << d;
        }
    }
    ASSERT_EQ(divisor.divide(static_cast<std::uint32_t>(limit)), limit / d) << limit << " / " << d;
  }
}

}  // namespace
}  // namespace serene::hardmaze
