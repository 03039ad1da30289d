// pitch Python module: Box2D's profiling timer without the clock. Box2D 2.4.1 times every phase
// of every world step (b2World::Step fills b2Profile; b2TimeOfImpact adds to b2_toiTime) with
// b2Timer, which reads gettimeofday on every Reset and GetMilliseconds: about ten clock reads a
// physics step, whatever the build. pitch never reads those figures, and on a virtual machine a
// clock read can cost more than the physics (docs/python.md, Speed: 45% of a continuous-mode
// VectorEnv's CPU time on the shared development machine). The extension defines b2Timer's
// three members itself, exported with the library's signatures, so that the dynamic linker
// binds libbox2d's own calls (made through its PLT) to these when the module is loaded: the
// timers then read no clock and report 0 ms. Nothing in the physics depends on them (same
// trajectories bit for bit: tests/python/test_box2d_timer.py). The pitch command line keeps the
// library's timers.
#pragma GCC visibility push(default)
#include <box2d/b2_timer.h>
#pragma GCC visibility pop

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
