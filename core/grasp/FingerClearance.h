#pragma once
// What the clear-grip test measured under one finger's window WROI.
namespace visguide {

struct FingerClearance {
    int pixels = 0;                  // pixels of the image whose centres lie inside the window
    int foreground_pixels = 0;       // of those, foreground (noise included)
    int noise_pixels = 0;            // of those, isolated foreground pixels (no 8-neighbour in fg)
    double background_fraction = 1;  // 1 - foreground_pixels / pixels (1 when pixels == 0)
    // A lower bound of the distance from the window to the nearest part: to the nearest solid
    // (non-noise) foreground pixel centre, less how far a part may reach from one (its pixel and
    // the share of a part a belt pixel beside it may hold, the mask's edge share: 1.46 px at the
    // segmenter's 30% cap, more beside a part dimmer than the frame's level; ClearGripImage),
    // never optimistic, and pessimistic by up to about a
    // pixel and a half at the cap; so at a safety margin of 0 a clear finger overlaps no
    // part, not even by a fraction of a pixel. Negative when the window covers foreground: minus
    // the depth of the deepest covered pixel centre inside the foreground. +infinity when there
    // is no foreground in the image (or no part of the window in it).
    double clearance_mm = 0;
    bool visible = true;  // the whole window lies inside the image
    bool clear = false;   // this finger passes (see ClearGripTest.h)
};

}  // namespace visguide
