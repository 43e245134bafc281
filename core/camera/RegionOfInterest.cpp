#include "camera/RegionOfInterest.h"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace visguide {
namespace {

// Coordinates beyond this are not pixels of any camera (and keep fillPoly's fixed point safe).
constexpr double kMaxCoordinate = 1e6;
// cv::fillPoly's fixed-point fraction bits: vertices are rasterised to 1/256 px.
constexpr int kShift = 8;

// The shortest fixed-point text that reads back to the same double (coordinates are <= 1e6).
std::string number(double v) {
    char buf[64];
    const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed);
    return std::string(buf, r.ptr);
}

std::string point(const cv::Point2d& p) { return "(" + number(p.x) + ", " + number(p.y) + ")"; }

std::vector<double> parseNumbers(const std::string& text, const std::string& what) {
    std::vector<double> out;
    size_t start = 0;
    while (true) {
        const size_t comma = text.find(',', start);
        std::string cell =
            text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
        const size_t b = cell.find_first_not_of(" \t");
        const size_t e = cell.find_last_not_of(" \t");
        cell = b == std::string::npos ? std::string() : cell.substr(b, e - b + 1);
        if (cell.empty())
            throw std::invalid_argument(what + " '" + text + "': number " +
                                        std::to_string(out.size() + 1) + " is missing");
        errno = 0;
        char* end = nullptr;
        const double v = std::strtod(cell.c_str(), &end);
        if (end != cell.c_str() + cell.size() || errno == ERANGE || !std::isfinite(v))
            throw std::invalid_argument(what + " '" + text + "': '" + cell +
                                        "' is not a finite number");
        if (std::abs(v) > kMaxCoordinate)
            throw std::invalid_argument(what + " '" + text + "': " + cell +
                                        " is beyond +-1e6 pixels");
        out.push_back(v);
        if (comma == std::string::npos) break;
        start = comma + 1;
    }
    return out;
}

double cross(const cv::Point2d& a, const cv::Point2d& b) { return a.x * b.y - a.y * b.x; }

// Sign of the turn a -> b -> c: +1, -1, or 0 when collinear.
int orientation(const cv::Point2d& a, const cv::Point2d& b, const cv::Point2d& c) {
    const double v = cross(b - a, c - a);
    return v > 0 ? 1 : v < 0 ? -1 : 0;
}

bool onSegment(const cv::Point2d& a, const cv::Point2d& b, const cv::Point2d& p) {
    return std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= p.y &&
           p.y <= std::max(a.y, b.y);
}

// Whether the closed segments ab and cd share a point.
bool segmentsMeet(const cv::Point2d& a, const cv::Point2d& b, const cv::Point2d& c,
                  const cv::Point2d& d) {
    const int o1 = orientation(a, b, c), o2 = orientation(a, b, d);
    const int o3 = orientation(c, d, a), o4 = orientation(c, d, b);
    if (o1 != o2 && o3 != o4) return true;
    return (o1 == 0 && onSegment(a, b, c)) || (o2 == 0 && onSegment(a, b, d)) ||
           (o3 == 0 && onSegment(c, d, a)) || (o4 == 0 && onSegment(c, d, b));
}

double shoelace(const std::vector<cv::Point2d>& p) {
    double twice = 0;
    for (size_t i = 0; i < p.size(); ++i) twice += cross(p[i], p[(i + 1) % p.size()]);
    return 0.5 * twice;
}

}  // namespace

RegionOfInterest::RegionOfInterest(std::vector<cv::Point2d> polygon) {
    const std::string what = "region of interest";
    if (polygon.size() >= 2 && polygon.front() == polygon.back()) polygon.pop_back();
    if (polygon.size() < 3)
        throw std::invalid_argument(what + ": a polygon needs at least 3 vertices, got " +
                                    std::to_string(polygon.size()));
    const size_t n = polygon.size();
    for (size_t i = 0; i < n; ++i) {
        const cv::Point2d& p = polygon[i];
        if (!std::isfinite(p.x) || !std::isfinite(p.y))
            throw std::invalid_argument(what + ": vertex " + std::to_string(i + 1) +
                                        " is not finite");
        if (std::abs(p.x) > kMaxCoordinate || std::abs(p.y) > kMaxCoordinate)
            throw std::invalid_argument(what + ": vertex " + std::to_string(i + 1) + " " +
                                        point(p) + " is beyond +-1e6 pixels");
    }
    for (size_t i = 0; i < n; ++i)
        if (polygon[i] == polygon[(i + 1) % n])
            throw std::invalid_argument(what + ": vertices " + std::to_string(i + 1) + " and " +
                                        std::to_string((i + 1) % n + 1) + " are the same point " +
                                        point(polygon[i]));
    // Edges i (i -> i+1) and j: adjacent ones share a vertex and may only fold back on each
    // other; the others may not meet at all.
    for (size_t i = 0; i < n; ++i) {
        const cv::Point2d &a = polygon[i], &b = polygon[(i + 1) % n], &c = polygon[(i + 2) % n];
        if (n > 3 && orientation(a, b, c) == 0 && (b - a).dot(c - b) < 0)
            throw std::invalid_argument(what + ": the outline folds back on itself at vertex " +
                                        std::to_string((i + 1) % n + 1) + " " + point(b));
        for (size_t j = i + 2; j < n; ++j) {
            if (i == 0 && j == n - 1) continue;  // edges n-1 and 0 share vertex 0
            if (segmentsMeet(a, b, polygon[j], polygon[(j + 1) % n]))
                throw std::invalid_argument(
                    what + ": edges " + std::to_string(i + 1) + "-" +
                    std::to_string((i + 1) % n + 1) + " and " + std::to_string(j + 1) + "-" +
                    std::to_string((j + 1) % n + 1) + " cross (a polygon must not cross itself)");
        }
    }
    if (shoelace(polygon) == 0)
        throw std::invalid_argument(what + ": the polygon is empty (its vertices are collinear)");
    polygon_ = std::move(polygon);
}

RegionOfInterest RegionOfInterest::rectangle(int x, int y, int width, int height) {
    if (width < 1 || height < 1)
        throw std::invalid_argument("region of interest: the rectangle " + std::to_string(width) +
                                    "x" + std::to_string(height) + " is empty");
    const double x1 = x + width - 1.0, y1 = y + height - 1.0;
    if (width == 1 || height == 1) {
        // A one-pixel-wide rectangle has no area between pixel centres: widen it by a quarter
        // pixel each side, which holds the same pixel centres.
        const double dx = width == 1 ? 0.25 : 0, dy = height == 1 ? 0.25 : 0;
        return RegionOfInterest(
            {{x - dx, y - dy}, {x1 + dx, y - dy}, {x1 + dx, y1 + dy}, {x - dx, y1 + dy}});
    }
    return RegionOfInterest({{double(x), double(y)}, {x1, double(y)}, {x1, y1}, {double(x), y1}});
}

RegionOfInterest RegionOfInterest::parseRectangle(const std::string& text) {
    const std::string what = "region of interest X,Y,W,H";
    const std::vector<double> v = parseNumbers(text, what);
    if (v.size() != 4)
        throw std::invalid_argument(what + " '" + text + "': expected 4 numbers, got " +
                                    std::to_string(v.size()));
    for (const double c : v)
        if (c != std::floor(c))
            throw std::invalid_argument(what + " '" + text +
                                        "': X, Y, W and H must be whole numbers of pixels");
    if (v[2] < 1 || v[3] < 1)
        throw std::invalid_argument(what + " '" + text + "': the rectangle is empty (W and H " +
                                    "must be at least 1)");
    return rectangle(int(v[0]), int(v[1]), int(v[2]), int(v[3]));
}

RegionOfInterest RegionOfInterest::parsePolygon(const std::string& text) {
    const std::string what = "region of interest polygon";
    const std::vector<double> v = parseNumbers(text, what);
    if (v.size() % 2 != 0)
        throw std::invalid_argument(what + " '" + text + "': " + std::to_string(v.size()) +
                                    " numbers do not make U,V pairs");
    std::vector<cv::Point2d> p;
    for (size_t i = 0; i + 1 < v.size(); i += 2) p.emplace_back(v[i], v[i + 1]);
    try {
        return RegionOfInterest(std::move(p));
    } catch (const std::invalid_argument& e) {
        const std::string m = e.what();
        const std::string prefix = "region of interest";
        throw std::invalid_argument(what + " '" + text + "'" + m.substr(prefix.size()));
    }
}

double RegionOfInterest::area() const { return std::abs(shoelace(polygon_)); }

cv::Mat RegionOfInterest::mask(int width, int height) const {
    if (width < 1 || height < 1)
        throw std::invalid_argument("region of interest: no mask for a " + std::to_string(width) +
                                    "x" + std::to_string(height) + " image");
    if (isWholeImage()) return cv::Mat(height, width, CV_8UC1, cv::Scalar(255));
    cv::Mat m(height, width, CV_8UC1, cv::Scalar(0));
    std::vector<cv::Point> fixed;
    fixed.reserve(polygon_.size());
    for (const cv::Point2d& p : polygon_)
        fixed.emplace_back(static_cast<int>(std::lround(p.x * (1 << kShift))),
                           static_cast<int>(std::lround(p.y * (1 << kShift))));
    const std::vector<std::vector<cv::Point>> polys{fixed};
    cv::fillPoly(m, polys, cv::Scalar(255), cv::LINE_8, kShift);
    return m;
}

void RegionOfInterest::requireInside(int width, int height) const {
    for (size_t i = 0; i < polygon_.size(); ++i) {
        const cv::Point2d& p = polygon_[i];
        // A one-pixel rectangle's quarter-pixel widening still lies on its pixels.
        if (p.x < -0.25 || p.y < -0.25 || p.x > width - 0.75 || p.y > height - 0.75)
            throw std::invalid_argument("region of interest: vertex " + std::to_string(i + 1) +
                                        " " + point(p) + " is outside the " +
                                        std::to_string(width) + "x" + std::to_string(height) +
                                        " image");
    }
}

std::string RegionOfInterest::toString() const {
    std::string out;
    for (const cv::Point2d& p : polygon_) {
        if (!out.empty()) out += ",";
        out += number(p.x) + "," + number(p.y);
    }
    return out;
}

}  // namespace visguide
