#pragma once
// `--view NAME` as the command line reads it: the names of <celray/framing.hpp>'s View
// (viewName) parsed back. Not public: a host program passes the enum.
#include <string>

#include <celray/framing.hpp>

namespace celray {

// False for any name viewName() does not give.
bool parseView(const std::string& name, View& out);
// "front, back, left, right, top, three-quarter": the names for a message.
std::string viewNames();

}  // namespace celray
