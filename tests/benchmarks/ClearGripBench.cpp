// ClearGripBench: the clear-grip test for one grip (2 fingers, 4 x 8 mm at 0.25 mm/px, turned
// 30 deg) on a 1280 x 1024 mask with ~200 parts and noise. Target <= 20 us per grip after the
// once-per-image preparation, whose time is printed apart. Baseline beside it: the naive way,
// fillConvexPoly of each finger into a mask, countNonZero of the overlap and a full distance
// transform per grip.
#include <chrono>
#include <cstdio>
#include <ctime>
#include <opencv2/imgproc.hpp>
#include <random>
#include <vector>

#include "grasp/ClearGripImage.h"
#include "grasp/ClearGripTest.h"
#include "grasp/GraspFrames.h"

using namespace visguide;
using Clock = std::chrono::steady_clock;

namespace {

double usSince(Clock::time_point t0) {
    return std::chrono::duration<double, std::micro>(Clock::now() - t0).count();
}
// The machine is shared: this thread's CPU time is the figure that does not depend on the load.
double cpuUs() {
    timespec ts;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return ts.tv_sec * 1e6 + ts.tv_nsec * 1e-3;
}

std::vector<FingerQuad> gripQuads(const Eigen::Vector2d& c, double deg) {
    // Two 16 x 32 px windows 28 px either side of c along the closing direction.
    std::vector<FingerQuad> out;
    const Eigen::Vector2d ex = rotate2d(deg, {1, 0}), ey = rotate2d(deg, {0, 1});
    for (double side : {1.0, -1.0}) {
        const Eigen::Vector2d m = c + side * 36.0 * ey;
        const Eigen::Vector2d hx = 16.0 * ex, wy = 8.0 * ey;
        out.push_back({{m + hx + wy, m - hx + wy, m - hx - wy, m + hx - wy}});
    }
    return out;
}

}  // namespace

int main() {
    cv::Mat mask = cv::Mat::zeros(1024, 1280, CV_8U);
    std::mt19937 rng(1);
    std::uniform_int_distribution<int> U(0, 1279), V(0, 1023);
    for (int i = 0; i < 200; ++i)
        cv::ellipse(mask, {U(rng), V(rng)}, {20 + i % 30, 8 + i % 10}, i * 7.0, 0, 360,
                    cv::Scalar(255), cv::FILLED);
    for (int i = 0; i < 3000; ++i) mask.at<uchar>(V(rng), U(rng)) = 255;

    const int kPrepRuns = 10;
    auto t0 = Clock::now();
    double c0 = cpuUs();
    for (int i = 0; i < kPrepRuns - 1; ++i) ClearGripImage warm(mask, 0.25);
    const ClearGripImage image(mask, 0.25);
    const double prep_us = usSince(t0) / kPrepRuns, prep_cpu = (cpuUs() - c0) / kPrepRuns;

    // The same with the frame's levels, half the parts at half the frame's level (another
    // colour): each blob's level is read and the dim ones get a distance field of their own.
    cv::Mat levels;
    mask.convertTo(levels, CV_32F, 1.0 / 255);
    levels(cv::Rect(0, 0, 640, 1024)) *= 0.5;
    t0 = Clock::now();
    c0 = cpuUs();
    for (int i = 0; i < kPrepRuns; ++i) ClearGripImage warm(mask, cv::Mat(), 0.25, 0.3, levels);
    const double prep_levels_us = usSince(t0) / kPrepRuns;
    const double prep_levels_cpu = (cpuUs() - c0) / kPrepRuns;

    Grip grip;
    grip.fingers = {{4, 8}, {4, 8}};
    std::uniform_real_distribution<double> pu(60, 1220), pv(60, 964);
    std::vector<Eigen::Vector2d> centres;
    for (int i = 0; i < 2000; ++i) centres.emplace_back(pu(rng), pv(rng));

    int clear = 0;
    const int kRuns = 20000;
    t0 = Clock::now();
    c0 = cpuUs();
    for (int i = 0; i < kRuns; ++i) {
        const auto q = gripQuads(centres[i % centres.size()], 30.0 + i % 90);
        clear += clearGripTest(image, grip, q).clear ? 1 : 0;
    }
    const double grip_us = usSince(t0) / kRuns, grip_cpu = (cpuUs() - c0) / kRuns;

    // Baseline: per grip, rasterise the fingers, count the overlap, and a distance transform.
    int clear_naive = 0;
    const int kNaiveRuns = 40;
    c0 = cpuUs();
    cv::Mat finger_mask(mask.size(), CV_8U), overlap, not_fg = mask == 0, dist;
    t0 = Clock::now();
    for (int i = 0; i < kNaiveRuns; ++i) {
        bool ok = true;
        for (const FingerQuad& q : gripQuads(centres[i % centres.size()], 30.0 + i % 90)) {
            finger_mask.setTo(0);
            std::vector<cv::Point> pts;
            for (const auto& p : q.uv) pts.emplace_back(int(p.x() * 256), int(p.y() * 256));
            cv::fillConvexPoly(finger_mask, pts, cv::Scalar(255), cv::LINE_8, 8);
            cv::bitwise_and(finger_mask, mask, overlap);
            ok = ok && cv::countNonZero(overlap) == 0;
        }
        cv::distanceTransform(not_fg, dist, cv::DIST_L2, cv::DIST_MASK_PRECISE);
        clear_naive += ok;
    }
    const double naive_us = usSince(t0) / kNaiveRuns, naive_cpu = (cpuUs() - c0) / kNaiveRuns;

    std::printf(
        "ClearGripBench: 1280x1024 mask, 2 fingers of 16x32 px per grip "
        "(thread CPU time; wall time in brackets)\n");
    std::printf("  preparation (once per image): %10.1f us  [%10.1f]\n", prep_cpu, prep_us);
    std::printf("  the same with the parts' levels, half of them dim: %10.1f us  [%10.1f]\n",
                prep_levels_cpu, prep_levels_us);
    std::printf(
        "  clear-grip test per grip:     %10.2f us  [%10.2f]  (target <= 20 us; %d of %d "
        "clear)\n",
        grip_cpu, grip_us, clear, kRuns);
    std::printf(
        "  baseline per grip (fillConvexPoly + countNonZero + distanceTransform): "
        "%10.1f us  [%10.1f]  (%d of %d clear)\n",
        naive_cpu, naive_us, clear_naive, kNaiveRuns);
    std::printf("  speed-up over the baseline: %.0fx\n", naive_cpu / grip_cpu);
    return grip_cpu <= 20.0 ? 0 : 1;
}
