// pitch::sim: Box2D's profiling timer without the clock. Box2D 2.4.1 times every phase of every
// world step (b2World::Step fills b2Profile; b2TimeOfImpact adds to b2_toiTime) with b2Timer,
// which reads gettimeofday on every Reset and GetMilliseconds: about ten clock reads a physics
// step, whatever the build. pitch never reads those figures, and on a virtual machine a clock
// read can cost as much as the physics (README's speed table: the benchmarks' CPU time per
// decision about halves). This file defines b2Timer's three members itself, exported with the
// library's signatures, so that the dynamic linker binds libbox2d's own calls (made through its
// PLT) to these in every program and module that links pitch::sim: the timers read no clock and
// report 0 ms. Nothing in the physics depends on them (same trajectories bit for bit: the golden
// hashes of tests/sim and tests/python/test_box2d_timer.py). physics.cpp calls
// quiet_box2d_timers() so that the linker always takes this object out of the static library.
#pragma GCC visibility push(default)
#include <box2d/b2_timer.h>
#pragma GCC visibility pop

#include "sim/physics.h"

namespace pitch::sim::detail {

void quiet_box2d_timers() {}

}  // namespace pitch::sim::detail

b2Timer::b2Timer() {
  Reset();
}

void b2Timer::Reset() {
  m_start_sec = 0;
  m_start_usec = 0;
}

float b2Timer::GetMilliseconds() const {
  return 0.0f;
}
