"""S3's analyses on cases with known answers: the stress in the band, the anisotropy's envelope and α, the
torque through a cylinder of a coarse-grained stress, the kernel correction of the band's width, the drift
over a window, block errors of derived quantities, and the config's checks."""
import numpy as np
import pytest

from micromacro import cg
from micromacro.cg.fields import Fields, complete
from micromacro.scenes.split_bottom import analysis as an
from micromacro.scenes.split_bottom import scene as sc

from .test_split_bottom import band_snapshot, section


class _Cell:
    d, density, omega = 2.2e-3, 2000.0, 0.3


def _fields(stress, r, z, velocity=None):
    """Axisymmetric Fields with a given stress [gr, gz, 3, 3] (contact part), unit density, and a velocity."""
    shape = (r.size, z.size)
    vel = np.zeros(shape + (3,)) if velocity is None else velocity
    data = {"density": np.ones(shape), "momentum": vel.copy(), "volume_fraction": np.full(shape, 0.6),
            "kinetic_stress": np.zeros(shape + (3, 3)), "contact_stress": stress, "fabric": np.zeros(shape + (3, 3))}
    for k in range(3):
        data["fabric"][..., k, k] = (1.0, 2.0, 3.0)[k]
    return complete(Fields("axisymmetric", {"r": r, "z": z}, "gaussian", 1e-3, ("r", "phi", "z"), data, {}))


def test_stress_descriptors_and_macroscopic_friction_of_a_known_field():
    """σ = p 1 + τ (e_r e_φ + e_φ e_r) with τ = 0.2 p: |τ| = 0.2 p, σ_D = τ (eigenvalues p ± τ, p), μ_macro =
    0.2 over any mask, σ_D/|τ| = 1; F_dev of diag(1, 2, 3) is sqrt(3/2 · 2) = sqrt 3."""
    r, z = np.linspace(0.05, 0.1, 6), np.linspace(0.001, 0.03, 5)
    p = 100.0 + 1e4 * (0.031 - z)[None, :] * np.ones((r.size, 1))
    stress = np.zeros(p.shape + (3, 3))
    for k in range(3):
        stress[..., k, k] = p
    stress[..., 0, 1] = stress[..., 1, 0] = 0.2 * p
    f = _fields(stress, r, z)
    cells = an.cell_analysis(f, _Cell)
    np.testing.assert_allclose(cells["p"], p)
    np.testing.assert_allclose(cells["tau"], 0.2 * p)
    np.testing.assert_allclose(cells["sigma_D"], 0.2 * p, rtol=1e-12)
    np.testing.assert_allclose(cells["fabric_deviator"], np.sqrt(3.0))
    mask = np.zeros(p.shape, bool)
    mask[2:4, 1:] = True
    np.testing.assert_allclose(an.macroscopic_friction(f, mask, _Cell), [0.2, 1.0])


def test_band_cells_follow_the_band_and_leave_out_light_cells():
    r, z = np.linspace(0.05, 0.1, 11), np.array([0.005, 0.01, 0.02])
    stress = np.zeros((r.size, z.size, 3, 3))
    for k in range(3):
        stress[..., k, k] = np.array([300.0, 150.0, 50.0])[None, :]
    f = _fields(stress, r, z)
    rows = [{"z": 0.005, "Rc": 0.08, "W": 0.006, "reliable": True}, {"z": 0.01, "Rc": 0.07, "W": 0.011, "reliable": False},
            {"z": 0.02, "Rc": 0.07, "W": 0.02, "reliable": True}]
    mask = an.band_cells(f, rows, an.cell_analysis(f, _Cell)["p"], 100.0)
    np.testing.assert_array_equal(np.nonzero(mask[:, 0])[0], np.nonzero(np.abs(r - 0.08) <= 0.006)[0])
    assert not mask[:, 1].any()  # an unreliable fit at that height
    assert not mask[:, 2].any()  # p = 50 Pa < 100 Pa


def test_anisotropy_envelope_and_fit_recover_the_stretched_exponent():
    """s_D = μ[1 − exp(−l^α)] + a positive scatter (exponential, mean 0.004) over four decades of l: the 10 %
    envelope lies on the bound within the scatter, and the bound fitted to it (μ held) gives α = 0.5 ± 0.05;
    α = 1 data give 1 ± 0.1."""
    rng = np.random.default_rng(4)
    l = 10.0 ** rng.uniform(-3, 1, 4000)
    for alpha in (0.5, 1.0):
        s = 0.15 * (1 - np.exp(-(l**alpha))) + rng.exponential(0.004, l.size)
        reports, (lc, q, qe) = an.anisotropy_fits(l, s, 0.15, {"bins_per_decade": 4, "quantile": 0.1, "min_points": 8})
        assert lc.size == 16 and np.all(qe > 0)
        np.testing.assert_allclose(q, 0.15 * (1 - np.exp(-(lc**alpha))), atol=0.006)
        assert reports["envelope"].values["alpha"] == pytest.approx(alpha, rel=0.1)
        assert reports["envelope"].values["mu"] == 0.15  # held, not fitted
    few, _ = an.anisotropy_fits(l[:10], s[:10], 0.15, {"bins_per_decade": 4, "quantile": 0.1, "min_points": 8})
    assert "envelope" not in few  # too few points in any bin: no fit rather than a meaningless one


def test_torque_through_a_cylinder_of_a_known_stress():
    """σ_φr(r, z) = −T/(Θ r² H) on 0 ≤ z ≤ H, 0 elsewhere (smooth ends): T(r) = −Θ r² ∫σ_φr dz = T at every r."""
    theta, h, torque = 0.17, 0.03, 2.5e-3
    r, z = np.linspace(0.05, 0.1, 21), np.linspace(-0.005, 0.035, 401)
    profile = 0.5 * (np.tanh((z - 0.0) / 1e-3) - np.tanh((z - h) / 1e-3))
    stress = np.zeros((r.size, z.size, 3, 3))
    stress[..., 1, 0] = -torque / (theta * r[:, None] ** 2 * h) * profile[None, :]
    f = _fields(stress, r, z)
    for radius in (0.05, 0.0731, 0.085):
        assert an.cylinder_torque(f, radius, theta) == pytest.approx(torque, rel=2e-3)


def test_kernel_correction_recovers_the_width_and_the_gaussian_slope():
    """Rows W(z, w) = sqrt(W₀² + 2 w²): the line through W² against w² gives W₀ and c = 2 exactly."""
    d = 2e-3
    w0 = {0.01: 0.004, 0.02: 0.009}
    studies = [{"width": w, "heights": [{"z": z, "W": np.sqrt(W**2 + 2 * (w * d) ** 2), "W_err": 1e-4}
                                        for z, W in w0.items()]} for w in (0.5, 1.0, 2.0)]
    out = an.kernel_correction(studies, d)
    assert [row["z"] for row in out] == [0.01, 0.02]
    for row in out:
        assert row["W0"] == pytest.approx(w0[row["z"]], rel=1e-9)
        assert row["c"] == pytest.approx(2.0, rel=1e-9)


def test_kernel_correction_on_coarse_grained_grains_moves_the_width_towards_the_truth():
    """Grains on an erf band of W = 6 mm coarse-grained at w = d/2 and d: the band's fitted W grows with w,
    the slope c is near 2 and the corrected W₀ is closer to 6 mm than either kernel's raw W."""
    scene = sc.SplitBottom.from_config(section(inner_radius=0.04, filling_height=0.04))
    snap = band_snapshot(scene, np.random.default_rng(9), 12000, lambda z: 0.075, lambda z: 0.006, 0.02)
    r, z = np.arange(0.045, 0.106, 0.0025), np.array([0.01])
    studies = []
    for w in (0.5, 1.0, 2.0):
        f = cg.time_average([cg.axisymmetric(snap, r, z, width=w * scene.d, wedge=scene.wedge_angle)])
        studies.append({"width": w, "heights": an.band_by_height(f, scene)})
    raw = [s["heights"][0]["W"] for s in studies]
    assert raw[0] < raw[1] < raw[2]
    (row,) = an.kernel_correction(studies, scene.d)
    assert row["c"] == pytest.approx(2.0, rel=0.25)
    assert abs(row["W0"] - 0.006) < abs(raw[0] - 0.006) and row["W0"] == pytest.approx(0.006, rel=0.1)


def test_drift_of_a_line_and_of_a_constant():
    t = np.linspace(2.0, 7.0, 6)
    change, err = an.drift(t, 0.07 + 1e-4 * t, np.full(6, 1e-5))
    assert change == pytest.approx(5e-4) and err == pytest.approx(1e-5 / np.sqrt(np.sum((t - t.mean()) ** 2)) * 5)
    rng = np.random.default_rng(1)
    flat, scatter = an.drift(t, 0.07 + 1e-4 * rng.normal(size=6), np.full(6, np.nan))
    assert abs(flat) < 4 * scatter  # no drift: the change is within its scatter-based error


def test_block_error_of_a_derived_quantity_and_its_round_trip(tmp_path):
    """Four snapshots' fields whose density is 1, 2, 3, 4: with two blocks the mean density is 2.5 and the block
    means 1.5, 3.5, so the error of the mean density at any cell is std(1.5, 3.5)/sqrt 2 = 1; the blocks survive
    the HDF5 round trip."""
    import h5py

    r, z = np.linspace(0.05, 0.1, 3), np.linspace(0.01, 0.02, 2)
    members = []
    for k in range(4):
        f = _fields(np.zeros((3, 2, 3, 3)), r, z)
        f.data["density"] = np.full((3, 2), k + 1.0)
        f.attrs.update(t_first=float(k), t_last=float(k), n_snapshots=1)
        members.append(f)
    avg = cg.time_average(members, n_blocks=2, keep_blocks=True)
    value, err = cg.block_error(avg, lambda f: f.data["density"].mean())
    assert value == pytest.approx(2.5) and err == pytest.approx(1.0)
    assert np.isnan(cg.block_error(cg.time_average(members, n_blocks=2), lambda f: 1.0)[1])  # no blocks kept
    with h5py.File(tmp_path / "fields.h5", "w") as h5:
        cg.fields_to_h5(h5.create_group("g"), avg)
        back = cg.fields_from_h5(h5["g"])
    assert len(back.blocks) == 2 and cg.block_error(back, lambda f: f.data["density"].mean())[1] == pytest.approx(1.0)


def test_window_longer_than_the_run_is_refused():
    from micromacro.config import ConfigError, load

    with pytest.raises(ConfigError, match="window_turns"):
        load(overrides={"split_bottom": {"shear": {"turns": 0.2}, "coarse_grain": {"window_turns": 0.254}}})
