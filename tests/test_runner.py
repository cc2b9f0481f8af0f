"""Long-run driver: series/snapshot cadence, and an interrupted run resumed from its checkpoint
gives the same artifact, byte for byte, as an uninterrupted one."""
import numpy as np
import pytest

from micromacro.dem import Box, ContactModel, Particles, Simulation
from micromacro.io.provenance import provenance
from micromacro.runner import clear_checkpoint, drive, write_run


def small_gas(seed=3):
    """Sixteen frictional disks in a periodic box, moving: contacts, spins and history all active."""
    rng = np.random.default_rng(seed)
    grid = np.stack(np.meshgrid(np.arange(4), np.arange(4)), -1).reshape(-1, 2) * 1.25 + 0.6
    particles = Particles.create(grid, rng.uniform(0.45, 0.55, 16), 1.0, rotation=True,
                                 v=rng.normal(0, 0.5, (16, 2)))
    box = Box([0.0, 0.0], [5.0, 5.0], periodic=(True, True))
    return Simulation(particles, box, ContactModel(kn=1e3, restitution=0.5, mu=0.4), n_c=30)


def sample(sim):
    m = sim.measure()
    return {"t": m["t"], "ke": m["kinetic_energy"], "stress": m["stress"]}


class Interrupt(Exception):
    pass


def interrupting(after):
    calls = [0]

    def s(sim):
        calls[0] += 1
        if calls[0] > after:
            raise Interrupt
        return sample(sim)
    return s


def test_cadence_of_series_and_snapshots():
    out = drive(small_gas(), 1000, 50, 200, sample)
    assert len(out.series["t"]) == 20
    assert [s.extra["step"] for s in out.snapshots] == [0, 200, 400, 600, 800, 1000]
    with pytest.raises(ValueError, match="multiple"):
        drive(small_gas(), 100, 30, 100, sample)


def test_resume_from_checkpoint_gives_identical_artifact(tmp_path):
    record = provenance({"case": "gas"})
    reference = drive(small_gas(), 1200, 50, 200, sample)
    write_run(tmp_path / "reference.h5", record, reference.snapshots[0], reference.series, reference.snapshots)

    ckpt = tmp_path / "run.ckpt.h5"
    clock = iter(range(10**6))  # every chunk is 'a long time later': checkpoint after each chunk
    with pytest.raises(Interrupt):
        drive(small_gas(), 1200, 50, 200, interrupting(13), checkpoint=ckpt, key="k", checkpoint_every=0.5,
              clock=lambda: next(clock))
    assert ckpt.exists()
    resumed = drive(small_gas(), 1200, 50, 200, sample, checkpoint=ckpt, key="k")
    assert resumed.resumed_at == 650
    write_run(tmp_path / "resumed.h5", record, resumed.snapshots[0], resumed.series, resumed.snapshots)
    clear_checkpoint(ckpt)
    assert not ckpt.exists()
    assert (tmp_path / "resumed.h5").read_bytes() == (tmp_path / "reference.h5").read_bytes()


def test_checkpoint_of_other_parameters_is_ignored(tmp_path):
    ckpt = tmp_path / "run.ckpt.h5"
    clock = iter(range(10**6))
    with pytest.raises(Interrupt):
        drive(small_gas(), 600, 50, 200, interrupting(5), checkpoint=ckpt, key="old", checkpoint_every=0.5,
              clock=lambda: next(clock))
    fresh = drive(small_gas(), 600, 50, 200, sample, checkpoint=ckpt, key="new")
    assert fresh.resumed_at == 0 and len(fresh.series["t"]) == 12
