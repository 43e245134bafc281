// CellBench: how much faster than real time the conveyor cell simulates (issue 6 target: >= 20x
// on one core for a 500-part run) on the sample cell or a cell file, beside a baseline taking
// images every half field of view. Prints wall-clock and processor-time figures: on a machine
// shared with other jobs the processor time is the one that measures this code.
#include <cstdio>
#include <cstdlib>

#include "cell/PickingCell.h"
#include "cell/SampleCell.h"
#include "cellfile/CellFile.h"
#include "cellfile/SampleCellDescription.h"

using namespace visguide;

namespace {
void print(const char* what, const RunReport& r) {
    std::printf(
        "%-34s parts %4d  picked %4d  collisions %d  images %4d  sim %7.1f s  wall %6.1f s"
        "  cpu %6.1f s  speed-up %5.1fx wall, %5.1fx cpu\n",
        what, r.parts, r.picked, r.collisions, r.images, r.sim_time_s, r.wall_time_s, r.cpu_time_s,
        r.sim_speedup, r.sim_speedup_cpu);
    // Per image taken (empty-belt images included), wall clock: vision = find + clear-grip.
    const double per_image_s = r.images ? r.wall_time_s * 1000.0 / r.images : 0;
    std::printf(
        "%-34s per image: vision %6.1f ms (find %6.1f, clear-grip %5.2f), render %5.1f,"
        " rest %5.1f ms; %d of %d images had parts\n",
        "", r.vision_ms_per_image, r.find_ms_per_image, r.clear_grip_ms_per_image,
        r.render_ms_per_image, per_image_s - r.vision_ms_per_image - r.render_ms_per_image,
        r.images_processed, r.images);
    // What the run would take with vision (ObjectFinder) costing nothing: this code's share.
    const double wall_without_find = r.wall_time_s - r.find_ms_per_image * r.images / 1000.0;
    std::printf(
        "%-34s speed-up without ObjectFinder's time: %5.1fx; with it at 25 ms/image:"
        " %5.1fx\n",
        "", wall_without_find > 0 ? r.sim_time_s / wall_without_find : 0,
        r.sim_time_s / (wall_without_find + 0.025 * r.images_processed));
}
}  // namespace

int main(int argc, char** argv) {
    const int parts = argc > 1 ? std::atoi(argv[1]) : 500;
    if (argc > 3 || parts < 1) {
        std::fprintf(stderr,
                     "usage: CellBench [PARTS [CELL.json]]   (default 500 parts on the sample "
                     "cell, samples/cell/cell.json)\n");
        return 2;
    }
    CellDescription description = sampleCellDescription();
    if (argc > 2) {
        try {
            description = CellFile::load(argv[2]);
        } catch (const CellFileError& e) {
            std::fprintf(stderr, "CellBench: %s\n", e.what());
            return 2;
        }
    }
    const SampleCell cell = SampleCell::build(description, {"COIN", "TE", "LIG"});
    PickingCellConfig cfg;
    cfg.parts = parts;
    cfg.seed = 1;
    const RunReport r = PickingCell(cell, cfg).run();
    print("run (images every 180 mm)", r);
    PickingCellConfig base = cfg;
    base.parts = std::max(1, parts / 5);
    base.trigger_mm = 128;
    const RunReport b = PickingCell(cell, base).run();
    print("baseline (images every 128 mm)", b);
    std::printf("target: >= 20x real time for 500 parts: %s (cpu %.1fx, wall %.1fx)\n",
                r.sim_speedup_cpu >= 20 ? "met by processor time" : "NOT met", r.sim_speedup_cpu,
                r.sim_speedup);
    return 0;
}
