#pragma once
// BeltRegion: the belt or table in a view that also shows what lies beyond it, found without a
// configured region of interest. A new user's first photograph of a light table shows the
// table's dark frame and the room around it; fitted to the whole view, the belt model takes the
// surroundings for belt or part, and no part is found (issue 10). When the view shows such
// surroundings, the region the finder, the training and the clear-grip test work in is the
// table; a configured region of interest always wins over this.
#include <opencv2/core.hpp>

namespace visguide {

// The belt or table of `grey` (CV_8U, any size): a mask of the image's size (CV_8U, 255 inside),
// or an empty Mat when the belt fills the view (nothing to exclude). Found on the image reduced
// 8x: one grey class (either of Otsu's two, or the middle one of three: a mid-grey belt between
// darker parts and brighter surroundings, or the reverse) forms one connected region with the
// parts lying on it as holes (at
// least 2% of it) that covers 20-85% of the view, is convex (95% of its hull), is surrounded by
// the other class along at least a quarter of the image border, and differs from it by at least
// 30% of its grey, with a step of at least half that difference along three quarters of its edge
// or more. The mask is that region with its holes, less a band of 8 px along its edge (the
// table's frame). A lighting gradient or vignetting does not qualify (no step at the edge, even
// where parts lie along the line where it crosses the threshold), nor do parts on a belt that
// fills the view (the belt is then more than 85%), nor one large part alone (no holes); of the
// 119 images in opencv-doc's and python3-skimage's data that are large enough to locate in, 4
// qualify: pca_test1's light table, a logo on a contrasting ground, and (through the middle
// class) skimage's phantom and retina, each a bright disc with things in it on black.
cv::Mat findBeltRegion(const cv::Mat& grey);

// `roi` when it is set (non-empty), else findBeltRegion(grey): the one rule for which region an
// image is searched in when no region of interest is configured.
cv::Mat beltRegionOr(const cv::Mat& roi, const cv::Mat& grey);

}  // namespace visguide
