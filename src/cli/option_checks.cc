#include "cli/option_checks.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <string>

#include "config/data_dir.h"
#include "sim/time_limit.h"

namespace mmbench {

CLI::Validator WholeIn(std::uint64_t lo, std::uint64_t hi) {
  const std::string range =
      "a whole number from " + std::to_string(lo) + " to " + std::to_string(hi);
  return CLI::Validator(
      [lo, hi, range](std::string& text) {
        const bool digits = !text.empty() && text.find_first_not_of("0123456789") == text.npos;
        errno = 0;
        const unsigned long long x = digits ? std::strtoull(text.c_str(), nullptr, 10) : 0;
        if (!digits || errno == ERANGE || x < lo || x > hi) {
          return "must be " + range + ", got '" + text + "'";
        }
        return std::string();
      },
      range);
}

CLI::Validator NumberIn(double lo, double hi) {
  std::ostringstream range_text;
  range_text << "a number from " << lo << " to " << hi;
  const std::string range = range_text.str();
  return CLI::Validator(
      [lo, hi, range](std::string& text) {
        char* end = nullptr;
        const double x = std::strtod(text.c_str(), &end);
        if (text.empty() || *end != '\0' || !std::isfinite(x) || x < lo || x > hi) {
          return "must be " + range + ", got '" + text + "'";
        }
        return std::string();
      },
      range);
}

CLI::Option* AddTimeLimitOption(CLI::App* cmd) {
  return cmd
      ->add_option_function<double>(
          "--time-limit", [](double seconds) { SetTimeLimit(seconds); },
          "stop each run after SECONDS of wall-clock time: it ends failed, naming the limit "
          "(a resumed ablation or sweep runs it again)")
      ->check(NumberIn(kMinTimeLimit, kMaxTimeLimit));
}

CLI::Validator DataFile() {
  return CLI::Validator(
      [](std::string& path) {
        path = FindDataFile(path);
        return std::string();
      },
      "", "data file");
}

}  // namespace mmbench
