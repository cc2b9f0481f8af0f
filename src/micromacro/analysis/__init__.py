"""Analyses shared by every scene: the steady window and block errors (:mod:`.steady`), the bulk of a
wall-bounded cell (:mod:`.bulk`), pooled-contact polar distributions (:mod:`.polar`), the fits of a steady
table (:mod:`.fitting`) and the verdict of a comparison with a paper (:mod:`.compare`)."""
from micromacro.analysis.compare import VERDICTS, comparison_row, comparison_table, verdict

__all__ = ["VERDICTS", "comparison_row", "comparison_table", "verdict"]
