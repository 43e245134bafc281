#pragma once
// Merge ids of the Studio's undo commands, in one place (Tiled's undocommands.h), so that a
// burst of edits to one thing (spinning the opening) is one undo step.
namespace visguide::ui {

enum CommandId {
    Cmd_ChangeGripper = 1,
    Cmd_TurnPart = 2,  // turns of one part in a row (keys, wheel)
};

}  // namespace visguide::ui
