// What --map accepts (docs/tasks/hardmaze.md, "The map"): a P4 PBM read as
// the Netpbm format has it, 200 x 200 pixels, with the robot's start free;
// everything else is one line naming the problem, before any run starts.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>

#include "support/task_binary_test.hpp"
#include "tasks/hardmaze/maze_map_file.hpp"

namespace serene::hardmaze {
namespace {

namespace fs = std::filesystem;
using serene::testing::slurp;

std::string error_of(const std::string& bytes) {
  try {
    parse_pbm(bytes, "bad.pbm");
  } catch (const std::runtime_error& error) {
    return error.what();
  }
  return "accepted";
}

// The shipped maze's raster, 25 bytes a row.
std::string shipped_raster() {
  const std::string bytes = slurp(default_map_path());
  return bytes.substr(bytes.size() - 25 * 200);
}

TEST(Pbm, TheMagicMustBeFollowedByWhitespace) {
  EXPECT_NE(error_of("P4200 200\n" + std::string(5000, '\0')).find("P4 is not followed by whitespace"),
            std::string::npos);
  EXPECT_NE(error_of("P4").find("P4 is not followed by whitespace"), std::string::npos);
  EXPECT_EQ(error_of("P4#a comment\n8 1\n\x01"), "accepted");
}

// Netpbm counts CR as whitespace and ends the header with one whitespace
// character: a CR LF header leaves the LF as the raster's first byte.
TEST(Pbm, ACrLfHeaderIsNamedInsteadOfShiftingTheRaster) {
  EXPECT_NE(error_of("P4\r\n8 2\r\n\x01\x02").find("CR LF"), std::string::npos);
  const PbmImage image = parse_pbm("P4\r# comment ending in CR\r8\r2\r\x80\x01", "cr.pbm");
  EXPECT_TRUE(image.at(0, 0));
  EXPECT_FALSE(image.at(1, 0));
  EXPECT_TRUE(image.at(7, 1));
  EXPECT_FALSE(image.at(0, 1));
}

TEST(Pbm, RefusesBytesAfterTheRaster) {
  EXPECT_NE(error_of("P4\n8 1\n\x01\x02").find("1 byte after the raster"), std::string::npos);
  EXPECT_NE(error_of("P4\n8 1\n# late\n\x01").find("a comment between the height and the raster"),
            std::string::npos);
  EXPECT_NE(error_of("P4\n8 1#c\n\x01").find("whitespace"), std::string::npos);
}

TEST(Pbm, RefusesHugeAndTruncatedSizesWithoutAllocatingThem) {
  EXPECT_NE(error_of("P4\n2000000 1\n").find("width is too large"), std::string::npos);
  EXPECT_NE(error_of("P4\n1048576 1048576\n\x01").find("raster truncated"), std::string::npos);
  EXPECT_NE(error_of("P4\n200 200\n" + std::string(4999, '\0')).find("expected 5000 bytes, found 4999"),
            std::string::npos);
}

TEST(Pbm, ReadsOnlyARegularFile) {
  const fs::path dir = fs::temp_directory_path() / ("serene_pbm_" + std::to_string(getpid()));
  fs::create_directories(dir);
  const fs::path pipe = dir / "maze.pbm";
  ASSERT_EQ(mkfifo(pipe.c_str(), 0600), 0);
  try {
    read_pbm(pipe.string());  // would wait for a writer if it opened the FIFO
    ADD_FAILURE() << "read a FIFO";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("not a regular file"), std::string::npos) << error.what();
  }
  fs::remove_all(dir);
}

class HardmazeMaps : public serene::testing::TaskBinaryTest {
 protected:
  HardmazeMaps() : TaskBinaryTest(SERENE_HARDMAZE_BINARY, "serene_hardmaze") {}

  // A run with `raster` as the map is refused with `what`, before its folder exists.
  void expect_refused_map(const std::string& name, const std::string& bytes, const std::string& what) {
    SCOPED_TRACE(name);
    const fs::path map = write_file(name, bytes), out = dir_ / "run";
    expect_error("--map " + map.string() + " --budget 10 --out " + out.string(), what);
    EXPECT_FALSE(fs::exists(out));
  }
};

TEST_F(HardmazeMaps, TheShippedMazeWithItsHeaderRewrittenRuns) {
  const fs::path map = write_file("maze.pbm", "P4 # the same maze\n200\t200\n" + shipped_raster());
  const auto result = run("--map " + map.string() + " --budget 20 --episode-steps 50 --out " + (dir_ / "run").string());
  EXPECT_EQ(result.exit_code, 0) << result.err;
}

TEST_F(HardmazeMaps, RefusesAMapTheSimulatorWouldRunWrongly) {
  const std::string header = "P4\n200 200\n";
  expect_refused_map("all_wall.pbm", header + std::string(5000, '\xFF'), "every pixel is a wall");
  std::string walled_start = shipped_raster();
  walled_start[150 * 25 + 20 / 8] = '\xFF';  // pixels 16..23 of row 150: the start pixel is (20, 150)
  expect_refused_map("walled_start.pbm", header + walled_start, "the robot's start (60, 450, radius 10) touches a wall");
  expect_refused_map("small.pbm", "P4\n8 8\n" + std::string(8, '\0'), "must be 200 x 200 pixels");
  expect_refused_map("wide.pbm", "P4\n400 200\n" + std::string(50 * 200, '\0'), "got 400 x 200");
  expect_refused_map("crlf.pbm", "P4\r\n200 200\r\n" + shipped_raster(), "CR LF");
  expect_refused_map("glued.pbm", "P4200 200\n" + shipped_raster(), "not followed by whitespace");
  expect_refused_map("truncated.pbm", header + shipped_raster().substr(0, 4000), "raster truncated");
  expect_refused_map("comment.pbm", header + "# late\n" + shipped_raster(), "a comment between");
}

// A resumed run reads its map again, by its path: one edited since the run
// started would finish it on another maze. The run records the map's content
// hash, and a resume refuses a map that no longer has it.
TEST_F(HardmazeMaps, AResumeRefusesAMapEditedSinceTheRunStarted) {
  const std::string header = "P4\n200 200\n";
  const fs::path map = write_file("maze.pbm", header + shipped_raster()), out = dir_ / "run";
  const std::string first = "--algo ns --budget 300 --checkpoint-every 200 --episode-steps 50 --map " + map.string();
  ASSERT_EQ(run(first + " --out " + out.string()).exit_code, 0);
  fs::remove(out / "summary.json");  // as if killed after its checkpoint
  std::string edited = shipped_raster();
  edited[100 * 25 + 12] = '\xFF';  // a wall of 8 pixels in the middle of the maze
  write_file("maze.pbm", header + edited);
  expect_error("--resume " + out.string(), "task_settings/map_hash");
  EXPECT_FALSE(fs::exists(out / "summary.json"));
  write_file("maze.pbm", header + shipped_raster());
  EXPECT_EQ(run("--resume " + out.string()).exit_code, 0);
}

}  // namespace
}  // namespace serene::hardmaze
