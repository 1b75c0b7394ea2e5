// The celray command line: a thin layer over the library; each subcommand lives in its own file.
#include <cstdio>
#include <exception>
#include <new>

#include <CLI/CLI.hpp>

#include "tracer/cli/bench_command.hpp"
#include "tracer/cli/command_support.hpp"
#include "tracer/cli/compare_command.hpp"
#include "tracer/cli/raster_command.hpp"
#include "tracer/cli/render_command.hpp"
#include <celray/error.hpp>

int main(int argc, char** argv) {
    using namespace celray::cli;
    CLI::App app{"celray: a ray tracer for the toon (cel) look, built on Embree"};
    app.require_subcommand(1);
    int exitCode = 0;
    addRenderCommand(app, exitCode);
    addRasterCommand(app, exitCode);
    addCompareCommand(app, exitCode);
    addBenchCommand(app, exitCode);
    installInterruptHandler();
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e);
    } catch (const celray::Error& e) {
        endProgressLine();
        std::fprintf(stderr, "celray: %s\n", e.what());
        return interruptFlag().load() ? kInterruptedExit : 1;
    } catch (const std::bad_alloc&) {
        endProgressLine();
        std::fprintf(stderr, "celray: out of memory\n");
        return 1;
    } catch (const std::exception& e) {
        endProgressLine();
        std::fprintf(stderr, "celray: %s\n", e.what());
        return 1;
    }
    return exitCode;
}
