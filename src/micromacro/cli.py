"""The ``micromacro`` console script.

Subcommands are thin: each hands its remaining arguments to one module's
``main(argv)``, so the libraries stay importable without the CLI.

- ``micromacro bench [cg]`` -- engine (R2, R3) or coarse-graining benchmark
- ``micromacro fit LAW DATA.csv ...`` -- fit a registered law to a user's table
- ``micromacro stages [RESULTS]`` -- wall time and particle-steps/s of every stage of a study
"""
import sys
from importlib import import_module

COMMANDS = {
    "bench": "micromacro.bench",
    "fit": "micromacro.fits.cli",
    "stages": "micromacro.stages",
}


def main(argv=None):
    argv = list(sys.argv[1:] if argv is None else argv)
    if not argv or argv[0] in {"-h", "--help"} or argv[0] not in COMMANDS:
        print(__doc__.strip())
        if argv and argv[0] not in {"-h", "--help"}:
            print(f"\nmicromacro: unknown command {argv[0]!r}; choose from {sorted(COMMANDS)}", file=sys.stderr)
            return 2
        return 0
    module = import_module(COMMANDS[argv[0]])
    return module.main(argv[1:]) or 0


if __name__ == "__main__":
    sys.exit(main())
