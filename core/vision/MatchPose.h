#pragma once
// MatchPose: a candidate instance's pose in the image while it is searched for, tracked and
// refined: the model frame's origin (u, v) in level-0 pixels, its rotation theta (rad, +u towards
// +v), its scale, and the score of the stage that produced it.
namespace visguide {

struct MatchPose {
    double u = 0, v = 0, theta = 0, s = 1;
    double score = 0;
};

}  // namespace visguide
