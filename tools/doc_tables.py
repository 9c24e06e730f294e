"""Regenerate the tables of defaults in docs/*.md from the code (cocarry.parameter_docs)."""

from __future__ import annotations

from pathlib import Path

from cocarry.parameter_docs import refresh_tables

DOCS = Path(__file__).resolve().parents[1] / "docs"

if __name__ == "__main__":
    for doc in sorted(DOCS.glob("*.md")):
        text = doc.read_text(encoding="utf-8")
        new = refresh_tables(text)
        if new != text:
            doc.write_text(new, encoding="utf-8")
            print(f"updated {doc}")
