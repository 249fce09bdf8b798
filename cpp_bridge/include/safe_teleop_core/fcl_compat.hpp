// FCL API differences between the releases the core builds against:
//  * 0.7 (Debian 12's libfcl-dev), and
//  * 0.6.1 (ROS Noetic's ros-noetic-fcl; checked with Debian bullseye's libfcl-dev 0.6.1 by
//    scripts/legacy_build.sh).
// Only what the core uses differs: fcl::Convex's constructor gained a `throw_if_invalid`
// argument in 0.7 (0.6.1 takes vertices, face count and faces only). No ROS headers here.
#pragma once

#include <fcl/config.h>
#include <fcl/geometry/shape/convex.h>

#include <memory>
#include <vector>

// True when the FCL headers in use are release (major, minor, patch) or newer.
#define SAFE_TELEOP_FCL_AT_LEAST(major, minor, patch)                                   \
  (FCL_MAJOR_VERSION > (major) ||                                                      \
   (FCL_MAJOR_VERSION == (major) &&                                                    \
    (FCL_MINOR_VERSION > (minor) ||                                                    \
     (FCL_MINOR_VERSION == (minor) && FCL_PATCH_VERSION >= (patch)))))

namespace safe_teleop {
namespace fcl_compat {

/// A convex polytope from shared vertices (m, any frame) and faces in FCL's layout
/// ([n, i0, ..., i(n-1)] per face). No validity check (the caller checks convexity).
template <typename S>
std::shared_ptr<fcl::Convex<S>> makeConvex(
    const std::shared_ptr<const std::vector<fcl::Vector3<S>>>& vertices, int num_faces,
    const std::shared_ptr<const std::vector<int>>& faces) {
#if SAFE_TELEOP_FCL_AT_LEAST(0, 7, 0)
  return std::make_shared<fcl::Convex<S>>(vertices, num_faces, faces, /*throw_if_invalid=*/false);
#else
  return std::make_shared<fcl::Convex<S>>(vertices, num_faces, faces);
#endif
}

}  // namespace fcl_compat
}  // namespace safe_teleop
