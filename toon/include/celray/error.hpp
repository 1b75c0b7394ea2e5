#pragma once
// One error type for everything a user can get wrong. Its message is the single line the command
// line prints after "celray: ", and it always starts with the file it is about.
#include <stdexcept>
#include <string>

namespace celray {

class Error : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

inline Error fileError(const std::string& file, const std::string& what) {
    return Error(file + ": " + what);
}

}  // namespace celray
