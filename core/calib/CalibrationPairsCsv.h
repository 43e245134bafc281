#pragma once
// CalibrationPairsCsv: the point-pair file of camera-robot calibration, header `u,v,x,y`:
// pixels (centre of the top-left pixel at (0, 0), u right, v down), then robot base mm (z up).
// Blank lines are skipped; every other line has exactly four finite numbers. At most
// limits::kMaxCalibrationPairs pairs, in a file of at most limits::kMaxTextFileBytes.
#include <string>
#include <vector>

#include "calib/Calibration.h"

namespace visguide {

class CalibrationPairsCsv {
  public:
    // Throws std::invalid_argument naming the file, the line and what is wrong with it.
    static std::vector<CalibrationPair> read(const std::string& path);
    // `source` names the text in messages (a file name, or "pairs text").
    static std::vector<CalibrationPair> parse(const std::string& text, const std::string& source);
    // `digits` significant digits; the default 17 reads back as the same doubles.
    static std::string format(const std::vector<CalibrationPair>& pairs, int digits = 17);
    static void write(const std::string& path, const std::vector<CalibrationPair>& pairs);
};

}  // namespace visguide
