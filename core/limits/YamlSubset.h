#pragma once
// The part of YAML that VisGuide hands to OpenCV's FileStorage reader, checked on the raw text
// first. OpenCV 4.6's YAML reader loops forever or overflows its stack on some malformed texts
// (fuzz_calibration_yaml found several, each a different corner), so a list of known-bad
// patterns can never be complete. Instead a calibration or lens file must be built only from what
// FileStorage itself writes, and everything else is refused before OpenCV sees it:
//
//   %YAML:1.0                      optional header (or "%YAML 1.0"), then an optional "---"
//   key: scalar                    a block map, two or more spaces deeper per level
//   key: [ 1., 2.,                 a flow sequence of scalars, over as many lines as it needs
//       3. ]
//   key: !!opencv-matrix           a key whose value is the deeper block that follows
//      rows: 3
//   key:
//     - scalar                     a block sequence of scalars or flow sequences
//   # comment                      anywhere, also after a value
//
// A scalar is a number (1, -2.5, 3.e-05, .Inf, -.Inf, .Nan), a plain word (letters, digits,
// '_', '.', '-', '/', inner spaces; starting with a letter or '_'), or a double-quoted string
// with \" and \\ escapes. No tabs, no control characters, no '%' outside the header and comments,
// no flow maps ({...}), no anchors, aliases or other tags. Every file OpenCV's calibration
// samples and VisGuide write is in this subset.
#include <string>

#include "limits/InputLimits.h"

namespace visguide {

// Throws InputLimitError "<what>: line N: <why>" for the first line outside the subset, or when
// maps and sequences nest deeper than `max_depth` (OpenCV's reader recurses once per level).
void requireOpenCvYamlSubset(const std::string& text, const std::string& what,
                             int max_depth = limits::kMaxNestingDepth);

}  // namespace visguide
