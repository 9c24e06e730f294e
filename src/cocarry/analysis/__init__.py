"""Logs, metrics, comparisons and figures of runs: they only consume the log schema."""

from cocarry.analysis.comparison import comparison_table, gap_closed
from cocarry.analysis.log_schema import ALL_COLUMNS, SCHEMA_VERSION, Column, schema_markdown
from cocarry.analysis.metrics import summarize
from cocarry.analysis.run_log import RunRecorder, load_log, save_log

__all__ = [
    "ALL_COLUMNS",
    "SCHEMA_VERSION",
    "Column",
    "RunRecorder",
    "comparison_table",
    "gap_closed",
    "load_log",
    "save_log",
    "schema_markdown",
    "summarize",
]
