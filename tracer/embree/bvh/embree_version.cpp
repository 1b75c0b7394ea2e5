#include "tracer/embree/bvh/embree_version.hpp"

#include <embree3/rtcore_config.h>

namespace celray {

const char* embreeVersion() { return RTC_VERSION_STRING; }

}  // namespace celray
