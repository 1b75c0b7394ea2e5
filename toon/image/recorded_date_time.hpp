#pragma once
// The time an image file records: SOURCE_DATE_EPOCH when set, otherwise the epoch, so identical
// input writes identical bytes. "YYYY:MM:DD HH:MM:SS", UTC (defined in image_file.cpp).
#include <string>

namespace celray {

std::string recordedDateTime();

}  // namespace celray
