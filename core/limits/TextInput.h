#pragma once
// Reading a text file whole, and checking how deeply its JSON nests (YAML: limits/YamlSubset.h),
// within limits/InputLimits.h: the first two steps of every file reader, before a parser sees the
// text. And the other end: writing a small text file so that a crash never leaves half of it.
#include <stdexcept>
#include <string>

#include "limits/InputLimits.h"

namespace visguide {

// A file or text over a limit of InputLimits.h (or unreadable); what() is one line naming the
// file. An invalid_argument, since the input is at fault.
struct InputLimitError : std::invalid_argument {
    using std::invalid_argument::invalid_argument;
};

// The whole file, read in binary; `what` names it in messages ("pairs file 'a.csv'"). Reads at
// most `max_bytes` + 1 bytes, so /dev/zero or a runaway pipe is refused, not read forever.
// Throws InputLimitError when the file cannot be opened, is a directory or is longer.
std::string readTextFileBounded(const std::string& path, const std::string& what,
                                std::size_t max_bytes = limits::kMaxTextFileBytes);

// The deepest nesting of JSON arrays and objects in `text` (brackets inside strings do not
// count); a scan of the raw text, so it is safe on any input.
int jsonNestingDepth(const std::string& text);
// Throw InputLimitError "<what>: nests N levels deep, more than the limit of 64" when over.
void requireJsonNesting(const std::string& text, const std::string& what,
                        int max_depth = limits::kMaxNestingDepth);

// Writes `text` to a temporary file beside `path` and renames it over `path`, so the old file
// (if any) stays whole until the new one is; nothing is left behind on failure. Throws
// std::runtime_error "cannot write <what> '<path>'[: reason]".
void writeTextFileAtomically(const std::string& path, const std::string& text,
                             const std::string& what);

// `text` on one line: line breaks become spaces, trailing spaces go (library messages, such as
// OpenCV's, span several lines; every VisGuide error is one).
std::string oneLine(std::string text);

}  // namespace visguide
