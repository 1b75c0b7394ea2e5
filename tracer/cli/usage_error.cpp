#include "tracer/cli/usage_error.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <regex>
#include <vector>

#include "tracer/cli/suggestion.hpp"
#include "tracer/cli/terminal_progress.hpp"

namespace celray::cli {

namespace {

// The subcommand being parsed when the error came, or null at the top level. CLI11 lists a
// subcommand as parsed before it parses its arguments, so this holds for errors inside it too.
const CLI::App* currentCommand(const CLI::App& app) {
    const std::vector<CLI::App*> parsed = app.get_subcommands();
    return parsed.empty() ? nullptr : parsed.back();
}

int printUsage(const CLI::App* command, const std::string& what) {
    ProgressLine::note(what);
    std::fprintf(stderr, "try: celray %s--help\n", command ? (command->get_name() + " ").c_str() : "");
    return kUsageExit;
}

std::string prefixed(const CLI::App* command, const std::string& what) {
    return command ? command->get_name() + ": " + what : what;
}

std::vector<std::string> optionNames(const CLI::App& app) {
    std::vector<std::string> names;
    for (const CLI::Option* option : app.get_options()) {
        for (const std::string& name : option->get_lnames()) names.push_back("--" + name);
        for (const std::string& name : option->get_snames()) names.push_back("-" + name);
    }
    return names;
}

std::vector<std::string> commandNames(const CLI::App& app) {
    std::vector<std::string> names;
    for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) names.push_back(sub->get_name());
    return names;
}

std::string didYouMean(const std::string& typed, const std::vector<std::string>& candidates) {
    const std::string nearest = nearestName(typed, candidates);
    return nearest.empty() ? "" : " (did you mean " + nearest + "?)";
}

// "-o/--output", or "the scene argument" for a positional.
std::string displayName(const CLI::Option& option) {
    if (option.get_lnames().empty() && option.get_snames().empty()) return "the " + option.get_name(true) + " argument";
    std::string name;
    for (const std::string& s : option.get_snames()) name += (name.empty() ? "-" : "/-") + s;
    for (const std::string& l : option.get_lnames()) name += (name.empty() ? "--" : "/--") + l;
    return name;
}

// A word CLI11 could not place: an unknown option, an unknown command (at the top level), or an
// argument too many.
std::string describeExtra(const CLI::App& app, const CLI::App* command, const std::string& word) {
    const CLI::App& owner = command ? *command : app;
    if (word.size() > 1 && word[0] == '-') {
        const std::string name = word.substr(0, word.find('='));  // --shadow=1 is the option --shadow
        return prefixed(command, "unknown option " + name + didYouMean(name, optionNames(owner)));
    }
    if (!command) return "unknown command " + word + didYouMean(word, commandNames(app));
    return prefixed(command, "unexpected argument " + word);
}

// "an integer", "a number", or "" for an option whose values are text.
std::string typeWanted(const CLI::App& owner, const std::string& name) {
    const CLI::Option* option = owner.get_option_no_throw(name);
    // A checked option's type name carries its check: "INT:INT in [1 - 16]".
    const std::string full = option ? option->get_type_name() : "";
    const std::string type = full.substr(0, full.find_first_of(": "));
    if (type == "INT" || type == "UINT") return "an integer";
    if (type == "FLOAT") return "a number";
    return "";  // text: CLI11 converts any, so no conversion error names such an option
}

// "0.25..64" from a range-checked option's type name ("FLOAT:FLOAT in [0.25 - 64]", the bounds
// as written rather than CLI::Range's "0.250000"), or "" for an option without a range.
std::string rangeOf(const CLI::App& owner, const std::string& name) {
    const CLI::Option* option = owner.get_option_no_throw(name);
    const std::string full = option ? option->get_type_name() : "";
    std::smatch range;
    if (!std::regex_search(full, range, std::regex("in \\[(\\S+) - (\\S+)\\]"))) return "";
    return range[1].str() + ".." + range[2].str();
}

// CLI11's value errors in celray's words, "--samples abc: expected an integer"; anything not
// recognised keeps CLI11's text after the command's name.
std::string describeValueError(const CLI::App& owner, const CLI::App* command, const CLI::ParseError& error) {
    const std::string text = error.what();
    std::smatch m;
    if (dynamic_cast<const CLI::ConversionError*>(&error) && std::regex_match(text, m, std::regex("Could not convert: (\\S+) = (.*)"))) {
        const std::string type = typeWanted(owner, m[1].str());
        return m[1].str() + " " + m[2].str() + ": expected " + (type.empty() ? "a valid value" : type);
    }
    // CLI::Range says the same of "abc" as of 5000: "expected an integer in 0..4096" covers both.
    // A non-finite number (the finite check below the range) gets the same words.
    if (dynamic_cast<const CLI::ValidationError*>(&error) &&
        (std::regex_match(text, m, std::regex("(\\S+): Value (.*) not in range (\\S+) to (\\S+)")) ||
         std::regex_match(text, m, std::regex("(\\S+): Value (.*) is not finite")))) {
        const std::string type = typeWanted(owner, m[1].str());
        std::string range = rangeOf(owner, m[1].str());
        if (range.empty() && m.size() == 5) range = m[3].str() + ".." + m[4].str();
        if (range.empty()) return m[1].str() + " " + m[2].str() + ": expected a finite number";
        return m[1].str() + " " + m[2].str() + ": expected " + (type.empty() ? "" : type + " in ") + range;
    }
    if (dynamic_cast<const CLI::ArgumentMismatch*>(&error) && std::regex_match(text, m, std::regex("(\\S+): \\d+ required .* missing")))
        return prefixed(command, m[1].str() + " needs a value");
    return prefixed(command, text);
}

std::string describeMissing(const CLI::App& app, const CLI::App* command, const CLI::ParseError& error) {
    if (!command) {
        std::string list;
        const std::vector<std::string> names = commandNames(app);
        for (std::size_t i = 0; i < names.size(); ++i) list += (i == 0 ? "" : i + 1 == names.size() ? " or " : ", ") + names[i];
        return "no command given (" + list + ")";
    }
    for (const CLI::Option* option : command->get_options())
        if (option->get_required() && option->count() == 0) return prefixed(command, displayName(*option) + " is required");
    return prefixed(command, error.what());
}

// Text CLI11 would convert to a float that is NaN or infinite ("nan", "inf", "1e39"); anything
// else is left to CLI11's own conversion, which names a malformed number.
bool isNonFiniteNumber(const std::string& text) {
    char* end = nullptr;
    errno = 0;
    const double value = std::strtod(text.c_str(), &end);
    if (text.empty() || end != text.c_str() + text.size()) return false;
    return errno == ERANGE ? std::abs(value) > 1.0 : !std::isfinite(float(value));
}

void addFiniteCheck(CLI::App& command) {
    const CLI::Validator finite(
        [](std::string& text) { return isNonFiniteNumber(text) ? "Value " + text + " is not finite" : std::string(); }, "", "FINITE");
    for (CLI::Option* option : command.get_options())
        if (option->get_type_name().rfind("FLOAT", 0) == 0) option->check(finite);
    for (CLI::App* sub : command.get_subcommands([](CLI::App*) { return true; })) addFiniteCheck(*sub);
}

}  // namespace

void refuseNonFiniteNumbers(CLI::App& app) { addFiniteCheck(app); }

int reportUsageError(const CLI::App& app, const std::string& what) { return printUsage(currentCommand(app), what); }

int reportParseError(const CLI::App& app, const CLI::ParseError& error) {
    if (dynamic_cast<const CLI::Success*>(&error)) return app.exit(error);
    const CLI::App* command = currentCommand(app);
    const bool missing = dynamic_cast<const CLI::RequiredError*>(&error) != nullptr;
    if (missing || dynamic_cast<const CLI::ExtrasError*>(&error)) {
        // A word that fits nowhere explains a missing argument ("render s.json -0 a.png" lacks -o;
        // "rendr" leaves no command), so it is reported first: the command's words, then the
        // program's (a word before the command, or a mistyped command). A bad value is not
        // explained so: "--samples -o a.png" leaves a.png over because --samples took -o.
        if (command && !command->remaining(false).empty())
            return printUsage(command, describeExtra(app, command, command->remaining(false).front()));
        if (!app.remaining(false).empty()) return printUsage(nullptr, describeExtra(app, nullptr, app.remaining(false).front()));
    }
    if (missing) return printUsage(command, describeMissing(app, command, error));
    return printUsage(command, describeValueError(command ? *command : app, command, error));
}

}  // namespace celray::cli
