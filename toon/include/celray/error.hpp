#pragma once
// One error type for everything a user can get wrong. Its message is the single line the command
// line prints after "celray: ", and it always starts with the file it is about.
//
// Input quoted in a message (a file name, a key, text from a file) goes through echoed(): a path
// with a newline must not become a second, forged "celray: ..." line, an escape sequence in a mesh
// comment must not reach the terminal, and a 10 MB key must not be printed whole.
#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>

namespace celray {

class Error : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// How many characters of one piece of input a message quotes.
constexpr std::size_t kEchoedCharacters = 200;

// `text` safe to print on one line: control characters (C0, DEL, C1), NUL and bytes that are not
// UTF-8 written as escapes ("\n", "\x1b", "\0"), valid UTF-8 kept.
std::string printable(std::string_view text);

// printable(input), cut after kEchoedCharacters characters with an ellipsis ("…").
std::string echoed(std::string_view input);

inline Error fileError(const std::string& file, const std::string& what) {
    return Error(echoed(file) + ": " + what);
}

}  // namespace celray
