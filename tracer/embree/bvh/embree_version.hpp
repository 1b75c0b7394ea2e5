#pragma once
// The Embree celray was built against, for `celray --version` (Embree's headers stay in this folder).
namespace celray {

const char* embreeVersion();  // "3.13.5"

}  // namespace celray
