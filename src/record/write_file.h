// Files that are whole or absent: written beside their path, every write and the close checked,
// then renamed into place. A full disk or any other failure throws, naming the file.
#pragma once

#include <fstream>
#include <string>

namespace mmbench {

// Writes `text` to `path` (its folders created) through a temporary file beside it; throws
// std::runtime_error naming `path` and the system's reason when any step fails, leaving `path`
// as it was.
void WriteFileAtomic(const std::string& path, const std::string& text);

// A file written in parts the same way: `path` appears whole at Commit, and stays as it was when
// the file is destroyed uncommitted or a step fails (a throw naming `path`).
class AtomicFile {
 public:
  explicit AtomicFile(const std::string& path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  void Write(const std::string& text);
  void Commit();

 private:
  std::string path_, tmp_;
  int fd_ = -1;
};

// A file of this process beside `path`, written in parts, then read back from its start; removed
// when destroyed (a killed process's leftover is one of IsTemporaryFile's). A failed write
// throws, naming `path`.
class ScratchFile {
 public:
  explicit ScratchFile(const std::string& path);
  ~ScratchFile();
  ScratchFile(const ScratchFile&) = delete;
  ScratchFile& operator=(const ScratchFile&) = delete;

  void Write(const std::string& text);
  // what was written, from its start: the writing is closed first, so that a failure the system
  // reports only then (a full disk) throws here
  std::istream& Read();

 private:
  std::string path_, tmp_, pending_;  // pending_: written at 64 KiB, and by Read
  int fd_ = -1;
  std::ifstream in_;
};

// Whether `name` (a file name, without folders) is one of WriteFileAtomic's temporary files,
// which a killed process may leave behind.
bool IsTemporaryFile(const std::string& name);

}  // namespace mmbench
