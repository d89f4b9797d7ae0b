"""The Python package's tests run against the build tree (PYTHONPATH=build/python, set by ctest)."""
import numpy as np
import pytest


@pytest.fixture
def rng():
    return np.random.default_rng(7)
