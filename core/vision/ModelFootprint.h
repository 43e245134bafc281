#pragma once
// ModelFootprint: the region a part class covers, in model coordinates (2 px cells), for telling
// whether two candidate instances claim the same material, and how far the model origin may lie
// from visible material (which bounds the coarse search region).
#include <opencv2/core.hpp>

#include "vision/ShapeModel.h"

namespace visguide {

class ModelFootprint {
  public:
    ModelFootprint() = default;
    explicit ModelFootprint(const ShapeModel& model);

    // True when the model-frame point (level-0 px, scale 1) lies on the part.
    bool covers(double x, double y) const;
    // True when it lies within the part's outline, holes included, at least ~4 px from it: where
    // a part under this one is hidden, and where no edge of a touching neighbour can be.
    bool deepInside(double x, double y) const;
    // True when it lies in one of the part's holes, ~3 px or more inside its rim: where whatever
    // lies under the part shows through.
    bool inHole(double x, double y) const;
    // Per direction sector the nearest interior sample, the worst sector taken, so a part whose
    // nearest material is out of view or covered still has its origin inside the search region.
    double originToMaterial() const { return origin_to_material_; }

  private:
    int cell(double c) const;  // the grid index of a model coordinate, -1 outside the grid

    cv::Mat cells_;  // origin at cell (half_, half_)
    cv::Mat deep_;   // cells_ with its holes filled, eroded by 2 cells
    cv::Mat holes_;  // the holes' inner parts
    int half_ = 0;
    double origin_to_material_ = 0;
};

}  // namespace visguide
