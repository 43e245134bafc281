#include "cell/PartTracker.h"

#include <algorithm>
#include <stdexcept>

namespace visguide {

Location Track::predict(const Eigen::Vector2d& belt_dir_vis, double travel) const {
    const Eigen::Vector2d d = belt_dir_vis * (travel - travel_mm);
    return X_vis_obj.shift(d.x(), d.y(), 0);
}

PartTracker::PartTracker(const Eigen::Vector2d& belt_dir_vis, double gate_mm) : gate_mm_(gate_mm) {
    if (!(belt_dir_vis.norm() > 1e-9))
        throw std::invalid_argument("belt direction in vis must be a non-zero vector");
    if (!(gate_mm > 0)) throw std::invalid_argument("association gate must be > 0 mm");
    belt_dir_vis_ = belt_dir_vis.normalized();
}

int PartTracker::update(const Sighting& s) {
    Track* best = nullptr;
    double best_d = gate_mm_;
    const Eigen::Vector2d p = s.X_vis_obj.translation().head<2>();
    for (Track& t : tracks_) {
        if (t.class_name != s.class_name || t.last_image == s.image_index) continue;
        const double d = (t.predict(belt_dir_vis_, s.travel_mm).translation().head<2>() - p).norm();
        if (d < best_d) {
            best_d = d;
            best = &t;
        }
    }
    if (!best) {
        Track t;
        t.id = next_id_++;
        t.class_name = s.class_name;
        t.X_vis_obj = s.X_vis_obj;
        t.travel_mm = s.travel_mm;
        t.sightings = 1;
        t.first_image = t.last_image = s.image_index;
        t.fix_wholly_in_view = s.wholly_in_view;
        t.scale = s.scale;
        tracks_.push_back(t);
        return t.id;
    }
    best->max_residual_mm = std::max(best->max_residual_mm, best_d);
    best->sightings++;
    best->last_image = s.image_index;
    if (s.wholly_in_view || !best->fix_wholly_in_view) {
        best->X_vis_obj = s.X_vis_obj;
        best->travel_mm = s.travel_mm;
        best->fix_wholly_in_view = s.wholly_in_view;
        best->scale = s.scale;
    }
    return best->id;
}

const Track* PartTracker::find(int id) const {
    for (const Track& t : tracks_)
        if (t.id == id) return &t;
    return nullptr;
}

Location PartTracker::predict(int id, double travel_mm) const {
    const Track* t = find(id);
    if (!t) throw std::out_of_range("no track with id " + std::to_string(id));
    return t->predict(belt_dir_vis_, travel_mm);
}

void PartTracker::remove(int id) {
    tracks_.erase(
        std::remove_if(tracks_.begin(), tracks_.end(), [id](const Track& t) { return t.id == id; }),
        tracks_.end());
}

}  // namespace visguide
