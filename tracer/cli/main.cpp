// The celray command line: a thin layer over the library; each subcommand lives in its own file.
#include <cstdio>
#include <exception>
#include <new>

#include <CLI/CLI.hpp>

#include "tracer/cli/command_support.hpp"
#include "tracer/cli/commands.hpp"
#include "tracer/cli/usage_error.hpp"
#include "tracer/cli/version_text.hpp"
#include <celray/error.hpp>

int main(int argc, char** argv) {
    using namespace celray::cli;
    CLI::App app{"celray: a ray tracer for the toon (cel) look, built on Embree"};
    app.require_subcommand(1);
    app.set_version_flag("--version", versionText, "print the versions of celray and the libraries it runs with");
    int exitCode = 0;
    addRenderCommand(app, exitCode);
    addRasterCommand(app, exitCode);
    addCompareCommand(app, exitCode);
    addBenchCommand(app, exitCode);
    addInfoCommand(app, exitCode);
    addMergeCommand(app, exitCode);
    refuseNonFiniteNumbers(app);
    installInterruptHandler();
    // After Ctrl-C whatever stopped the work (the render's cancel, a stage check, a failed write of
    // a removed temporary) is the interrupt; the one line says so.
    const auto interruptedExit = [] {
        ProgressLine::note("interrupted");
        return kInterruptedExit;
    };
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return reportParseError(app, e);  // also --help and --version, which exit 0
    } catch (const UsageError& e) {
        return reportUsageError(app, e.what());
    } catch (const std::bad_alloc&) {
        if (interruptFlag().load()) return interruptedExit();
        ProgressLine::note("out of memory");
        return 1;
    } catch (const std::exception& e) {
        if (interruptFlag().load()) return interruptedExit();
        ProgressLine::note(e.what());
        return 1;
    }
    ProgressLine::clear();
    // The command finished: its output is complete and in place, so a signal that came too late to
    // stop it (after the last rename) does not turn the result into a failure.
    if (interruptFlag().load()) ProgressLine::note("interrupted after the work was complete; its output is kept");
    return exitCode;
}
