// visguide: the command line of the VisGuide engine. Each subcommand registers itself from its
// own file (see CommandLine.h). Exit status: 0 success, 2 bad input, 1 any other failure.
#include <exception>
#include <iostream>
#include <stdexcept>
#include <string>

#include "cli/CommandLine.h"
#include "limits/TextInput.h"
#include "store/StoreError.h"

using namespace visguide::cli;
using visguide::oneLine;

namespace {

void printHelp(std::ostream& os) {
    os << "usage: visguide <command> [options]\n\ncommands:\n";
    for (const auto& [name, command] : commandRegistry()) os << "  " << command.usage << "\n";
}
}  // namespace

int main(int argc, char** argv) {
    if (argc < 2) {
        printHelp(std::cerr);
        return 2;
    }
    const std::string name = argv[1];
    if (name == "help" || name == "--help" || name == "-h") {
        printHelp(std::cout);
        return 0;
    }
    auto it = commandRegistry().find(name);
    if (it == commandRegistry().end()) {
        std::cerr << "visguide: unknown command '" << name << "' (try 'visguide help')\n";
        return 2;
    }
    try {
        const CommandLine args(argc - 2, argv + 2, it->second.switches);
        return it->second.run(args);
    } catch (const UsageError& e) {
        std::cerr << "visguide " << name << ": " << oneLine(e.what()) << "\n";
        return 2;
    } catch (const visguide::StoreError& e) {
        // The model database's path or content is at fault (a damaged, locked or foreign file,
        // a row that fails validation): bad input, as every command reports its other store
        // errors.
        std::cerr << "visguide " << name << ": " << oneLine(e.what()) << "\n";
        return 2;
    } catch (const std::invalid_argument& e) {
        // The engine's way of saying its input is at fault (an image too small to search, a
        // value out of range): bad input, whichever command let it through.
        std::cerr << "visguide " << name << ": " << oneLine(e.what()) << "\n";
        return 2;
    } catch (const std::exception& e) {
        std::cerr << "visguide " << name << ": " << oneLine(e.what()) << "\n";
        return 1;
    }
}
