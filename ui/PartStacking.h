#pragma once
// PartStacking: where a part laid on the simulated table comes to rest. Parts never interpenetrate:
// a part whose outline overlaps another's lies on top of it (its base height is the other's top),
// as a part dropped on a belt does; touching outlines (a shared edge, no area in common) stay side
// by side on the table. The scene model carries the height (ScenePart::base_height_mm) and the
// renderer draws parts in order of it. Outlines only: a part over another's hole still rests on it.
#include <vector>

#include "scene/Scene.h"

namespace visguide::ui {

class PartStacking {
  public:
    // Whether the outlines of a and b (base frame) share area, not only an edge or a corner.
    static bool overlap(const ScenePart& a, const ScenePart& b);
    // Lets every part settle, lowest first, the part `laid` (the one just placed or moved; 0 for
    // none) last, so that it goes on top of what it overlaps and what rested on its old place
    // comes down.
    static void settle(std::vector<ScenePart>& parts, int laid);
};

}  // namespace visguide::ui
