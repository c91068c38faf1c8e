#pragma once
// Ctrl-C for overnight renders. The first SIGINT/SIGTERM asks the scheduler to start no new
// frame and finish those in flight; a second one asks it to drop the frames in flight (they are
// never written, so no half-written file appears: writes are atomic anyway).

namespace yuz {

enum class StopRequest { None, FinishInFlight, DropInFlight };

// Installs the handlers for the lifetime of the object and restores the old ones after.
class InterruptGuard {
public:
    InterruptGuard();
    ~InterruptGuard();
    InterruptGuard(const InterruptGuard&) = delete;
    InterruptGuard& operator=(const InterruptGuard&) = delete;
};

StopRequest stop_requested();
// For tests and for callers that stop a render themselves.
void request_stop(StopRequest request);
void clear_stop_request();

}  // namespace yuz
