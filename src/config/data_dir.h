// Where mmbench's own data lies: models/ and scenarios/.
#pragma once

#include <string>

namespace mmbench {

// <prefix>/share/mmbench for an installed mmbench (found from where its library lies), else
// the source tree it was built from; no trailing '/'.
const std::string& DataDir();

}  // namespace mmbench
