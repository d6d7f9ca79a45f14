// An output folder that appears only when complete. Its files are written into a staging folder
// beside it, .NAME.mmbench-partial, locked (flock) by the one process that writes it, and renamed
// into place by Commit(), which then writes NAME/.mmbench-output (the command and version): the
// mark of a folder that mmbench wrote. An existing NAME is refused unless the claim may replace
// it (--force, or a resumed sweep), and then only if it bears that mark; it is replaced whole.
#pragma once

#include <string>
#include <utility>

namespace mmbench {

struct OutputClaim {
  OutputClaim(std::string command, bool force, std::string identity = "",
              bool resume_existing = false)
      : command(std::move(command)),
        force(force),
        identity(std::move(identity)),
        resume_existing(resume_existing) {}

  std::string command;  // the mmbench command, written into the mark
  bool force = false;   // --force: an existing folder that mmbench wrote is replaced
  // Resumable when set: what the staging folder of an interrupted process must have been made
  // for to be kept (a hash of the resolved inputs); otherwise it is emptied. A failed process
  // leaves its staging folder for the next one.
  std::string identity;
  // The existing folder holds this same work: its files are carried over into the staging
  // folder (hard links), and Commit() replaces it.
  bool resume_existing = false;
};

class OutputDir {
 public:
  // Throws InputError (naming --out) when the folder is refused or another process writes it.
  OutputDir(std::string path, OutputClaim claim);
  ~OutputDir();  // removes the staging folder if Commit() was not reached and it is not resumable
  OutputDir(const OutputDir&) = delete;
  OutputDir& operator=(const OutputDir&) = delete;

  // The staging folder, and the path of `name` (which may hold folders, created here) in it.
  const std::string& staging() const { return staging_; }
  std::string File(const std::string& name) const;
  // Moves the staging folder into place, after its mark; an existing folder is replaced whole
  // (renamed aside, the new one renamed in, the old one deleted).
  void Commit();

 private:
  void CheckExisting() const;  // throws when the folder at the path may not be replaced
  void Lock();
  void Prepare();
  std::string PartialText() const;
  void Release();

  std::string path_;   // as given, for messages
  std::string final_;  // absolute
  std::string staging_;
  std::string aside_;  // where a replaced folder goes until it is deleted
  OutputClaim claim_;
  int lock_ = -1;  // the staging folder, open and flocked
  bool committed_ = false;
};

}  // namespace mmbench
