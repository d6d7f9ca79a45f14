#include "render/frame_grid.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <exception>
#include <filesystem>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "render/frame_capture.h"
#include "render/png_reader.h"
#include "render/png_writer.h"

namespace mmbench {
namespace {

namespace fs = std::filesystem;

std::string FramePath(const std::string& dir, int k) {
  char name[32];
  std::snprintf(name, sizeof(name), kFramePattern, k);
  return dir + "/" + name;
}

// frames 0, 1, ... that `dir` holds without a gap
int FrameCount(const std::string& dir) {
  int n = 0;
  while (fs::exists(FramePath(dir, n))) ++n;
  return n;
}

std::string Size(const Image& image) {
  return std::to_string(image.width) + "x" + std::to_string(image.height);
}

// `tile` into `grid` at `column`, `row` counted from the top (an Image's rows go bottom up)
void Paste(const Image& tile, int column, int row, int rows, Image& grid) {
  const size_t x0 = static_cast<size_t>(column) * tile.width;
  const size_t y0 = static_cast<size_t>(rows - 1 - row) * tile.height;
  const size_t line = 3 * static_cast<size_t>(tile.width);
  for (size_t y = 0; y < static_cast<size_t>(tile.height); ++y) {
    std::memcpy(&grid.rgb[3 * ((y0 + y) * grid.width + x0)], &tile.rgb[y * line], line);
  }
}

}  // namespace

int GridColumns(int tiles) {
  return std::max(1, static_cast<int>(std::ceil(std::sqrt(static_cast<double>(tiles)) - 1e-9)));
}

int TileFrames(const std::vector<std::string>& frame_dirs, const std::string& out_dir,
               int threads) {
  const int tiles = static_cast<int>(frame_dirs.size());
  const int columns = GridColumns(tiles), rows = (tiles + columns - 1) / columns;
  std::vector<int> counts;
  for (const std::string& dir : frame_dirs) counts.push_back(FrameCount(dir));
  const int frames = counts.empty() ? 0 : *std::max_element(counts.begin(), counts.end());
  if (frames == 0) return 0;

  // the tiles' size: the first frame's
  Image first;
  for (int i = 0; i < tiles && first.width == 0; ++i) {
    if (counts[i] > 0) ReadPng(FramePath(frame_dirs[i], 0), first);
  }
  fs::create_directories(out_dir);

  std::atomic<int> next{0};
  std::mutex failing;
  std::exception_ptr failure;
  const auto worker = [&] {
    try {
      Image grid;
      grid.Resize(columns * first.width, rows * first.height);  // black where no tile goes
      std::vector<Image> tile(tiles);
      std::vector<int> shown(tiles, -1);  // the frame each tile holds: a held one is read once
      for (int k = next++; k < frames; k = next++) {
        for (int i = 0; i < tiles; ++i) {
          if (counts[i] == 0) continue;
          const int frame = std::min(k, counts[i] - 1);
          if (frame == shown[i]) continue;
          const std::string path = FramePath(frame_dirs[i], frame);
          ReadPng(path, tile[i]);
          if (tile[i].width != first.width || tile[i].height != first.height) {
            throw std::runtime_error(path + ": " + Size(tile[i]) + ", not " + Size(first) +
                                     " as the grid's other frames");
          }
          Paste(tile[i], i % columns, i / columns, rows, grid);
          shown[i] = frame;
        }
        WritePng(FramePath(out_dir, k), grid);
      }
    } catch (...) {
      const std::lock_guard<std::mutex> lock(failing);
      if (!failure) failure = std::current_exception();
      next = frames;
    }
  };
  std::vector<std::thread> pool;
  for (int t = 0; t < std::clamp(threads, 1, frames); ++t) pool.emplace_back(worker);
  for (std::thread& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
  return frames;
}

}  // namespace mmbench
