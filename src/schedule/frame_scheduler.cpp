#include "schedule/frame_scheduler.h"

#include <fmt/core.h>
#include <tbb/parallel_pipeline.h>
#include <tbb/task_arena.h>

#include <chrono>
#include <stdexcept>

#include "core/error.h"
#include "schedule/interrupt.h"

namespace yuz {

namespace {

struct InFlight {
    int frame = 0;
    std::shared_ptr<FrameJob> job;
    std::chrono::steady_clock::time_point start;
};

// Runs f, turning any failure into an error that names the frame.
template <typename F>
auto with_frame_context(int frame, F&& f) -> decltype(f()) {
    try {
        return f();
    } catch (const InputError& e) {
        throw InputError(e.loc(), fmt::format("frame {}: {}", frame, e.message()));
    } catch (const std::exception& e) {
        throw std::runtime_error(fmt::format("frame {}: {}", frame, e.what()));
    }
}

}  // namespace

ProgressSummary run_frames(FrameSource& source, const ScheduleOptions& options,
                           ProgressReporter& progress) {
    const int threads = options.threads > 0 ? options.threads : tbb::this_task_arena::max_concurrency();
    const int in_flight = std::max(1, options.frames_in_flight);
    std::atomic<bool> cancel{false};
    std::size_t next = 0;

    tbb::task_arena arena(threads);
    arena.execute([&] {
        tbb::parallel_pipeline(
            static_cast<std::size_t>(in_flight),
            tbb::make_filter<void, std::shared_ptr<InFlight>>(
                tbb::filter_mode::serial_in_order,
                [&](tbb::flow_control& fc) -> std::shared_ptr<InFlight> {
                    while (true) {
                        if (next >= options.frames.size() || stop_requested() != StopRequest::None) {
                            fc.stop();
                            return nullptr;
                        }
                        const int frame = options.frames[next++];
                        if (options.resume &&
                            with_frame_context(frame, [&] { return source.is_complete(frame); })) {
                            progress.frame_skipped(frame);
                            continue;
                        }
                        auto item = std::make_shared<InFlight>();
                        item->frame = frame;
                        item->start = std::chrono::steady_clock::now();
                        item->job = with_frame_context(frame, [&] { return source.prepare(frame); });
                        return item;
                    }
                }) &
                tbb::make_filter<std::shared_ptr<InFlight>, std::shared_ptr<InFlight>>(
                    tbb::filter_mode::parallel,
                    [&](std::shared_ptr<InFlight> item) {
                        progress.frame_started(item->frame);
                        if (stop_requested() == StopRequest::DropInFlight) cancel = true;
                        with_frame_context(item->frame, [&] { item->job->render(progress, cancel); });
                        return item;
                    }) &
                tbb::make_filter<std::shared_ptr<InFlight>, void>(
                    tbb::filter_mode::serial_in_order, [&](std::shared_ptr<InFlight> item) {
                        if (cancel || stop_requested() == StopRequest::DropInFlight) {
                            cancel = true;
                            progress.frame_dropped(item->frame);
                            return;
                        }
                        with_frame_context(item->frame, [&] { item->job->write(); });
                        const double seconds = std::chrono::duration<double>(
                                                   std::chrono::steady_clock::now() - item->start)
                                                   .count();
                        progress.frame_finished(item->frame, seconds, item->job->bad_samples());
                    }));
    });
    return progress.finish();
}

}  // namespace yuz
