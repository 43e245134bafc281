#pragma once
// The rules every name and grip must meet before the database or an import accepts it.
#include <string>

#include "grasp/Grip.h"

namespace visguide {

constexpr std::size_t kMaxNameLength = 64;

// Class and calibration names: 1..64 printable ASCII characters, no leading or trailing blank
// (they are typed on command lines and shown in tables). `what` is e.g. "class name".
// Throws StoreError naming the offending character and its position.
void validateName(const std::string& name, const std::string& what);

// Finite numbers everywhere, opening and safety margin >= 0, exactly two fingers (a parallel
// gripper) each > 0 mm in both directions. `where` prefixes the message, e.g. "class 'TE' grip 2".
void validateGrip(const Grip& grip, const std::string& where);

}  // namespace visguide
