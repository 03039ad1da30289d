"""Box2D's profiling timers inside the module read no clock (sim/box2d_timer.cpp):
libbox2d's own calls bind to the extension's b2Timer, so b2TimeOfImpact's running total of its
timings stays 0 while it is called; and the physics is unchanged: pitch.train's metrics.csv is
byte-identical to the `pitch` command line's, whose Box2D keeps its timers
(test_train.py::test_cli_and_python_write_identical_runs, on ball finding, cliff walking and shooting)."""

import ctypes

import numpy as np

import pitch


def test_box2d_timers_read_no_clock():
    box2d = ctypes.CDLL("libbox2d.so.2")  # the library the extension loaded (same soname)
    calls = ctypes.c_int.in_dll(box2d, "b2_toiCalls")
    toi_ms = ctypes.c_float.in_dll(box2d, "b2_toiTime")
    before = calls.value
    # The ball is a bullet: robot-ball and ball-wall contacts go through b2TimeOfImpact.
    venv = pitch.VectorEnv("ShootVsKeeper", num_envs=8, mode="continuous", seed=3,
                           experiment__max_decisions=300)
    venv.reset(seed=3)
    rng = np.random.default_rng(3)
    for _ in range(300):
        venv.step(rng.uniform(-1, 1, (8, 2)).astype(np.float32))
    assert calls.value > before  # the library did time its time-of-impact calls...
    assert toi_ms.value == 0.0  # ...with the extension's timers
