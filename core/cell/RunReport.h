#pragma once
// RunReport: the counters of one conveyor run. Every part that arrived ends in exactly one of
// picked, collided, grasp_failed, skipped_no_clear_grip, missed, not_seen, so they add up to
// `parts`.
#include <string>

#include "cell/WorldErrors.h"

namespace visguide {

struct RunReport {
    int parts = 0;                  // arrivals put on the belt
    int parts_seen = 0;             // located at least once (tracks matched to a real part)
    int picked = 0;                 // grasped with no finger on another part, within tolerance
    int collisions = 0;             // grasps where a finger came down on another part
    int grasp_failed = 0;           // grasped too far off to hold the part (no collision)
    int skipped_no_clear_grip = 0;  // no clear grip in the latest image: left on the belt
    int missed = 0;                 // seen but not reached inside the window (robot busy)
    int not_seen = 0;               // never located by vision
    int false_tracks = 0;           // tracks that matched no real part (vision ghosts)
    int images = 0;
    double grasp_error_mean_mm = 0, grasp_error_max_mm = 0;  // over all grasps made
    int images_processed = 0;      // images with something on the belt (rendered, located)
    int doubtful_belt_images = 0;  // frames whose belt model the segmenter doubted (no grip clear)
    double cycle_time_s = 0;       // mean time per grasp cycle (move, servo, close, place)
    // Picked per minute of the arrival stream's belt time (parts x mean arrival gap), so that
    // picks_per_min / offered_per_min = picked / parts: it can never exceed the offered rate.
    double picks_per_min = 0;
    double robot_limit_picks_per_min = 0;  // 60 / cycle_time_s: what the motion timing allows
    double arrival_per_min = 0;  // the configured rate (free-standing parts, see ArrivalConfig)
    double offered_per_min = 0;  // parts that actually arrived per minute (touching ones too)
    double picks_per_min_ceiling = 0;  // min(offered_per_min, robot_limit_picks_per_min)
    double sim_time_s = 0;             // belt time simulated
    double wall_time_s = 0;            // computer time spent
    double cpu_time_s = 0;             // processor time of this process (all threads)
    double sim_speedup = 0;            // sim_time_s / wall_time_s
    double sim_speedup_cpu = 0;        // sim_time_s / cpu_time_s: the figure on a loaded machine
    double vision_ms_per_image = 0;    // find + clear-grip, over all images
    // CellVision::locate, over all images: the ObjectFinder alone in process; through the vision
    // server (run --server) the whole request, its clear-grip tests included.
    double find_ms_per_image = 0;
    double clear_grip_ms_per_image = 0;  // belt model, window masks and grip tests, ditto
    double render_ms_per_image = 0;      // the simulated camera (not vision), ditto
    double servo_converged_share = 0;
    std::string servo;  // "eol" or "ecl"
    bool clear_grip_test = true;
    double calib_error_mm = 0;
    CameraError camera_error;
    RobotError robot_error;
    double belt_speed_mm_s = 0;
    double touching_share = 0;
    unsigned seed = 0;
    std::string provenance;
};

}  // namespace visguide
