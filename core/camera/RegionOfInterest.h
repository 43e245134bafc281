#pragma once
// RegionOfInterest: the part of the camera's view that is belt or table (issue 10), a simple
// polygon in pixels. Empty means the whole image.
//
// Pixel coordinates are those of the rest of VisGuide: pixel (u, v) is the pixel whose centre
// is at (u, v), so the rectangle X,Y,W,H is the polygon with corners (X, Y), (X+W-1, Y),
// (X+W-1, Y+H-1), (X, Y+H-1) and its mask holds exactly the W x H pixels of cv::Rect(X, Y, W, H).
// The mask is cv::fillPoly's (vertices to 1/256 px): every pixel whose centre is inside the
// polygon or on its outline, and the pixels its 8-connected outline passes through, whose centres
// lie up to about half a pixel outside a slanted edge. Axis-aligned edges through pixel centres
// are exact.
//
// Construction validates: at least 3 vertices, finite coordinates, no two consecutive vertices
// the same (a last vertex repeating the first, closing the ring, is dropped), no two edges
// crossing, and a non-zero area. Every failure is a std::invalid_argument with one line naming
// the problem.
#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace visguide {

class RegionOfInterest {
  public:
    RegionOfInterest() = default;  // the whole image
    explicit RegionOfInterest(std::vector<cv::Point2d> polygon);

    // The rectangle of the W x H pixels from (X, Y); W and H whole numbers >= 1.
    static RegionOfInterest rectangle(int x, int y, int width, int height);
    // "X,Y,W,H" (whole numbers) and "U1,V1,U2,V2,..." (at least 3 vertices).
    static RegionOfInterest parseRectangle(const std::string& text);
    static RegionOfInterest parsePolygon(const std::string& text);

    bool isWholeImage() const { return polygon_.empty(); }
    const std::vector<cv::Point2d>& polygon() const { return polygon_; }
    double area() const;  // px^2 of the polygon (not of its mask); 0 for the whole image

    // CV_8UC1 width x height, 255 inside, 0 outside; all 255 for the whole image. The polygon
    // may reach beyond the image: the mask holds what of it is in view.
    cv::Mat mask(int width, int height) const;
    // std::invalid_argument naming the first vertex outside [0, width-1] x [0, height-1].
    void requireInside(int width, int height) const;

    // "U1,V1,U2,V2,..." (shortest round-trip decimals), "" for the whole image; parsePolygon
    // reads it back.
    std::string toString() const;

    bool operator==(const RegionOfInterest& o) const { return polygon_ == o.polygon_; }
    bool operator!=(const RegionOfInterest& o) const { return !(*this == o); }

  private:
    std::vector<cv::Point2d> polygon_;
};

}  // namespace visguide
