"""pitch.spaces: Gymnasium's Discrete, MultiDiscrete and Box, with Gymnasium's names and
behaviour (contains, seeded sample, seed, shape, dtype, ==). When the gymnasium package is
importable these are gymnasium.spaces' own classes; pitch does not depend on it."""

import numpy as np

try:  # pragma: no cover - gymnasium is not installed on the build machine
    from gymnasium.spaces import Box, Discrete, MultiDiscrete, Space  # noqa: F401

    GYMNASIUM = True
except ImportError:
    GYMNASIUM = False

    class Space:
        """A space with its own numpy Generator (seed() restarts it)."""

        def __init__(self, shape, dtype, seed=None):
            self._shape = None if shape is None else tuple(shape)
            self.dtype = None if dtype is None else np.dtype(dtype)
            self._np_random = None
            if seed is not None:
                self.seed(seed)

        @property
        def shape(self):
            return self._shape

        @property
        def np_random(self):
            if self._np_random is None:
                self.seed()
            return self._np_random

        def seed(self, seed=None):
            """Restarts sample()'s random stream; returns [seed] as Gymnasium does."""
            self._np_random = np.random.default_rng(seed)
            return [seed]

        def __contains__(self, x):
            return self.contains(x)

    def _is_integer(x):
        if isinstance(x, (bool, np.bool_)):
            return False
        if isinstance(x, (int, np.integer)):
            return True
        return isinstance(x, np.ndarray) and x.shape == () and np.issubdtype(x.dtype, np.integer)

    class Discrete(Space):
        """{start, ..., start + n - 1}."""

        def __init__(self, n, seed=None, start=0):
            if not _is_integer(n) or int(n) <= 0:
                raise ValueError(f"Discrete: n must be a positive integer, got {n!r}")
            self.n = np.int64(n)
            self.start = np.int64(start)
            super().__init__((), np.int64, seed)

        def sample(self, mask=None):
            if mask is not None:
                mask = np.asarray(mask, dtype=np.int8)
                if mask.shape != (int(self.n),):
                    raise ValueError(f"sample: mask of shape {mask.shape}, expected ({self.n},)")
                valid = np.flatnonzero(mask)
                if valid.size == 0:
                    return self.start
                return self.start + np.int64(self.np_random.choice(valid))
            return self.start + np.int64(self.np_random.integers(self.n))

        def contains(self, x):
            if not _is_integer(x):
                return False
            return bool(self.start <= int(x) < self.start + self.n)

        def __repr__(self):
            return f"Discrete({self.n})" if self.start == 0 else f"Discrete({self.n}, start={self.start})"

        def __eq__(self, other):
            return isinstance(other, Discrete) and self.n == other.n and self.start == other.start

    class MultiDiscrete(Space):
        """A vector of Discrete(nvec[i]) values (the batched Discrete of a vector env)."""

        def __init__(self, nvec, dtype=np.int64, seed=None):
            self.nvec = np.array(nvec, dtype=dtype, copy=True)
            if self.nvec.size == 0 or np.any(self.nvec <= 0):
                raise ValueError("MultiDiscrete: nvec must be positive")
            super().__init__(self.nvec.shape, dtype, seed)

        def sample(self, mask=None):
            if mask is not None:
                raise NotImplementedError("MultiDiscrete.sample: masks are not supported")
            return (self.np_random.random(self.nvec.shape) * self.nvec).astype(self.dtype)

        def contains(self, x):
            if isinstance(x, (list, tuple)):
                x = np.array(x)
            if not isinstance(x, np.ndarray) or x.shape != self.shape:
                return False
            if not np.issubdtype(x.dtype, np.integer):
                return False
            return bool(np.all(x >= 0) and np.all(x < self.nvec))

        def __repr__(self):
            return f"MultiDiscrete({self.nvec})"

        def __eq__(self, other):
            return isinstance(other, MultiDiscrete) and np.array_equal(self.nvec, other.nvec)

    class Box(Space):
        """The box low <= x <= high of shape `shape` and dtype `dtype` (float32 by default)."""

        def __init__(self, low, high, shape=None, dtype=np.float32, seed=None):
            dtype = np.dtype(dtype)
            if shape is None:
                shape = np.broadcast(np.asarray(low), np.asarray(high)).shape
            shape = tuple(int(s) for s in shape)
            self.low = np.broadcast_to(np.asarray(low, dtype=dtype), shape).copy()
            self.high = np.broadcast_to(np.asarray(high, dtype=dtype), shape).copy()
            if np.any(self.low > self.high):
                raise ValueError("Box: low must not exceed high")
            super().__init__(shape, dtype, seed)

        def is_bounded(self, manner="both"):
            below = bool(np.all(np.isfinite(self.low)))
            above = bool(np.all(np.isfinite(self.high)))
            return {"both": below and above, "below": below, "above": above}[manner]

        def sample(self, mask=None):
            if mask is not None:
                raise NotImplementedError("Box.sample: masks are not supported")
            r = self.np_random
            if np.issubdtype(self.dtype, np.floating):
                low, high = self.low.astype(np.float64), self.high.astype(np.float64)
                out = np.empty(self.shape, dtype=np.float64)
                both = np.isfinite(low) & np.isfinite(high)
                out[both] = r.uniform(low[both], high[both])
                lo_only = np.isfinite(low) & ~np.isfinite(high)
                out[lo_only] = low[lo_only] + r.exponential(size=int(lo_only.sum()))
                hi_only = ~np.isfinite(low) & np.isfinite(high)
                out[hi_only] = high[hi_only] - r.exponential(size=int(hi_only.sum()))
                none = ~np.isfinite(low) & ~np.isfinite(high)
                out[none] = r.normal(size=int(none.sum()))
                return np.clip(out, low, high).astype(self.dtype)
            return r.integers(self.low, self.high, endpoint=True, size=self.shape).astype(self.dtype)

        def contains(self, x):
            if not isinstance(x, np.ndarray):
                try:
                    x = np.asarray(x, dtype=self.dtype)
                except (ValueError, TypeError):
                    return False
            if x.shape != self.shape or not np.can_cast(x.dtype, self.dtype):
                return False
            return bool(np.all(x >= self.low) and np.all(x <= self.high))

        def __repr__(self):
            return f"Box({self.low.min()}, {self.high.max()}, {self.shape}, {self.dtype})"

        def __eq__(self, other):
            return (isinstance(other, Box) and self.shape == other.shape
                    and self.dtype == other.dtype and np.array_equal(self.low, other.low)
                    and np.array_equal(self.high, other.high))
