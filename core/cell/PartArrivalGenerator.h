#pragma once
// PartArrivalGenerator: the random stream of parts a run puts on the belt, reproducible from a
// seed. Parts are laid out upstream of an entry line at their poses for belt travel 0 (see
// Conveyor), with exponential gaps for the arrival rate, a uniform lateral position within the
// belt, a uniform rotation, and -- for a settable share -- placed touching or nearly touching the
// previous part (gap in [0, touching_gap_max_mm]) rather than apart. No two parts overlap.
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "cell/Conveyor.h"
#include "scene/PartShape.h"
#include "scene/Scene.h"

namespace visguide {

struct ArrivalConfig {
    std::map<std::string, double> class_mix;  // class name -> weight (> 0)
    // Mean arrivals per minute of the free-standing parts at the entry line (exponential gaps).
    // A touching part is laid against the previous one without a gap of its own, so the stream
    // carries about rate / (1 - touching_share) parts per minute in all (RunReport's
    // offered_per_min measures it): 50/min at touching 0.25 is ~65/min.
    double rate_per_min = 60;
    double belt_width_mm = 160;        // lateral span the parts' centres may use
    double lateral_centre_mm = 450;    // belt centre line, across the travel direction
    double entry_along_mm = -180;      // along-belt coordinate of the entry line
    double touching_share = 0;         // in [0, 1]
    double touching_gap_max_mm = 0.5;  // "touching or close" means a gap up to this
    double min_gap_mm = 3;             // other parts lie at least this far apart
    unsigned seed = 1;
};

struct PartArrival {
    int id = 0;  // 1-based, in arrival order
    std::string class_name;
    PlanarPose pose_at_zero;       // pose of the part frame for belt travel 0
    double arrival_travel_mm = 0;  // belt travel at which its centroid crosses the entry line
    int touching_neighbour = 0;    // id of the part it was placed against, or 0
    double neighbour_gap_mm = 0;   // gap to that neighbour
};

class PartArrivalGenerator {
  public:
    // Throws std::invalid_argument naming the bad setting (empty mix, unknown class shape,
    // rate <= 0, share outside [0, 1], ...).
    PartArrivalGenerator(const ArrivalConfig& config, const Conveyor& conveyor,
                         std::map<std::string, std::shared_ptr<const PartShape>> shapes);

    // laid_out, when given, is called after each part with the number laid out so far (a caller
    // may stop a long lay-out by throwing from it).
    std::vector<PartArrival> generate(int count,
                                      const std::function<void(int laid_out)>& laid_out = {}) const;

    const std::shared_ptr<const PartShape>& shape(const std::string& class_name) const;

  private:
    ArrivalConfig config_;
    Eigen::Vector2d along_, across_;
    double mean_spacing_mm_ = 0;
    std::map<std::string, std::shared_ptr<const PartShape>> shapes_;
};

}  // namespace visguide
