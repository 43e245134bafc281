#pragma once
// InputLimits: the one place that says how large, how many and how deep anything VisGuide reads
// from a file may be (issue 12). Every reader checks its input against these before it allocates
// or recurses on it, so that a hostile or broken file is refused in one line instead of taking
// the machine's memory, time or stack. The README's "Input limits" section lists them.
#include <cstddef>

namespace visguide::limits {

// Images: decoded images and the image size a calibration is made for (width x height).
constexpr double kMaxImageMegapixels = 100;
constexpr int kMaxImageSide = 100000;  // px, either side

// Text files read whole (model exports, scene and cell files, calibration YAML, pairs CSV).
constexpr std::size_t kMaxTextFileBytes = 64u << 20;  // 64 MiB
// JSON arrays/objects and YAML maps/sequences nested deeper than this are refused before they
// are parsed (the parsers recurse). VisGuide's own files nest 4 deep at most.
constexpr int kMaxNestingDepth = 64;

// Camera-robot calibration pairs (u,v,x,y lines).
constexpr std::size_t kMaxCalibrationPairs = 100000;

// Recognition models (ShapeModel). Train makes at most 6 levels of at most 1200 points each,
// at most 400 interior and 200 hole samples, and a radius the image bounds.
constexpr double kMinModelRadiusPx = 2;     // a part of 1 px radius has no edge to match
constexpr double kMaxModelRadiusPx = 8192;  // half the diagonal of a 100 MP image, rounded up
constexpr int kMaxModelLevels = 8;
constexpr std::size_t kMaxModelPointsPerLevel = 20000;
constexpr std::size_t kMaxModelSamples = 20000;  // interior and hole samples, each
constexpr int kMaxSymmetryOrder = 64;

// The vision server (`visguide serve`): one request is one line of at most this many bytes
// (the newline not counted); a longer line is answered with an error and skipped. A request is
// a few fields (an image path at most PATH_MAX), so 64 KiB leaves room and bounds the memory
// a connection may make the server hold. Its JSON nests at most kMaxNestingDepth deep.
constexpr std::size_t kMaxRequestLineBytes = 64u << 10;  // 64 KiB
// An image sent with the request itself ("image_bytes": N, then the N bytes of an image file):
// at most 64 MiB, an uncompressed grey image of 64 MP (a 1280x1024 PGM frame is 1.3 MB); a
// larger count is answered with an error and its bytes are skipped, never held.
constexpr std::size_t kMaxRequestImageBytes = 64u << 20;
// Connections served at once; one more is told so and closed.
constexpr int kMaxServerClients = 32;

}  // namespace visguide::limits
