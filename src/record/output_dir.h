// An output directory that appears only when complete: files are written into a staging
// directory beside it and moved into place by Commit(); without Commit() nothing is left behind.
#pragma once

#include <string>

namespace mmbench {

class OutputDir {
 public:
  explicit OutputDir(std::string path);
  ~OutputDir();  // removes the staging directory if Commit() was not reached
  OutputDir(const OutputDir&) = delete;
  OutputDir& operator=(const OutputDir&) = delete;

  // Path of `name` (which may hold folders, created here) inside the staging directory.
  std::string File(const std::string& name) const;
  // Moves every staged entry into the final directory (created if needed), replacing same names.
  void Commit();

 private:
  std::string final_;
  std::string staging_;
  bool committed_ = false;
};

}  // namespace mmbench
