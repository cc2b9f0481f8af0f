"""``micromacro fit``: round trip through a CSV, in-process and as a subprocess; errors exit 2."""
import json
import subprocess
import sys

import numpy as np
import pandas as pd
import pytest

from micromacro.fits.cli import main
from micromacro.fits.models import LAWS
from micromacro.fits.report import fit
from tests.fits.cases import synthetic


@pytest.fixture
def table(tmp_path):
    (I, p), y, yerr, _ = synthetic("mu_I_soft")
    path = tmp_path / "data.csv"
    pd.DataFrame({"I": I, "p_star": p, "mu": y, "err": yerr}).to_csv(path, index=False)
    return path


def _args(table, out, *extra):
    return ["mu_I_soft", str(table), "--x", "I", "--x", "p_star", "--y", "mu", "--yerr", "err",
            "--out", str(out), *extra]


def test_round_trip_matches_the_library(table, tmp_path, capsys):
    out = tmp_path / "report.json"
    assert main(_args(table, out)) == 0
    printed = capsys.readouterr().out
    assert "reliable: yes" in printed and "pstar0" in printed and "+/-" in printed
    d = json.loads(out.read_text())
    df = pd.read_csv(table)
    direct = fit("mu_I_soft", [df["I"].to_numpy(), df["p_star"].to_numpy()], df["mu"].to_numpy(),
                 yerr=df["err"].to_numpy())
    for name, p in d["params"].items():
        assert p["value"] == direct.values[name] and p["stderr"] == direct.stderr[name]
    assert d["datasets"][0]["x"]["pstar"]["column"] == "p_star"
    assert d["datasets"][0]["yerr"] == "err"


def test_fix_on_the_command_line(table, tmp_path):
    out = tmp_path / "report.json"
    assert main(_args(table, out, "--fix", "pstar0=0.9", "mu_s=0.15")) == 0
    params = json.loads(out.read_text())["params"]
    assert params["pstar0"] == {**params["pstar0"], "value": 0.9, "vary": False, "stderr": None}
    assert params["mu_s"]["vary"] is False


def test_list_names_every_law(capsys):
    assert main(["--list"]) == 0
    printed = capsys.readouterr().out
    for law in LAWS.values():
        assert law.name in printed and law.formula in printed and law.source in printed
        assert ", ".join(law.params) in printed


@pytest.mark.parametrize("change, message", [
    (lambda a: ["mu_X"] + a[1:], "unknown law 'mu_X'"),
    (lambda a: a[:5] + ["nope"] + a[6:], "no column 'nope'"),
    (lambda a: a[:2] + a[4:], "takes 2 --x column(s)"),
    (lambda a: a + ["--fix", "pstar0"], "expected NAME=VALUE"),
    (lambda a: a + ["--fix", "k=1"], "cannot fix 'k'"),
    (lambda a: a[:-2], "missing --out"),
    (lambda a: a[:1] + ["missing.csv"] + a[2:], "missing.csv"),
])
def test_errors_exit_2_with_a_message(table, tmp_path, capsys, change, message):
    assert main(change(_args(table, tmp_path / "r.json"))) == 2
    err = capsys.readouterr().err
    assert message in err and "Traceback" not in err
    assert not (tmp_path / "r.json").exists()


def test_nan_in_a_column_is_named(table, tmp_path, capsys):
    df = pd.read_csv(table)
    df.loc[4, "mu"] = np.nan
    df.to_csv(table, index=False)
    assert main(_args(table, tmp_path / "r.json")) == 2
    assert "column 'mu' (y) has NaN at rows [4]" in capsys.readouterr().err


def test_no_arguments_exit_2(capsys):
    assert main([]) == 2
    assert "usage" in capsys.readouterr().err


def test_console_script_subprocess(table, tmp_path):
    out = tmp_path / "report.json"
    proc = subprocess.run([sys.executable, "-m", "micromacro.cli", "fit", *_args(table, out)],
                          capture_output=True, text=True, timeout=60)
    assert proc.returncode == 0, proc.stderr
    assert "reliable: yes" in proc.stdout
    d = json.loads(out.read_text())
    assert d["model"] == "mu_I_soft" and d["reliable"] is True
    assert set(d["params"]) == {"mu_s", "mu_2", "I0", "pstar0"}
    assert all(d["params"][p]["stderr"] > 0 for p in d["params"])


def test_non_numeric_column_is_named(tmp_path, capsys):
    path = tmp_path / "t.csv"
    pd.DataFrame({"I": [0.1, 0.2, 0.3], "mu": ["a", "b", "c"]}).to_csv(path, index=False)
    assert main(["mu_I", str(path), "--x", "I", "--y", "mu", "--out", str(tmp_path / "r.json")]) == 2
    assert "column 'mu'" in capsys.readouterr().err
