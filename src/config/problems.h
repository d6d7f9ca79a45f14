// Input problems (file, line, key, message), collected so that every fault is reported at once.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace mmbench {

// Where a value came from: a file and 1-based line/column, or a command-line override.
struct Location {
  std::string file;
  int line = 0;  // 0: unknown (the value was defaulted or came from the command line)
  int column = 0;
};

struct Problem {
  Location where;
  std::string key;  // dotted key path, e.g. "wall.stiffness"
  std::string message;
};

// An ordered list of problems; formatted one per line as "file:line:column: key: message".
class Problems {
 public:
  void Add(Location where, std::string key, std::string message);
  bool empty() const { return list_.empty(); }
  const std::vector<Problem>& list() const { return list_; }
  std::string Format() const;

 private:
  std::vector<Problem> list_;
};

// Thrown when an input file is rejected; main() turns it into exit code 2.
class InputError : public std::runtime_error {
 public:
  explicit InputError(const Problems& problems);
  InputError(Location where, const std::string& key, const std::string& message);
  const Problems& problems() const { return problems_; }

 private:
  Problems problems_;
};

// The candidate closest to `word` by edit distance, or "" when none is plausibly meant.
std::string ClosestMatch(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace mmbench
