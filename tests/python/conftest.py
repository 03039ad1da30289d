"""Shared fixtures of the Python tests: the source tree, the `pitch` binary (PITCH_BIN, set by
ctest), and the random-input seed (PITCH_TEST_SEED, printed so a failure replays)."""

import os
import random

import pytest

import pitch
from pitch._build_info import SOURCE_DIR

_SEED = int(os.environ.get("PITCH_TEST_SEED", random.SystemRandom().randrange(1 << 31)))


def pytest_report_header(config):
    return f"PITCH_TEST_SEED={_SEED} (set it to replay); pitch from {os.path.dirname(pitch.__file__)}"


@pytest.fixture
def test_seed():
    """The seed of this run's random inputs (printed in the header and on failure)."""
    print(f"PITCH_TEST_SEED={_SEED}")
    return _SEED


@pytest.fixture
def source_dir():
    return SOURCE_DIR


def world(rel):
    """A shipped world file's path."""
    return os.path.join(SOURCE_DIR, "worlds", rel)


@pytest.fixture
def pitch_bin():
    path = os.environ.get("PITCH_BIN")
    if not path:
        pytest.skip("PITCH_BIN not set (ctest sets it)")
    return path
