#pragma once
// PartTracker: the parts located on the belt, each with its pose in the vision frame predicted
// forward with the encoder -- the time-varying x_obj^vis of the paper's section 2 -- so that the
// robot goes where a part will be, and so that a part seen in several images stays one part
// (a sighting is associated with the track whose predicted position it falls on).
#include <Eigen/Core>
#include <string>
#include <vector>

#include "geometry/Location.h"

namespace visguide {

struct Sighting {
    std::string class_name;
    Location X_vis_obj;    // vis.loc as located in the image
    double travel_mm = 0;  // belt travel (from the encoder) when the image was taken
    int image_index = 0;
    bool wholly_in_view = true;  // the instance lies inside the image with a margin
    double scale = 1;            // the instance's measured size relative to the trained part
};

struct Track {
    int id = 0;
    std::string class_name;
    Location X_vis_obj;  // at travel_mm (the latest sighting wholly in view, else latest)
    double travel_mm = 0;
    int sightings = 0;
    int first_image = 0, last_image = 0;
    bool fix_wholly_in_view = false;
    double scale = 1;            // of the fix
    double max_residual_mm = 0;  // largest distance between a sighting and its prediction

    // x_obj^vis(travel): the located pose carried by the belt since it was located.
    Location predict(const Eigen::Vector2d& belt_dir_vis, double travel_mm) const;
};

class PartTracker {
  public:
    // `belt_dir_vis`: the belt's travel direction in the vision frame (unit);
    // `gate_mm`: how far a sighting may lie from a track's prediction and still be that part.
    PartTracker(const Eigen::Vector2d& belt_dir_vis, double gate_mm);

    // Associates the sighting with the nearest track of the same class within the gate, or
    // starts a new track. Returns the track id. A track's fix is replaced by the newer sighting
    // unless that one is cut by the image border and the kept one is not.
    int update(const Sighting& s);

    Location predict(int track_id, double travel_mm) const;
    const Track* find(int track_id) const;
    const std::vector<Track>& tracks() const { return tracks_; }
    void remove(int track_id);
    const Eigen::Vector2d& beltDirectionVis() const { return belt_dir_vis_; }

  private:
    Eigen::Vector2d belt_dir_vis_;
    double gate_mm_;
    std::vector<Track> tracks_;
    int next_id_ = 1;
};

}  // namespace visguide
