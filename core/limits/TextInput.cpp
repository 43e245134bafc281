#include "limits/TextInput.h"

#include <sys/stat.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <random>
#include <vector>

namespace visguide {

std::string readTextFileBounded(const std::string& path, const std::string& what,
                                std::size_t max_bytes) {
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0) throw InputLimitError(what + ": " + std::strerror(errno));
    if (S_ISDIR(st.st_mode)) throw InputLimitError(what + ": is a directory");
    const auto too_long = [&] {
        return InputLimitError(what + ": is larger than the limit of " +
                               std::to_string(max_bytes >> 20) + " MiB for a text file");
    };
    if (S_ISREG(st.st_mode) && static_cast<unsigned long long>(st.st_size) > max_bytes)
        throw too_long();
    std::unique_ptr<FILE, int (*)(FILE*)> f(std::fopen(path.c_str(), "rb"), &std::fclose);
    if (!f) throw InputLimitError(what + ": cannot be opened: " + std::strerror(errno));
    std::string text;
    char buffer[1 << 16];
    while (true) {
        const std::size_t n = std::fread(buffer, 1, sizeof buffer, f.get());
        if (n == 0) break;
        if (text.size() + n > max_bytes) throw too_long();
        text.append(buffer, n);
    }
    if (std::ferror(f.get())) throw InputLimitError(what + ": cannot be read");
    return text;
}

int jsonNestingDepth(const std::string& text) {
    int depth = 0, deepest = 0;
    bool in_string = false;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (in_string) {
            if (c == '\\')
                ++i;
            else if (c == '"')
                in_string = false;
        } else if (c == '"') {
            in_string = true;
        } else if (c == '[' || c == '{') {
            deepest = std::max(deepest, ++depth);
        } else if ((c == ']' || c == '}') && depth > 0) {
            --depth;
        }
    }
    return deepest;
}

namespace {

void requireDepth(int depth, int max_depth, const std::string& what) {
    if (depth > max_depth)
        throw InputLimitError(what + ": nests " + std::to_string(depth) +
                              " levels deep, more than the limit of " + std::to_string(max_depth));
}

}  // namespace

void requireJsonNesting(const std::string& text, const std::string& what, int max_depth) {
    requireDepth(jsonNestingDepth(text), max_depth, what);
}

void writeTextFileAtomically(const std::string& path, const std::string& text,
                             const std::string& what) {
    namespace fs = std::filesystem;
    const std::string failed = "cannot write " + what + " '" + path + "'";
    std::random_device rd;
    const fs::path target(path);
    const fs::path tmp =
        target.parent_path() / ("." + target.filename().string() + ".tmp" + std::to_string(rd()));
    {
        std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
        if (!out) throw std::runtime_error(failed);
        out << text;
        out.flush();
        if (!out) {
            std::error_code ec;
            fs::remove(tmp, ec);
            throw std::runtime_error(failed);
        }
    }
    std::error_code ec;
    fs::rename(tmp, target, ec);
    if (ec) {
        std::error_code ignored;
        fs::remove(tmp, ignored);
        throw std::runtime_error(failed + ": " + ec.message());
    }
}

std::string oneLine(std::string text) {
    for (char& c : text)
        if (c == '\n' || c == '\r') c = ' ';
    while (!text.empty() && text.back() == ' ') text.pop_back();
    return text;
}

}  // namespace visguide
