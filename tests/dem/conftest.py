"""Shared small scenes for the engine tests (kept small: the whole suite must stay fast)."""
import pytest

from micromacro.dem.prepare import random_packing


@pytest.fixture(scope="session")
def packing2d():
    """Relaxed random 2D packing: (x [200, 2], radius [200], L [2]) at area fraction 0.85."""
    return random_packing(200, 2, 0.85, seed=1)


@pytest.fixture(scope="session")
def packing3d():
    """Relaxed random 3D packing: (x [300, 3], radius [300], L [3]) at volume fraction 0.60."""
    return random_packing(300, 3, 0.60, seed=2, stages=6, steps=150)
