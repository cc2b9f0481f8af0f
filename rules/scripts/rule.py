"""Run the ``micromacro.pipeline`` function of the Snakemake rule (:func:`micromacro.pipeline.run_rule`).

Every rule of the workflow uses this one script, so a rule is wiring only: its
name selects the function (a generic stage, or the stage a scene declares), and
its input, output, params, log and threads are passed as keyword arguments. Threads are fixed before numba is imported.
"""
import os

os.environ["NUMBA_NUM_THREADS"] = str(snakemake.threads)  # noqa: F821 (injected by Snakemake)

from micromacro.pipeline import run_rule  # noqa: E402

run_rule(snakemake)  # noqa: F821
