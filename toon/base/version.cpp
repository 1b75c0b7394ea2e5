#include <celray/version.hpp>

namespace celray {

const char* version() { return CELRAY_VERSION; }

}  // namespace celray
