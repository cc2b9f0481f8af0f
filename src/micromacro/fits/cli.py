"""``micromacro fit``: fit a registered law to a user's CSV table.

This module owns the command line only: it reads the table with pandas, hands
the columns to :func:`micromacro.fits.report.fit` (the code path the pipeline
uses), prints the parameters with their errors and the reliability verdict, and
writes the JSON report. Bad input (unknown law or column, NaN, malformed
``--fix``) prints one message naming it and returns exit code 2.

Usage::

    micromacro fit LAW DATA.csv --x COL [--x COL] --y COL [--yerr COL] [--fix NAME=VALUE ...] --out REPORT.json
    micromacro fit --list
"""
import argparse
import sys

import pandas as pd

from micromacro.fits.models import LAWS, get_law
from micromacro.fits.report import fit


def _parser():
    p = argparse.ArgumentParser(
        prog="micromacro fit",
        usage="micromacro fit LAW DATA.csv --x COL [--x COL] --y COL [--yerr COL] [--fix NAME=VALUE ...] "
              "--out REPORT.json\n       micromacro fit --list",
        description="Fit a registered constitutive law to columns of a CSV table and write a JSON report.",
    )
    p.add_argument("law", nargs="?", help="registered law name (see --list)")
    p.add_argument("data", nargs="?", help="CSV file with a header row")
    p.add_argument("--list", action="store_true", help="list the laws: formula, x, parameters, source")
    p.add_argument("--x", action="append", metavar="COL", help="independent-variable column (repeat, in the law's order)")
    p.add_argument("--y", metavar="COL", help="dependent-variable column")
    p.add_argument("--yerr", metavar="COL", help="column of one-sigma errors of y (weights 1/yerr)")
    p.add_argument("--fix", action="extend", nargs="+", default=[], metavar="NAME=VALUE",
                   help="hold a parameter at a value (e.g. --fix alpha=1)")
    p.add_argument("--out", metavar="REPORT.json", help="where to write the report")
    return p


def list_laws():
    """One block per registered law: name, formula, x columns, parameters, source."""
    lines = []
    for law in LAWS.values():
        fixed = "".join(f", fixed {k}={v:g}" for k, v in law.fixed.items())
        lines += [f"{law.name}", f"    {law.formula}",
                  f"    x: {', '.join(law.x)}; params: {', '.join(law.params)}{fixed}",
                  f"    source: {law.source}"]
    return "\n".join(lines)


def _fixes(items):
    fixes = {}
    for item in items:
        name, _, value = item.partition("=")
        try:
            fixes[name.strip()] = float(value)
        except ValueError:
            name = ""
        if not name.strip():
            raise ValueError(f"--fix {item!r}: expected NAME=VALUE with a number")
    return fixes


def _column(table, name, path):
    if name not in table.columns:
        raise ValueError(f"no column {name!r} in {path}; columns: {', '.join(map(str, table.columns))}")
    try:
        return table[name].to_numpy(dtype=float)
    except (TypeError, ValueError):
        raise ValueError(f"column {name!r} in {path} is not numeric") from None


def run(args):
    """Fit as the parsed arguments say; returns the :class:`~micromacro.fits.report.FitReport`."""
    law = get_law(args.law)
    missing = [flag for flag, value in (("DATA.csv", args.data), ("--x", args.x), ("--y", args.y),
                                        ("--out", args.out)) if not value]
    if missing:
        raise ValueError(f"missing {', '.join(missing)}")
    if len(args.x) != len(law.x):
        raise ValueError(f"law {law.name} takes {len(law.x)} --x column(s) ({', '.join(law.x)}), got {len(args.x)}")
    table = pd.read_csv(args.data)
    xs = [_column(table, c, args.data) for c in args.x]
    report = fit(
        law,
        xs[0] if len(xs) == 1 else xs,
        _column(table, args.y, args.data),
        yerr=_column(table, args.yerr, args.data) if args.yerr else None,
        fix=_fixes(args.fix),
        columns={"x": args.x, "y": args.y, "yerr": args.yerr},
    )
    report.write(args.out)
    return report


def main(argv=None):
    """Entry point of ``micromacro fit``; returns the exit code (0 also for an unreliable fit)."""
    parser = _parser()
    try:
        args = parser.parse_args(argv)
    except SystemExit as exit_:
        return exit_.code
    if args.list:
        print(list_laws())
        return 0
    if not args.law:
        parser.print_usage(sys.stderr)
        print("micromacro fit: error: give a LAW and DATA.csv, or --list", file=sys.stderr)
        return 2
    try:
        report = run(args)
    except (OSError, ValueError) as err:
        print(f"micromacro fit: error: {err}", file=sys.stderr)
        return 2
    print(report.summary())
    print(f"wrote {args.out}")
    return 0
