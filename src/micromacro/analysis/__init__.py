"""Analyses shared by every scene: the verdict of a comparison with a paper (:mod:`.compare`)."""
from micromacro.analysis.compare import VERDICTS, comparison_row, comparison_table, verdict

__all__ = ["VERDICTS", "comparison_row", "comparison_table", "verdict"]
