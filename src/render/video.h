// The video of a run's frames, made by ffmpeg when it is installed (it is optional at run time).
#pragma once

#include <string>

namespace mmbench {

// Whether `program` is an executable file in one of the directories of $PATH.
bool OnPath(const std::string& program);

// Encodes the PNG frames `frame_pattern` (printf style, numbered from 0) at `fps` into the MP4
// file `mp4` with ffmpeg (yuv420p, the size padded to even numbers as H.264 needs). Throws
// std::runtime_error when ffmpeg cannot be started or fails.
void EncodeVideo(const std::string& frame_pattern, double fps, const std::string& mp4);

}  // namespace mmbench
