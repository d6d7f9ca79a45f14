// TileFrames: the frames of several runs side by side, frame by frame, on PNGs of known colours.
#include "render/frame_grid.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "render/frame_capture.h"
#include "render/png_reader.h"
#include "render/png_writer.h"
#include "support/cli.h"

namespace {

namespace fs = std::filesystem;
using mmbench::Image;

std::string Frame(const fs::path& dir, int k) {
  char name[32];
  std::snprintf(name, sizeof(name), mmbench::kFramePattern, k);
  return (dir / name).string();
}

// `frames` frames of `width` x `height` into `dir`, frame k all of grey level `level` + k
void WriteFrames(const fs::path& dir, int frames, int width, int height, int level) {
  fs::create_directories(dir);
  for (int k = 0; k < frames; ++k) {
    Image image;
    image.Resize(width, height);
    std::fill(image.rgb.begin(), image.rgb.end(), static_cast<std::uint8_t>(level + k));
    mmbench::WritePng(Frame(dir, k), image);
  }
}

// the red value of pixel (x, y) of `image`, y counted from the top
int At(const Image& image, int x, int y) {
  return image.rgb[3 * ((image.height - 1 - y) * image.width + x)];
}

TEST(FrameGridTest, ColumnsAreTheSquareRootRoundedUp) {
  const std::vector<int> expected = {1, 1, 2, 2, 2, 3, 3, 3, 3, 3};  // 0 to 9 tiles
  for (int tiles = 0; tiles < static_cast<int>(expected.size()); ++tiles) {
    EXPECT_EQ(mmbench::GridColumns(tiles), expected[tiles]) << tiles;
  }
}

TEST(FrameGridTest, TilesFrameKOfEveryRunHoldingTheLastOfAShorterOne) {
  const mmbench::testing::TempDir temp("grid");
  const fs::path& dir = temp.path();
  // runs a (3 frames), b (1 frame: it ended early), c (none), 4x2 pixels each
  WriteFrames(dir / "a", 3, 4, 2, 10);
  WriteFrames(dir / "b", 1, 4, 2, 100);
  const std::vector<std::string> runs = {(dir / "a").string(), (dir / "b").string(),
                                         (dir / "c").string()};
  ASSERT_EQ(mmbench::TileFrames(runs, (dir / "grid").string(), 2), 3);
  EXPECT_FALSE(fs::exists(Frame(dir / "grid", 3)));
  for (int k = 0; k < 3; ++k) {
    Image grid;
    mmbench::ReadPng(Frame(dir / "grid", k), grid);
    ASSERT_EQ(grid.width, 8);  // 2x2 tiles
    ASSERT_EQ(grid.height, 4);
    EXPECT_EQ(At(grid, 0, 0), 10 + k) << k;  // a, top left, at frame k
    EXPECT_EQ(At(grid, 7, 1), 100) << k;     // b, top right, its last frame held
    EXPECT_EQ(At(grid, 0, 2), 0) << k;       // c, bottom left, black
    EXPECT_EQ(At(grid, 7, 3), 0) << k;       // no fourth run
  }
}

TEST(FrameGridTest, FramesOfAnotherSizeAreRefused) {
  const mmbench::testing::TempDir temp("grid_sizes");
  const fs::path& dir = temp.path();
  WriteFrames(dir / "a", 1, 4, 2, 10);
  WriteFrames(dir / "b", 1, 6, 2, 10);
  try {
    mmbench::TileFrames({(dir / "a").string(), (dir / "b").string()}, (dir / "grid").string(), 1);
    FAIL() << "tiled frames of two sizes";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("6x2, not 4x2"), std::string::npos) << e.what();
  }
}

}  // namespace
