#include "calib/CalibrationPairsCsv.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "limits/InputLimits.h"
#include "limits/TextInput.h"

namespace visguide {
namespace {

std::string trim(const std::string& s) {
    const auto b = s.find_first_not_of(" \t\r");
    if (b == std::string::npos) return "";
    const auto e = s.find_last_not_of(" \t\r");
    return s.substr(b, e - b + 1);
}

std::vector<std::string> splitCells(const std::string& line) {
    std::vector<std::string> cells;
    std::string cell;
    std::istringstream in(line);
    while (std::getline(in, cell, ',')) cells.push_back(trim(cell));
    if (!line.empty() && line.back() == ',') cells.emplace_back();
    return cells;
}

}  // namespace

std::vector<CalibrationPair> CalibrationPairsCsv::parse(const std::string& text,
                                                        const std::string& source) {
    static const char* const kColumns[4] = {"u", "v", "x", "y"};
    std::istringstream in(text);
    std::string line;
    int line_no = 0;
    bool header_seen = false;
    std::vector<CalibrationPair> pairs;
    while (std::getline(in, line)) {
        ++line_no;
        if (line_no == 1 && line.rfind("\xEF\xBB\xBF", 0) == 0) line.erase(0, 3);  // UTF-8 BOM
        if (trim(line).empty()) continue;
        const std::vector<std::string> cells = splitCells(line);
        const std::string where = source + " line " + std::to_string(line_no);
        if (!header_seen) {
            if (cells != std::vector<std::string>{"u", "v", "x", "y"})
                throw std::invalid_argument(where + ": header must be 'u,v,x,y', got '" +
                                            trim(line) + "'");
            header_seen = true;
            continue;
        }
        if (cells.size() != 4)
            throw std::invalid_argument(where + ": expected 4 cells (u,v,x,y), got " +
                                        std::to_string(cells.size()));
        double values[4];
        for (int c = 0; c < 4; ++c) {
            size_t used = 0;
            double v = 0;
            try {
                v = std::stod(cells[c], &used);
            } catch (const std::exception&) {
                used = 0;
            }
            if (cells[c].empty() || used != cells[c].size() || !std::isfinite(v))
                throw std::invalid_argument(where + ": column " + kColumns[c] + " '" + cells[c] +
                                            "' is not a finite number");
            values[c] = v;
        }
        if (pairs.size() >= limits::kMaxCalibrationPairs)
            throw std::invalid_argument(where + ": more than " +
                                        std::to_string(limits::kMaxCalibrationPairs) +
                                        " pairs, the limit for one calibration");
        pairs.push_back({{values[0], values[1]}, {values[2], values[3]}});
    }
    if (!header_seen)
        throw std::invalid_argument(source + ": is empty (expected the header 'u,v,x,y')");
    return pairs;
}

std::vector<CalibrationPair> CalibrationPairsCsv::read(const std::string& path) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec))
        throw std::invalid_argument("pairs file '" + path + "': no such file");
    if (std::filesystem::is_directory(path, ec))
        throw std::invalid_argument("pairs file '" + path + "': is a directory");
    // Bounded: /dev/zero or a runaway pipe is refused after 64 MiB, not read forever.
    return parse(readTextFileBounded(path, "pairs file '" + path + "'"), path);
}

std::string CalibrationPairsCsv::format(const std::vector<CalibrationPair>& pairs, int digits) {
    std::ostringstream out;
    out << std::setprecision(digits) << "u,v,x,y\n";
    for (const auto& p : pairs)
        out << p.uv.x() << ',' << p.uv.y() << ',' << p.xy.x() << ',' << p.xy.y() << '\n';
    return out.str();
}

void CalibrationPairsCsv::write(const std::string& path,
                                const std::vector<CalibrationPair>& pairs) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write pairs file '" + path + "'");
    out << format(pairs);
    if (!out) throw std::runtime_error("cannot write pairs file '" + path + "'");
}

}  // namespace visguide
