// Builds an Orocos KDL chain from a URDF description (parsed with urdfdom).
#pragma once

#include <kdl/chain.hpp>
#include <map>
#include <mutex>
#include <string>
#include <tuple>

namespace mmbench {

// The URDF joint types mmbench maps, as listed in its messages.
inline constexpr const char* kSupportedJointTypes = "revolute, continuous, prismatic, fixed";

// Returns the serial chain from link `root` to link `tip` of the URDF text `urdf_xml`.
// Revolute, continuous, prismatic and fixed joints are supported; each segment carries its
// child link's inertia. Throws InputError naming `source` and the offending link or joint.
KDL::Chain ChainFromUrdf(const std::string& urdf_xml, const std::string& source,
                         const std::string& root, const std::string& tip);

// Reads the file at `path` and calls ChainFromUrdf; a missing file is an error naming it.
KDL::Chain ChainFromUrdfFile(const std::string& path, const std::string& root,
                             const std::string& tip);

// URDF files parsed once for many chains (a batch's grid points share their description); Of may
// be called from several threads at once.
class UrdfChains {
 public:
  // ChainFromUrdfFile(path, root, tip), parsed at its first use (a throw is that use's).
  KDL::Chain Of(const std::string& path, const std::string& root, const std::string& tip);

 private:
  std::mutex mutex_;
  std::map<std::tuple<std::string, std::string, std::string>, KDL::Chain> chains_;
};

}  // namespace mmbench
