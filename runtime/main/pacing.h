// pacing.h - frameRate() in a window: frames start on a fixed grid of deadlines.
//
// The old loop slept "period - time spent" after each frame, measured from that frame's
// start; every oversleep (the scheduler wakes us late, often by 0.1-1 ms, more on a loaded
// machine) was added to the period, so frameRate(60) ran at 57-59 fps and the error
// accumulated. Here each deadline is the previous deadline + period, independent of when we
// woke: a late wake-up shortens the next wait instead of shifting every later frame. We
// sleep until 1 ms before the deadline and spin the rest (sleep's wake-up is late, the spin
// is not; at most 1 ms of CPU a frame, 6% of a core at 60 fps). Measured against a
// yield() spin and no spin in tests/bench/latency.sh runs: the plain spin kept 60.0 fps
// best on a loaded 2-core machine. A frame that ends more than one period late (a slow draw(), a stall)
// restarts the grid at now, so there is no burst of catch-up frames: Processing drops frames
// too.
#pragma once
#include <chrono>
#include <thread>

namespace p3d {

using PaceClock = std::chrono::steady_clock;

// The deadline after `previous` for a frame that ends at `now`: previous + period, unless
// that is already a whole period in the past (then now).
inline PaceClock::time_point nextDeadline(PaceClock::time_point previous, PaceClock::time_point now,
                                          PaceClock::duration period) {
  PaceClock::time_point next = previous + period;
  return next + period < now ? now : next;
}

class FramePacer {
 public:
  // Waits until the next frame may start. `periodMs` may change between calls (frameRate()).
  void wait(double periodMs) {
    const auto period = std::chrono::duration_cast<PaceClock::duration>(
        std::chrono::duration<double, std::milli>(periodMs > 0 ? periodMs : 0));
    PaceClock::time_point now = PaceClock::now();
    if (!started_) {  // the grid starts at the end of the first frame
      deadline_ = now;
      started_ = true;
    }
    deadline_ = nextDeadline(deadline_, now, period);
    const auto early = std::chrono::milliseconds(1);
    if (deadline_ - now > early) std::this_thread::sleep_until(deadline_ - early);
    while (PaceClock::now() < deadline_) {
    }  // a plain spin: yield() on a busy machine can hand the CPU away for a whole time slice
  }

 private:
  PaceClock::time_point deadline_;
  bool started_ = false;
};

}  // namespace p3d
