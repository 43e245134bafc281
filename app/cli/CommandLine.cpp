#include "cli/CommandLine.h"

#include <algorithm>
#include <cmath>

namespace visguide::cli {

CommandLine::CommandLine(int argc, char** argv, const std::vector<std::string>& switches) {
    for (int i = 0; i < argc; ++i) {
        const std::string arg = argv[i];
        if (arg.rfind("--", 0) == 0 && arg.size() > 2) {
            const auto eq = arg.find('=');
            if (eq != std::string::npos) {
                values_[arg.substr(0, eq)] = arg.substr(eq + 1);
            } else if (std::find(switches.begin(), switches.end(), arg) != switches.end()) {
                values_[arg] = "1";
            } else {
                if (i + 1 >= argc) throw UsageError("option " + arg + " needs a value");
                values_[arg] = argv[++i];
            }
        } else {
            positional_.push_back(arg);
        }
    }
}

bool CommandLine::has(const std::string& flag) const { return values_.count(flag) > 0; }

std::string CommandLine::value(const std::string& flag) const {
    auto it = values_.find(flag);
    if (it == values_.end()) throw UsageError("missing required option " + flag);
    if (it->second.empty()) throw UsageError("option " + flag + " is empty");
    return it->second;
}

std::string CommandLine::valueOr(const std::string& flag, const std::string& fallback) const {
    auto it = values_.find(flag);
    return it == values_.end() ? fallback : it->second;
}

double CommandLine::parseNumber(const std::string& what, const std::string& text) {
    size_t used = 0;
    double v = 0;
    try {
        v = std::stod(text, &used);
    } catch (const std::exception&) {
        used = 0;
    }
    if (used == 0 || used != text.size() || !std::isfinite(v))
        throw UsageError(what + ": '" + text + "' is not a finite number");
    return v;
}

double CommandLine::number(const std::string& flag, double lo, double hi) const {
    const double v = parseNumber("option " + flag, value(flag));
    if (v < lo || v > hi)
        throw UsageError("option " + flag + " = " + value(flag) + " is out of range [" +
                         std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return v;
}

double CommandLine::numberOr(const std::string& flag, double fallback, double lo, double hi) const {
    return has(flag) ? number(flag, lo, hi) : fallback;
}

std::vector<double> CommandLine::numbers(const std::string& flag, size_t count) const {
    std::string text = value(flag);
    std::vector<double> out;
    size_t start = 0;
    while (true) {
        const size_t comma = text.find(',', start);
        out.push_back(parseNumber("option " + flag, text.substr(start, comma - start)));
        if (comma == std::string::npos) break;
        start = comma + 1;
    }
    if (out.size() != count)
        throw UsageError("option " + flag + " needs " + std::to_string(count) +
                         " comma-separated numbers, got " + std::to_string(out.size()));
    return out;
}

void CommandLine::allowOnly(const std::vector<std::string>& known, size_t max_positional) const {
    for (const auto& [flag, v] : values_)
        if (std::find(known.begin(), known.end(), flag) == known.end())
            throw UsageError("unknown option " + flag);
    if (positional_.size() > max_positional)
        throw UsageError("unexpected argument '" + positional_[max_positional] + "'");
}

std::map<std::string, Command>& commandRegistry() {
    static std::map<std::string, Command> registry;
    return registry;
}

RegisterCommand::RegisterCommand(Command command) {
    commandRegistry()[command.name] = std::move(command);
}

}  // namespace visguide::cli
