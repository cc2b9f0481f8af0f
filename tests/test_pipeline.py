"""The workflow end to end: the smoke chain through Snakemake's CLI, real simulations included.

Runs the smoke config twice into two directories and compares every artifact
byte for byte (perf records, logs and benchmarks are measurements and differ);
checks the plans of the default study and of single targets, and that a bad
config stops the workflow naming the key.
"""
import io
import json
import subprocess
import sys
from pathlib import Path

import h5py
import numpy as np
import pytest
from docutils import nodes
from docutils.core import publish_doctree

from micromacro.config import load
from micromacro.scenes import SCENES
from micromacro.io import runfile
from micromacro.io.provenance import read

ROOT = Path(__file__).resolve().parents[1]
MEASURED = (".perf.json", ".log", ".tsv", "_cost_accuracy.png", "_cost_accuracy.pdf")  # cost charts: measured times


def snakemake(workdir, *args, configfile="smoke.yaml", check=True):
    cmd = [sys.executable, "-m", "snakemake", "-s", str(ROOT / "Snakefile"), "-d", str(workdir),
           "--configfile", str(ROOT / "config" / configfile), *args]
    proc = subprocess.run(cmd, capture_output=True, text=True, timeout=900)
    if check and proc.returncode != 0:
        raise AssertionError(f"snakemake failed ({proc.returncode}):\n{proc.stdout[-3000:]}\n{proc.stderr[-5000:]}")
    return proc


def artifacts(workdir):
    results = Path(workdir) / "results"
    return sorted(p.relative_to(results) for p in results.rglob("*") if p.is_file() and not p.name.endswith(MEASURED))


@pytest.fixture(scope="module")
def smoke_twice(tmp_path_factory):
    dirs = [tmp_path_factory.mktemp(f"smoke{k}") for k in range(2)]
    for d in dirs:
        snakemake(d, "--cores", "2")
    return dirs


def test_smoke_chain_builds_every_stage(smoke_twice):
    names = {str(p) for p in artifacts(smoke_twice[0])}
    assert {"packings/plane_shear.h5", "runs/plane_shear/v1.h5", "runs/plane_shear/v2.5.h5",
            "fields/plane_shear/v1.h5", "fits/plane_shear/steady.csv", "fits/plane_shear/fits.json",
            "figures/s1_fig13_mu_I.png", "figures/s1_fig13_mu_I.pdf", "fields/plane_shear/transient_v1.h5",
            "figures/s1_fig02_flow.png", "figures/s1_fig08_anisotropy.png",
            "cost/plane_shear/H8.json", "tables/s1_vs_paper.csv"} <= names
    # the smoke config replaces the default one: none of the default study's cost variants run
    assert {n for n in names if n.startswith("cost/") and n.endswith(".json")} == {"cost/plane_shear/H8.json"}
    assert {"packings/inertial_shear.h5", "packings/inertial_shear_rcp.json", "runs/inertial_shear/I0.2.h5",
            "runs/inertial_shear/probes/k1000_n2_e0.05.json", "fields/inertial_shear/I0.05.h5",
            "fits/inertial_shear/steady.csv", "fits/inertial_shear/fits.json", "tables/s2_vs_paper.csv",
            "tables/s2_table1_angles.csv", "figures/s2_fig04_mu_I.png", "figures/s2_stability.png",
            "fits/inertial_shear/polar.json", "fits/inertial_shear/extrapolation.json"} <= names
    assert {"packings/split_bottom.h5", "runs/split_bottom/main.h5", "runs/split_bottom/f0.5.h5",
            "fields/split_bottom/main.h5", "fits/split_bottom/steady.csv", "fits/split_bottom/band.json",
            "fits/split_bottom/kernels.json", "tables/s3_vs_paper.csv", "tables/s3_checks.csv",
            "figures/s3_fig2_strain_rate.png", "figures/s3_fig5_shear_path.png", "figures/s3_band.png"} <= names
    assert {"packings/polygon_shear.h5", "packings/polygon_shear_rcp.json", "runs/polygon_shear/I0.02.h5",
            "runs/polygon_shear/probes/k3000_n25_e0.05.json", "fits/polygon_shear/steady.csv",
            "fits/polygon_shear/polar.json", "tables/s2b_vs_paper.csv", "tables/s2b_table1_angles.csv",
            "figures/s2b_fig04_mu_I.png", "figures/s2b_fig15_clusters.png", "figures/s2b_stability.png"} <= names
    probe = Path(smoke_twice[0]) / "results" / "runs" / "inertial_shear" / "probes" / "k1000_n2_e0.05.json"
    refused = json.loads(probe.read_text())
    assert refused["status"] == "refused"  # n_c = 2: dt = t_c/2, a result, not a crash
    logs = Path(smoke_twice[0]) / "results" / "logs"
    assert "particle-steps/s" in (logs / "runs" / "plane_shear" / "v1.log").read_text()


def test_rheometer_mu_does_not_depend_on_box_size(smoke_twice):
    """The smoke rheometer's probe: a box of twice the grains gives the grid run's mu within 3 standard errors,
    the barostat holding p in both (the default study checks sizes and the servo's gain and cadence at I = 0.03)."""
    import pandas as pd

    table = pd.read_csv(Path(smoke_twice[0]) / "results" / "fits" / "rheometer" / "steady.csv")
    table["probe"] = table["probe"].fillna("")
    base = table[(table["probe"] == "") & (table["pstar_nominal"] == 0.01) & (table["I_nominal"] == 0.3)
                 & (table["material"] == "inertial_shear")].iloc[0]
    probe = table[table["probe"] == "N128"].iloc[0]
    assert abs(probe["mu"] - base["mu"]) <= 3 * np.hypot(probe["mu_err"], base["mu_err"])
    for row in (base, probe):
        assert abs(row["servo_bias"]) <= 3 * row["servo_bias_err"] + 0.02  # sigma_yy held at p


def test_continued_run_starts_from_the_end_of_the_run_above(smoke_twice):
    runs = Path(smoke_twice[0]) / "results" / "runs" / "inertial_shear"
    above, continued = runfile.read_snapshots(runs / "I0.05.h5"), runfile.read_snapshots(runs / "I0.02.h5")
    assert continued[0].t == 0.0 and np.array_equal(continued[0].x, above[-1].x)
    with h5py.File(runs / "I0.02.h5") as h5:
        record = read(h5)
    assert record["params"]["run"] == {"inertial": 0.02, "strain": 0.25, "start": "I0.05"}


def test_rigid_limit_repeat_of_the_lowest_run_enters_the_comparison(smoke_twice):
    results = Path(smoke_twice[0]) / "results"
    rigid = json.loads((results / "runs" / "inertial_shear" / "rigid" / "k3000.json").read_text())
    assert rigid["kappa"] == 3000 and rigid["reference"]["kappa"] == 1000 and rigid["inertial_number"] == 0.02
    rows = (results / "tables" / "s2_vs_paper.csv").read_text()
    assert "z_star(kappa = 3000) - z_star(kappa = 1000) at I = 0.02" in rows


def test_smoke_chain_rebuilds_byte_for_byte(smoke_twice):
    first, second = artifacts(smoke_twice[0]), artifacts(smoke_twice[1])
    assert first == second
    for rel in first:
        a = (Path(smoke_twice[0]) / "results" / rel).read_bytes()
        b = (Path(smoke_twice[1]) / "results" / rel).read_bytes()
        assert a == b, f"{rel} differs between two builds of the same config"


def test_artifacts_carry_provenance(smoke_twice):
    results = Path(smoke_twice[0]) / "results"
    with h5py.File(results / "runs" / "plane_shear" / "v1.h5", "r") as h5:
        record = read(h5)
        assert h5.attrs["schema"] == 1
    assert record["params"]["scene"]["contact"]["kappa"] == 1000.0
    assert set(record["packages"]) >= {"numpy", "numba", "h5py"}
    assert record["stats"]["steps"] > 0 and record["stats"]["particle_steps"] > 0
    assert isinstance(record["dirty"], bool) and record["code_version"]
    perf = json.loads((results / "runs" / "plane_shear" / "v1.perf.json").read_text())
    assert perf["particle_steps_per_s"] > 0 and perf["wall_time_s"] > 0
    fits = json.loads((results / "fits" / "plane_shear" / "fits.json").read_text())
    for name in ("mu_prime", "mu_e", "mu_star"):
        report = fits["fits"][name]
        assert set(report["params"]) == {"mu_s", "mu_2", "I0"}
        assert report["reliable"] is False  # two velocities cannot fit three parameters: flagged, not hidden
        assert any("points" in why for why in report["why"])


CAPTIONS = ROOT / "rules" / "captions"


def caption_problems(path):
    """docutils' warnings and errors (level >= 2) on caption ``path``: what the report would print in its place."""
    doc = publish_doctree(path.read_text(), source_path=path.name,
                          settings_overrides={"report_level": 2, "halt_level": 5, "warning_stream": io.StringIO()})
    # parsing leaves its messages in the tree, the transforms (substitutions, references) beside it
    return [m.astext() for m in [*doc.findall(nodes.system_message), *doc.transform_messages] if m["level"] >= 2]


def test_every_report_caption_is_clean_restructuredtext():
    problems = {p.name: caption_problems(p) for p in sorted(CAPTIONS.glob("*.rst"))}
    assert problems and not any(problems.values()), {name: found for name, found in problems.items() if found}


def report_entry(html, path):
    """The record (name, caption, data, ...) of result ``path`` in a Snakemake report; None when it is not there."""
    key = json.dumps(path) + ": {"
    at = html.find(key)
    return None if at < 0 else json.JSONDecoder().raw_decode(html, at + len(key) - 1)[0]


def test_report_renders_every_caption_beside_every_figure_and_table(smoke_twice, tmp_path):
    snakemake(smoke_twice[0], "--report", str(tmp_path / "report.html"))  # .html: one file (.zip: a folder)
    html = (tmp_path / "report.html").read_text()
    # what docutils writes in place of a caption it cannot render:
    # "System Message: ERROR/3 (...) Undefined substitution referenced: ..."
    for marker in ("System Message", "Undefined substitution", "ERROR/", "WARNING/"):
        assert marker not in html, marker
    results = Path(smoke_twice[0]) / "results"
    shown = [*results.glob("figures/*.png"), *results.glob("tables/*.csv")]
    assert {p.parent.name for p in shown} == {"figures", "tables"}
    for path in shown:
        entry = report_entry(html, str(path.relative_to(smoke_twice[0])))
        opening = " ".join((CAPTIONS / f"{path.stem}.rst").read_text().split()[:5])
        assert entry is not None and " ".join(entry["caption"].split()).startswith(f"<p>{opening}"), path.name


def test_slurm_profile_plans_the_paper_scale(tmp_path):
    out = snakemake(tmp_path, "-n", "--profile", str(ROOT / "config" / "profiles" / "slurm"),
                    configfile="paper.yaml").stdout
    assert "rule run:" in out and "This was a dry-run" in out
    assert out.count("rule plane_shear_cost:") == 4 and "H96_n25" in out and "H12_n100" not in out


def test_default_study_plans_every_stage(tmp_path):
    out = snakemake(tmp_path, "-n", "--cores", "2", configfile="config.yaml").stdout
    for rule in ("packing", "run", "fields", "steady", "s1_fig13_mu_I", "s1_vs_paper", "all", "inertial_shear_rcp",
                 "inertial_shear_probe", "inertial_shear_rigid", "s2_vs_paper", "s2_fig04_mu_I", "s2_stability"):
        assert f"rule {rule}:" in out or f"localrule {rule}:" in out, rule
    assert out.count("rule packing:") == 4 and out.count("rule steady:") == 5  # S1, S2, S2b, S3, the rheometer
    # the rheometer's four materials and two probe box sizes, S3's wedge probe
    assert out.count("rule packing_named:") == 7
    config = load(ROOT / "config" / "config.yaml")
    runs = len(config["plane_shear"]["velocities"]) + len(config["inertial_shear"]["inertial_numbers"]) + len(
        config["inertial_shear"]["continued"]["inertial_numbers"])
    assert runs == 8 + 11  # S1: 8 velocities; S2: 9 from the packing, 2 continued
    rheometer = SCENES["rheometer"].runs(config["rheometer"])
    assert len(rheometer) == 18 + 8 + 18 + 6 + 4  # S2's grains 3 x 6, S1's 2 x 4, seed 000's spheres 3 x 6, S3's 1 x 6, 4 probes
    split_bottom = SCENES["split_bottom"].runs(config["split_bottom"])
    assert len(split_bottom) == 3  # the main run, twice its rate, twice its rate in a wedge twice as wide
    polygons = SCENES["polygon_shear"].runs(config["polygon_shear"])
    assert len(polygons) == 6 + 2  # S2b: 6 from the packing, 2 continued
    assert out.count("rule run:") == runs + len(rheometer) + len(split_bottom) + len(polygons)


def test_one_target_plans_only_what_it_needs(tmp_path):
    out = snakemake(tmp_path, "-n", "--cores", "2", "results/runs/plane_shear/v1.h5").stdout
    assert out.count("rule packing:") == 1 and out.count("rule run:") == 1
    assert "rule fields:" not in out and "s1_fig13_mu_I" not in out


def test_one_figure_plans_only_its_own_chain(tmp_path):
    out = snakemake(tmp_path, "-n", "--cores", "2", "results/figures/s1_fig13_mu_I.png", configfile="config.yaml").stdout
    rules = {line.split()[1].rstrip(":") for line in out.splitlines() if line.startswith("rule ")}
    assert rules == {"packing", "run", "fields", "steady", "s1_fig13_mu_I"}
    assert "inertial_shear" not in out  # S1's chain only


def test_lint_reports_only_the_kept_conda_advice(tmp_path):
    out = snakemake(tmp_path, "--lint", configfile="config.yaml", check=False)
    lints = {line.strip() for line in (out.stdout + out.stderr).splitlines() if line.strip().startswith("* ")}
    assert lints == {"* Specify a conda environment or container for each rule.:"}  # kept: see README, Linting


@pytest.mark.parametrize("value, message", [("-5", "plane_shear.contact.kappa: -5 is less than the minimum of 10"),
                                            (".nan", "plane_shear.contact.kappa: nan is not a finite number")])
def test_bad_config_stops_with_the_key(tmp_path, value, message):
    bad = tmp_path / "bad.yaml"
    bad.write_text(f"plane_shear:\n  contact:\n    kappa: {value}\n")
    proc = subprocess.run([sys.executable, "-m", "snakemake", "-s", str(ROOT / "Snakefile"), "-d", str(tmp_path),
                           "-n", "--configfile", str(bad)], capture_output=True, text=True, timeout=300)
    assert proc.returncode != 0
    assert message in proc.stdout + proc.stderr
