#include "schedule/progress.h"

#include <fmt/core.h>
#include <unistd.h>

#include <algorithm>

namespace yuz {

namespace {
std::string clock_text(double seconds) {
    if (!(seconds >= 0) || seconds > 1e7) return "--:--:--";
    const auto s = static_cast<long>(seconds + 0.5);
    return fmt::format("{:02}:{:02}:{:02}", s / 3600, (s / 60) % 60, s % 60);
}
}  // namespace

ProgressReporter::ProgressReporter(std::FILE* out, bool terminal, int frames_total,
                                   std::uint64_t samples_per_frame)
    : out_(out),
      terminal_(terminal),
      total_(frames_total),
      samples_per_frame_(samples_per_frame),
      start_(std::chrono::steady_clock::now()) {}

bool ProgressReporter::is_terminal(std::FILE* f) { return ::isatty(::fileno(f)) == 1; }

double ProgressReporter::elapsed() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void ProgressReporter::frame_skipped(int frame) {
    std::lock_guard lock(mutex_);
    ++skipped_;
    if (!terminal_) fmt::print(out_, "frame {}: complete already, skipped\n", frame);
    draw_locked(true);
}

void ProgressReporter::frame_started(int frame) {
    std::lock_guard lock(mutex_);
    current_ = frame;
    draw_locked(false);
}

void ProgressReporter::frame_finished(int frame, double seconds, std::uint64_t bad_samples) {
    std::lock_guard lock(mutex_);
    ++done_;
    bad_samples_ += bad_samples;
    if (!terminal_) {
        fmt::print(out_, "frame {}: rendered in {:.2f} s ({}/{}){}\n", frame, seconds,
                   done_ + skipped_, total_,
                   bad_samples ? fmt::format(", {} bad samples dropped", bad_samples) : "");
        std::fflush(out_);
    }
    draw_locked(true);
}

void ProgressReporter::frame_dropped(int frame) {
    std::lock_guard lock(mutex_);
    ++dropped_;
    if (!terminal_) fmt::print(out_, "frame {}: interrupted, not written\n", frame);
    draw_locked(true);
}

void ProgressReporter::tick() {
    std::lock_guard lock(mutex_);
    draw_locked(false);
}

void ProgressReporter::draw_locked(bool force) {
    if (!terminal_) return;
    const auto now = std::chrono::steady_clock::now();
    if (!force && now - last_draw_ < std::chrono::milliseconds(200)) return;
    last_draw_ = now;
    const double t = elapsed();
    const std::uint64_t samples = samples_.load(std::memory_order_relaxed);
    const double expected = double(samples_per_frame_) * std::max(0, total_ - skipped_);
    const double fraction = expected > 0 ? std::min(1.0, samples / expected) : 1.0;
    const double eta = fraction > 0 ? t * (1 - fraction) / fraction : -1;
    constexpr int width = 30;
    const int filled = static_cast<int>(fraction * width);
    fmt::print(out_, "\r[{}{}] {:5.1f}%  frame {} ({}/{})  elapsed {}  ETA {}  {:.2f} Msamples/s ",
               std::string(filled, '#'), std::string(width - filled, '.'), fraction * 100,
               current_, done_ + skipped_, total_, clock_text(t), clock_text(eta),
               t > 0 ? samples / t * 1e-6 : 0.0);
    std::fflush(out_);
}

ProgressSummary ProgressReporter::finish() {
    std::lock_guard lock(mutex_);
    if (terminal_) {
        draw_locked(true);
        fmt::print(out_, "\n");
    }
    return {done_, skipped_, dropped_, elapsed(), samples_.load(), bad_samples_};
}

std::string ProgressReporter::summary_line(const ProgressSummary& s) const {
    return fmt::format(
        "{} frames rendered, {} skipped (complete), {} interrupted; {} in all, {:.2f} Msamples/s{}",
        s.frames_rendered, s.frames_skipped, s.frames_dropped, clock_text(s.seconds),
        s.seconds > 0 ? s.samples / s.seconds * 1e-6 : 0.0,
        s.bad_samples ? fmt::format("; {} bad samples dropped", s.bad_samples) : "");
}

}  // namespace yuz
