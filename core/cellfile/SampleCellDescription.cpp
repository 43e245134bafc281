#include "cellfile/SampleCellDescription.h"

#include "cellfile/CellFile.h"

namespace visguide {

const CellDescription& sampleCellDescription() {
    static const CellDescription cell =
        CellFile::fromText(sampleCellText(), "samples/cell/cell.json (built in)");
    return cell;
}

}  // namespace visguide
