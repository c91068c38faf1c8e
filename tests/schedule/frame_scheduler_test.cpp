#include <gtest/gtest.h>

#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <mutex>
#include <set>
#include <thread>

#include "schedule/frame_scheduler.h"
#include "schedule/interrupt.h"

namespace yuz {

namespace {

// A frame source whose jobs record what happened to them.
struct Recorder : FrameSource {
    std::mutex mutex;
    std::condition_variable changed;
    std::vector<int> prepared, written;
    std::set<int> complete;
    int alive = 0, max_alive = 0;
    std::function<void(int)> on_render = [](int) {};
    int fail_frame = -1;

    struct Job : FrameJob {
        Recorder& r;
        int frame;
        Job(Recorder& rec, int f) : r(rec), frame(f) {
            std::lock_guard lock(r.mutex);
            r.max_alive = std::max(r.max_alive, ++r.alive);
        }
        ~Job() override {
            std::lock_guard lock(r.mutex);
            --r.alive;
        }
        void render(ProgressReporter& p, const std::atomic<bool>&) override {
            if (frame == r.fail_frame) throw std::runtime_error("muscle X: boom");
            r.on_render(frame);
            p.add_samples(10);
        }
        void write() override {
            std::lock_guard lock(r.mutex);
            r.written.push_back(frame);
        }
    };

    bool is_complete(int frame) override { return complete.count(frame) > 0; }
    std::shared_ptr<FrameJob> prepare(int frame) override {
        {
            std::lock_guard lock(mutex);
            prepared.push_back(frame);
        }
        changed.notify_all();
        return std::make_shared<Job>(*this, frame);
    }
};

ScheduleOptions frames(int n, int in_flight = 2) {
    ScheduleOptions o;
    for (int f = 1; f <= n; ++f) o.frames.push_back(f);
    o.threads = 2;
    o.frames_in_flight = in_flight;
    return o;
}

ProgressSummary run(Recorder& r, const ScheduleOptions& o) {
    std::FILE* sink = std::tmpfile();
    ProgressReporter progress(sink, false, static_cast<int>(o.frames.size()), 10);
    auto s = run_frames(r, o, progress);
    std::fclose(sink);
    return s;
}

}  // namespace

TEST(FrameScheduler, WritesEveryFrameInOrder) {
    clear_stop_request();
    Recorder r;
    auto s = run(r, frames(12));
    EXPECT_EQ(r.written, (std::vector<int>{1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12}));
    EXPECT_EQ(s.frames_rendered, 12);
    EXPECT_EQ(s.samples, 120u);
}

TEST(FrameScheduler, ResumeSkipsCompleteFramesWithoutPreparingThem) {
    clear_stop_request();
    Recorder r;
    r.complete = {2, 3, 7};
    auto o = frames(8);
    o.resume = true;
    auto s = run(r, o);
    EXPECT_EQ(r.written, (std::vector<int>{1, 4, 5, 6, 8}));
    EXPECT_EQ(r.prepared, (std::vector<int>{1, 4, 5, 6, 8}));
    EXPECT_EQ(s.frames_skipped, 3);
}

TEST(FrameScheduler, BoundsFramesInFlight) {
    clear_stop_request();
    Recorder r;
    r.on_render = [](int) { std::this_thread::sleep_for(std::chrono::milliseconds(5)); };
    run(r, frames(10, 2));
    EXPECT_LE(r.max_alive, 2);
    EXPECT_GE(r.max_alive, 1);
}

TEST(FrameScheduler, PreparesNextFrameWhileCurrentRenders) {
    clear_stop_request();
    Recorder r;
    bool overlapped = false;
    r.on_render = [&](int frame) {
        if (frame != 1) return;
        // Frame 1 renders until frame 2 has been prepared (or gives up after 5 s).
        std::unique_lock lock(r.mutex);
        overlapped = r.changed.wait_for(lock, std::chrono::seconds(5), [&] {
            return std::find(r.prepared.begin(), r.prepared.end(), 2) != r.prepared.end();
        });
    };
    run(r, frames(3, 2));
    EXPECT_TRUE(overlapped);
}

TEST(FrameScheduler, FirstStopFinishesFramesInFlightAndStartsNoMore) {
    clear_stop_request();
    Recorder r;
    r.on_render = [](int frame) {
        if (frame == 2) request_stop(StopRequest::FinishInFlight);
    };
    auto s = run(r, frames(20, 2));
    clear_stop_request();
    EXPECT_LT(r.written.size(), 20u);
    // Everything prepared was written: nothing was half done.
    EXPECT_EQ(r.written, r.prepared);
    EXPECT_EQ(s.frames_dropped, 0);
}

TEST(FrameScheduler, SecondStopDropsFramesInFlight) {
    clear_stop_request();
    Recorder r;
    r.on_render = [](int frame) {
        if (frame == 3) request_stop(StopRequest::DropInFlight);
    };
    auto s = run(r, frames(20, 2));
    clear_stop_request();
    EXPECT_EQ(std::count(r.written.begin(), r.written.end(), 3), 0);
    EXPECT_GE(s.frames_dropped, 1);
    EXPECT_EQ(r.written.size() + s.frames_dropped, r.prepared.size());
}

TEST(FrameScheduler, ErrorsNameTheFrame) {
    clear_stop_request();
    Recorder r;
    r.fail_frame = 4;
    try {
        run(r, frames(6));
        FAIL() << "expected an error";
    } catch (const std::exception& e) {
        EXPECT_STREQ(e.what(), "frame 4: muscle X: boom");
    }
}

}  // namespace yuz
