#pragma once
// Usage errors: the command line itself is wrong (an unknown command or option, a missing or
// malformed argument, a value out of range), as opposed to an input error (what a file holds, a
// folder that does not exist: celray::Error, one line and exit 1). A usage error is two lines,
//   celray: <what is wrong>
//   try: celray <command> --help
// and exit status 2, whether CLI11 found it while parsing or a command found it in a value, so a
// script can tell "I called it wrongly" from "the scene is bad".
#include <stdexcept>
#include <string>

#include <CLI/CLI.hpp>

namespace celray::cli {

constexpr int kUsageExit = 2;

// Thrown by a command for an option value it refuses; the message is the first line without
// "celray: ", e.g. "--size 0x10: expected WIDTHxHEIGHT with positive integers, e.g. 1920x1080".
class UsageError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Adds to every number option of `app` and its subcommands (all of them floats) a check that
// refuses a value that is not finite as a float: "nan" passes any range check, and a NaN or
// infinite width, angle or epsilon quietly disables what it sets. "--line-width nan: expected a
// number in 0.25..64". Called once, after the commands are added.
void refuseNonFiniteNumbers(CLI::App& app);

// Prints the two lines for `what`, the help named being that of the subcommand being parsed (or
// the program's, before one is known); returns kUsageExit.
int reportUsageError(const CLI::App& app, const std::string& what);

// The same for CLI11's errors, reworded, with "did you mean ...?" for a mistyped command or
// option. --help and --version (CLI::Success) print CLI11's text on stdout and return 0.
int reportParseError(const CLI::App& app, const CLI::ParseError& error);

}  // namespace celray::cli
