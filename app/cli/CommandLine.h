#pragma once
// Parsing of `visguide <command> [--flag value]... [positional]...` and the registry the
// subcommands add themselves to, so that each subcommand lives in its own file.
#include <functional>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace visguide::cli {

// Bad input from the user: printed as one line on stderr, exit status 2.
struct UsageError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

class CommandLine {
  public:
    // `switches` are flags that take no value (e.g. "--json").
    CommandLine(int argc, char** argv, const std::vector<std::string>& switches);

    bool has(const std::string& flag) const;
    // The value of a required flag; throws UsageError when it is missing.
    std::string value(const std::string& flag) const;
    std::string valueOr(const std::string& flag, const std::string& fallback) const;
    // A flag's value as a finite number within [lo, hi]; throws UsageError otherwise.
    double number(const std::string& flag, double lo, double hi) const;
    double numberOr(const std::string& flag, double fallback, double lo, double hi) const;
    // Comma-separated finite numbers, exactly `count` of them.
    std::vector<double> numbers(const std::string& flag, size_t count) const;
    const std::vector<std::string>& positional() const { return positional_; }
    // Throws UsageError naming the first flag not in `known`, or the first positional argument
    // beyond `max_positional` (a stray word is a typo, never silently ignored).
    void allowOnly(const std::vector<std::string>& known, size_t max_positional = 0) const;

    static double parseNumber(const std::string& what, const std::string& text);

  private:
    std::map<std::string, std::string> values_;
    std::vector<std::string> positional_;
};

struct Command {
    std::string name;
    std::string usage;  // one line, shown by `visguide help`
    std::vector<std::string> switches;
    std::function<int(const CommandLine&)> run;
};

std::map<std::string, Command>& commandRegistry();

// A file-scope `static const RegisterCommand reg{{...}};` adds a subcommand.
struct RegisterCommand {
    explicit RegisterCommand(Command command);
};

}  // namespace visguide::cli
