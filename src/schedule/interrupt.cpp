#include "schedule/interrupt.h"

#include <atomic>
#include <csignal>

namespace yuz {

namespace {
// A signal handler can only touch lock-free atomics: this is the one piece of global state,
// by necessity (signals are process-wide).
std::atomic<int> g_stop{0};
static_assert(std::atomic<int>::is_always_lock_free);

using Handler = void (*)(int);
Handler g_old_int = SIG_DFL;
Handler g_old_term = SIG_DFL;

extern "C" void on_signal(int) {
    int current = g_stop.load();
    g_stop.store(current == 0 ? 1 : 2);
}
}  // namespace

InterruptGuard::InterruptGuard() {
    g_old_int = std::signal(SIGINT, on_signal);
    g_old_term = std::signal(SIGTERM, on_signal);
}

InterruptGuard::~InterruptGuard() {
    std::signal(SIGINT, g_old_int);
    std::signal(SIGTERM, g_old_term);
}

StopRequest stop_requested() {
    switch (g_stop.load()) {
        case 0: return StopRequest::None;
        case 1: return StopRequest::FinishInFlight;
        default: return StopRequest::DropInFlight;
    }
}

void request_stop(StopRequest request) { g_stop.store(static_cast<int>(request)); }
void clear_stop_request() { g_stop.store(0); }

}  // namespace yuz
