"""Every compiled coarse-graining kernel against the slow, obvious code of tests/naive_cg.py."""
import numba
import numpy as np
import pytest

from micromacro.cg import kernels as K
from tests import naive_cg as naive

NAMES = ["gaussian", "lucy", "heaviside"]


@pytest.mark.parametrize("name", NAMES)
def test_value_cumulative_segment_match_naive(name):
    kind, w = K.KERNELS[name], 0.7
    rng = np.random.default_rng(1)
    for u in np.concatenate((rng.uniform(-3, 3, 25), [0.0, 0.35, -0.35, 2.1, -2.1])):
        assert K.value(kind, u, w) == pytest.approx(naive.kernel(name, u, w), rel=1e-12, abs=1e-14)
        assert K.cumulative(kind, u, w) == pytest.approx(naive.cumulative(name, u, w), abs=1e-11)
    for u0, du in zip(rng.uniform(-3, 3, 25), rng.uniform(-2, 2, 25)):
        assert K.segment(kind, u0, du, w) == pytest.approx(naive.line_integral(name, u0, du, w), abs=1e-10)
    # a branch shorter than SMALL_DY * w takes the midpoint value
    assert K.segment(kind, 0.2, 1e-7, w) == pytest.approx(naive.kernel(name, 0.2, w), rel=1e-6)


@pytest.mark.parametrize("name", NAMES)
def test_kernels_normalised(name):
    kind, w = K.KERNELS[name], 0.4
    assert K.cumulative(kind, -10.0, w) == 0.0
    assert K.cumulative(kind, 10.0, w) == pytest.approx(1.0, abs=1e-15)
    assert K.support(kind, w) == naive.reach(name, w)


def _inputs(seed, n=40, q=3):
    rng = np.random.default_rng(seed)
    return rng, rng.uniform(0.0, 5.0, n), rng.normal(size=(n, q)), np.sort(rng.uniform(-0.5, 5.5, 23))


@pytest.mark.parametrize("name", NAMES)
@pytest.mark.parametrize("period", [0.0, 5.0])
def test_deposit_points_1d(name, period):
    rng, pos, vals, grid = _inputs(2)
    shift = rng.normal(size=vals.shape)
    got = K.deposit_points_1d(pos, vals, shift, grid, K.KERNELS[name], 0.6, period)
    want = naive.deposit_points_1d(pos, vals, shift, grid, name, 0.6, period)
    np.testing.assert_allclose(got, want, rtol=1e-12, atol=1e-12)


@pytest.mark.parametrize("name", NAMES)
@pytest.mark.parametrize("period", [0.0, 5.0])
def test_deposit_segments_1d(name, period):
    rng, start, vals, grid = _inputs(3, n=25)
    delta = rng.uniform(-1.5, 1.5, start.size)
    delta[0] = 0.0
    got = K.deposit_segments_1d(start, delta, vals, grid, K.KERNELS[name], 0.6, period)
    want = naive.deposit_segments_1d(start, delta, vals, grid, name, 0.6, period)
    np.testing.assert_allclose(got, want, rtol=1e-9, atol=1e-10)


@pytest.mark.parametrize("name", NAMES)
def test_deposit_points_2d(name):
    rng, r, vals, rgrid = _inputs(4, n=20)
    z = rng.uniform(0.0, 3.0, r.size)
    zgrid = np.linspace(-0.5, 3.5, 9)
    got = K.deposit_points_2d(r, z, vals, rgrid, zgrid, K.KERNELS[name], 0.6)
    want = naive.deposit_points_2d(r, z, vals, rgrid, zgrid, name, 0.6)
    np.testing.assert_allclose(got, want, rtol=1e-12, atol=1e-12)


@pytest.mark.parametrize("name", NAMES)
def test_deposit_segments_axisym(name):
    rng = np.random.default_rng(5)
    start = np.column_stack((rng.uniform(1, 3, 12), rng.uniform(-1, 1, 12), rng.uniform(0, 2, 12)))
    vec = rng.normal(size=(12, 3)) * 0.4
    tensor = rng.normal(size=(12, 3, 3))
    rgrid, zgrid = np.linspace(0.5, 3.5, 9), np.linspace(-0.5, 2.5, 8)
    nodes, weights = np.polynomial.legendre.leggauss(3)
    got = K.deposit_segments_axisym(start, vec, tensor, rgrid, zgrid, K.KERNELS[name], 0.5,
                                    (nodes + 1) / 2, weights / 2)
    want = naive.deposit_segments_axisym(start, vec, tensor, rgrid, zgrid, name, 0.5, 3)
    np.testing.assert_allclose(got, want, rtol=1e-11, atol=1e-12)


def test_deposits_identical_for_any_thread_count():
    """Fixed chunks merged in order: bitwise the same result on 1 and 2 threads."""
    _, pos, vals, grid = _inputs(6, n=500)
    results = []
    for threads in (1, min(2, numba.config.NUMBA_NUM_THREADS)):
        numba.set_num_threads(threads)
        results.append(K.deposit_segments_1d(pos, vals[:, 0] - 0.5, vals, grid, K.GAUSSIAN, 0.3, 5.0))
    numba.set_num_threads(numba.config.NUMBA_NUM_THREADS)
    assert np.array_equal(results[0], results[1])
