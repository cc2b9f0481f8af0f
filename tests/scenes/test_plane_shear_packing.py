"""Packing generation (micromacro.packing): size laws, non-overlapping placement, walls, compression."""
import numpy as np
import pytest

from micromacro import packing
from micromacro.dem import ContactModel


def _min_gap(x, diameters, group, width):
    """Smallest surface distance over all pairs not glued to the same wall (minimum image in x)."""
    dx = x[:, None, :] - x[None, :, :]
    dx[..., 0] -= width * np.round(dx[..., 0] / width)
    dist = np.hypot(dx[..., 0], dx[..., 1]) - 0.5 * (diameters[:, None] + diameters[None, :])
    same_wall = (group[:, None] == group[None, :]) & (group[:, None] >= 0)
    return dist[np.triu_indices(len(x), 1)][~same_wall[np.triu_indices(len(x), 1)]].min()


@pytest.mark.parametrize("law", [packing.SizeLaw.polydisperse(1e-3, 0.2), packing.SizeLaw.equal_area(1e-3, 2.0)])
def test_size_law_moments_match_samples(law):
    d = law.draw(np.random.default_rng(1), 400_000)
    assert law.lo <= d.min() and d.max() <= law.hi
    assert np.mean(d) == pytest.approx(law.mean_diameter(), rel=2e-3)
    assert np.mean(d**2) == pytest.approx(law.mean_square_diameter(), rel=3e-3)
    assert np.mean(np.pi * d**2 / 4) == pytest.approx(law.mean_area(), rel=3e-3)
    if law.kind == "equal_area":  # equal total area per diameter class: the area-weighted histogram is flat
        assert law.hi == pytest.approx(2 * law.lo)
        assert law.hi == pytest.approx(1e-3 / np.log(2))  # D_max = 2 D_min = d/ln 2 (seed 004 §2.2)
        assert d.mean() == pytest.approx(1e-3, rel=2e-3)
        area, _ = np.histogram(d, bins=10, range=(law.lo, law.hi), weights=d**2)
        assert area.std() / area.mean() < 0.03
    else:
        counts, _ = np.histogram(d, bins=10, range=(law.lo, law.hi))
        assert counts.std() / counts.mean() < 0.03


@pytest.mark.parametrize("periodic_y", [True, False])
def test_random_placement_has_no_overlap(periodic_y):
    """Periodic box: no overlap under the minimum image; a band: every disk inside it too."""
    rng = np.random.default_rng(2)
    radius = packing.SizeLaw.equal_area(1.0).draw(rng, 150) / 2
    length = np.array([20.0, 15.0])
    x = packing.random_placement(rng, radius, length, periodic_y=periodic_y)
    sep = x[:, None] - x[None]
    sep[..., 0] -= length[0] * np.round(sep[..., 0] / length[0])
    if periodic_y:
        sep[..., 1] -= length[1] * np.round(sep[..., 1] / length[1])
    else:
        assert np.all(x[:, 1] >= radius) and np.all(x[:, 1] <= length[1] - radius)
    gap = np.hypot(sep[..., 0], sep[..., 1]) - (radius[:, None] + radius[None])
    assert gap[np.triu_indices(len(x), 1)].min() >= 0
    with pytest.raises(RuntimeError, match="no room"):
        packing.random_placement(rng, radius, length / 3, periodic_y=periodic_y, max_tries=50)


def test_random_placement_keeps_no_lattice_order():
    """The start has no preferred bond direction: the sixfold harmonic of the near-neighbour
    directions is at the noise level (a triangular lattice gives |<exp(6i theta)>| = 1)."""
    rng = np.random.default_rng(4)
    radius = packing.SizeLaw.polydisperse(1.0, 0.2).draw(rng, 600) / 2
    length = np.array([40.0, 30.0])
    x = packing.random_placement(rng, radius, length)
    sep = x[:, None] - x[None]
    sep -= length * np.round(sep / length)
    dist = np.hypot(sep[..., 0], sep[..., 1])
    i, j = np.nonzero(np.triu(dist < 1.5 * (radius[:, None] + radius[None]), 1))
    theta = np.arctan2(sep[i, j, 1], sep[i, j, 0])
    assert abs(np.mean(np.exp(6j * theta))) < 4 / np.sqrt(len(theta))


def test_size_law_rejects_bad_input():
    with pytest.raises(ValueError, match="size law"):
        packing.SizeLaw("volume", 1.0, 2.0)
    with pytest.raises(ValueError, match="lo <= hi"):
        packing.SizeLaw("diameter", 2.0, 1.0)


def test_loose_cell_has_no_overlap_and_layers_in_order():
    rng = np.random.default_rng(3)
    law = packing.SizeLaw.polydisperse(1e-3, 0.2)
    width = 20e-3
    state = packing.loose_cell(rng, law.draw(rng, 150), width, packing.BondedRow(1e-3), packing.BondedRow(1e-3))
    assert _min_gap(state.x, 2 * state.radius, state.group, width) > 0
    y = state.x[:, 1]
    free, bottom, top = state.group < 0, state.group == packing.BOTTOM, state.group == packing.TOP
    assert free.sum() == 150 and y[bottom].max() < y[free].min() and y[free].max() < y[top].min()
    assert state.omega.shape == (len(y), 1)
    assert np.allclose(2 * state.radius[bottom], 1e-3) and bottom.sum() == 20
    # the free band holds the grains at the requested solid fraction 0.5
    band = (y[top].min() - 0.5e-3) - (y[bottom].max() + 0.5e-3)
    assert np.sum(np.pi * state.radius[free] ** 2) / (width * band) == pytest.approx(0.5, rel=0.05)


def test_glue_bands_makes_walls_of_the_top_and_bottom_layers():
    rng = np.random.default_rng(6)
    radius = packing.SizeLaw.equal_area(1e-3).draw(rng, 100) / 2
    length = np.array([15e-3, 12e-3])
    x = packing.random_placement(rng, radius, length)
    state = packing.glue_bands(x, radius, length, 3e-3, 2210.0)
    y = state.x[:, 1]
    assert np.all(y[state.group == packing.BOTTOM] < 3e-3) and np.all(y[state.group == packing.TOP] >= 9e-3)
    assert np.all(state.group[(y >= 3e-3) & (y < 9e-3)] == -1)
    assert list(state.periodic) == [True, False] and state.omega.shape == (100, 0)
    assert state.mass == pytest.approx(2210.0 * np.pi * radius**2)


def test_bonded_row_needs_whole_diameters():
    with pytest.raises(ValueError, match="whole diameters"):
        packing.BondedRow(1e-3).build(None, 10.5e-3, 0.0)


def test_solid_fraction_of_a_known_column():
    """One disk between two wall disks H apart in a cell of width d: φ = (πd²/4)/(d H − πd²/4)."""
    from micromacro.io.snapshot import Snapshot

    d, h = 1.0, 2.0
    x = np.array([[0.5, 1.0], [0.5, 0.0], [0.5, h]])
    state = Snapshot(t=0.0, x=x, v=np.zeros_like(x), omega=np.zeros((3, 1)), radius=np.full(3, d / 2), mass=None,
                     group=np.array([-1, 0, 1], np.int32), contacts=None, box_lo=np.array([0.0, -1.0]),
                     box_hi=np.array([1.0, 4.0]), periodic=np.array([True, False]))
    area = np.pi * d**2 / 4
    assert packing.solid_fraction(state) == pytest.approx(area / (d * h - area))
    assert packing.wall_gap(state) == pytest.approx(h)


@pytest.mark.parametrize("mu", [0.0, 0.4])
def test_compression_reaches_the_load_and_relaxes(mu):
    """A small cell is compressed to P; the frictionless one has no rotational DOF and no phase 3."""
    rng = np.random.default_rng(5)
    d, width, pressure, density = 1e-3, 10e-3, 50.0, 2210.0
    law = packing.SizeLaw.polydisperse(d, 0.2)
    state = packing.loose_cell(rng, law.draw(rng, 60), width, packing.BondedRow(d), packing.BondedRow(d),
                               rotation=mu > 0)
    model = ContactModel(kn=1e3 * pressure, kt_ratio=0.5, restitution=0.1, mu=mu,
                         tangential="coulomb_history" if mu > 0 else "none")
    sim, stats = packing.compress(state, density, model, packing.Compression(pressure=pressure, max_time=0.6),
                                  n_c=25, skin=0.2 * d, max_overlap=0.1)
    assert stats["compressed"] and stats["settled"] and stats["relaxed"] is (True if mu > 0 else None)
    snap = sim.snapshot()
    assert snap.omega.shape[1] == (1 if mu > 0 else 0)
    force = sim.measure()["wall_force"][packing.TOP][1]
    assert force == pytest.approx(pressure * width, rel=0.05)
    assert 0.75 < packing.solid_fraction(snap) < 0.9
