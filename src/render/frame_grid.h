// The frames of several runs side by side: frame k of the grid holds frame k of every run, so
// that the runs are seen at the same instants (they share one FrameSchedule).
#pragma once

#include <string>
#include <vector>

namespace mmbench {

// Rows and columns of a grid of `tiles`: as many columns as the square root rounded up, so 4
// tiles make 2x2, 2 make 2x1, 5 or 6 make 3x2.
int GridColumns(int tiles);

// Writes `out_dir`/frame_00000.png ... (created), each the frames of the same number in the
// folders `frame_dirs` (kFramePattern from 0), tiled left to right and top down in rows of
// GridColumns; as many frames as the longest run has, a run that ended early holding its last
// frame (black while it has none), a blank tile after the last where the grid is not full.
// Every frame must have the size of the first one. `threads` draw frames at once. Returns the
// number of frames written; throws std::runtime_error when a frame cannot be read or written or
// has another size.
int TileFrames(const std::vector<std::string>& frame_dirs, const std::string& out_dir, int threads);

}  // namespace mmbench
