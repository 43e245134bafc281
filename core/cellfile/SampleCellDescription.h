#pragma once
// The built-in sample cell: samples/cell/cell.json's text, compiled in by CMake (configure_file
// of SampleCellText.cpp.in) and read by CellFile like any cell file. Compiled in rather than
// read at run time so that `visguide run`, the --tool/--robot defaults and the Studio work from
// an installed binary with no samples folder, while the file stays the one place its values
// are written (editing cell.json re-runs CMake and rebuilds this).
#include <string>

#include "cellfile/CellDescription.h"

namespace visguide {

// Parsed once; a broken cell.json fails the build's tests (CellFileTest), not a user's run.
const CellDescription& sampleCellDescription();
// The compiled-in text, as cell.json held it at build time.
const std::string& sampleCellText();

}  // namespace visguide
