#pragma once
// Progress of a clip render: a one-line bar redrawn in place on a terminal, plain log lines
// (one per finished frame) when the output is a file or pipe, and a summary at the end.

#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <mutex>
#include <string>

namespace yuz {

struct ProgressSummary {
    int frames_rendered = 0;
    int frames_skipped = 0;   // already complete (resume)
    int frames_dropped = 0;   // interrupted
    double seconds = 0;
    std::uint64_t samples = 0;
    std::uint64_t bad_samples = 0;
};

class ProgressReporter {
public:
    // `out` is where lines go; `terminal` selects the redrawn bar (see is_terminal()).
    ProgressReporter(std::FILE* out, bool terminal, int frames_total, std::uint64_t samples_per_frame);

    static bool is_terminal(std::FILE* f);

    void frame_skipped(int frame);
    void frame_started(int frame);
    // Called by render threads as samples finish (cheap: one atomic add).
    void add_samples(std::uint64_t n) { samples_.fetch_add(n, std::memory_order_relaxed); }
    void frame_finished(int frame, double seconds, std::uint64_t bad_samples);
    void frame_dropped(int frame);
    // Redraws the bar if it is due (called from time to time by the scheduler).
    void tick();

    ProgressSummary finish();
    std::string summary_line(const ProgressSummary& s) const;

private:
    void draw_locked(bool force);
    double elapsed() const;

    std::FILE* out_;
    bool terminal_;
    int total_;
    std::uint64_t samples_per_frame_;
    std::chrono::steady_clock::time_point start_;
    std::chrono::steady_clock::time_point last_draw_{};
    std::atomic<std::uint64_t> samples_{0};
    std::mutex mutex_;
    int done_ = 0, skipped_ = 0, dropped_ = 0, current_ = -1;
    std::uint64_t bad_samples_ = 0;
};

}  // namespace yuz
