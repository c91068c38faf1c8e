#pragma once
// The frame scheduler: spreads a clip's frames across cores with TBB. Each frame is a job of
// three steps: prepare (pose the head, build the BVH), render (tiles in parallel, inside the
// job), write (atomically). A pipeline overlaps the next frame's prepare with the current
// frame's render, and at most `frames_in_flight` frames exist at once, so memory stays bounded
// however long the clip. Frames never share random state, so which thread renders what cannot
// change a pixel.

#include <atomic>
#include <cstdint>
#include <memory>
#include <vector>

#include "schedule/progress.h"

namespace yuz {

class FrameJob {
public:
    virtual ~FrameJob() = default;
    // Renders the frame; polls `cancel` between tiles and may return early once it is set.
    virtual void render(ProgressReporter& progress, const std::atomic<bool>& cancel) = 0;
    // Writes the frame's files (each atomically). Not called for a dropped frame.
    virtual void write() = 0;
    virtual std::uint64_t bad_samples() const { return 0; }
};

class FrameSource {
public:
    virtual ~FrameSource() = default;
    // For --resume: are this frame's files all present and valid (checked, not assumed)?
    virtual bool is_complete(int frame) = 0;
    // Poses and builds the frame's scene. Runs overlapped with the previous frame's render.
    virtual std::shared_ptr<FrameJob> prepare(int frame) = 0;
};

struct ScheduleOptions {
    std::vector<int> frames;   // in the order to render
    int threads = 0;           // 0: all cores
    int frames_in_flight = 2;  // bound on frames alive at once (>= 1)
    bool resume = false;       // skip frames whose files are complete
};

// Renders the frames; an error in any frame stops the run and is rethrown as
// "frame N: <message>". Ctrl-C (schedule/interrupt.h) stops cleanly: see InterruptGuard.
ProgressSummary run_frames(FrameSource& source, const ScheduleOptions& options,
                           ProgressReporter& progress);

}  // namespace yuz
