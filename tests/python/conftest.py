"""Shared fixtures of the Python tests: the source tree, the `pitch` binary (PITCH_BIN, set by
ctest), and the random-input seed (PITCH_TEST_SEED, printed so a failure replays).

The suite runs against the real Gymnasium and PettingZoo: the user's installed copies, or when
`import gymnasium` fails the sources in <project root>/../shared/pydeps (Gymnasium 1.3.0,
PettingZoo 1.26.1), put first on sys.path before pitch is imported. Neither found is an error,
not a skip: the conformance tests must run."""

import os
import random
import sys

import pytest

PYDEPS = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..",
                                       "..", "shared", "pydeps"))
#: What a subprocess needs on PYTHONPATH to import the same Gymnasium and PettingZoo.
EXTRA_PATHS = []
try:
    import gymnasium  # noqa: F401
    import pettingzoo  # noqa: F401
except ImportError:
    EXTRA_PATHS.append(PYDEPS)
    if not os.path.isdir(os.path.join(PYDEPS, "gymnasium")):
        raise ImportError(f"tests/python: neither an installed gymnasium/pettingzoo nor {PYDEPS}")
    sys.path.insert(0, PYDEPS)
    for name in [m for m in sys.modules if m.split(".")[0] in ("gymnasium", "pettingzoo")]:
        del sys.modules[name]
    import gymnasium  # noqa: F401,E402
    import pettingzoo  # noqa: F401,E402

import pitch  # noqa: E402
from pitch._build_info import SOURCE_DIR

_SEED = int(os.environ.get("PITCH_TEST_SEED", random.SystemRandom().randrange(1 << 31)))


def pytest_report_header(config):
    return (f"PITCH_TEST_SEED={_SEED} (set it to replay); pitch from "
            f"{os.path.dirname(pitch.__file__)}; gymnasium {gymnasium.__version__} from "
            f"{os.path.dirname(gymnasium.__file__)}; pettingzoo {pettingzoo.__version__}")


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
