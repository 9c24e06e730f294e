"""The docs stand alone and say what the code does: defaults read from the code, equations
restated, nothing outside the repository or about one machine."""

from __future__ import annotations

import dataclasses
import re
from pathlib import Path

import pytest

from cocarry.parameter_docs import MARKER, refresh_tables
from cocarry.scenario.scenario import Scenario

ROOT = Path(__file__).parents[2]
DOCS = [*sorted((ROOT / "docs").glob("*.md")), ROOT / "README.md"]
# A backticked parameter key followed by its value: "`human.anticipation_s` (0.3 s",
# "`human.stiffness_xy`, 150 N/m", "`control.mass_share` = 0.5".
MENTION = re.compile(
    r"`((?:human|control|planner|robot|table|walking|roles)\.[a-z0-9_.]+)`\s*[,(=:]?\s*\(?"
    r"(-?\d+(?:\.\d+)?)(?![\d.]*\s*%)"
)


def _default(key: str) -> object:
    obj: object = Scenario()
    for part in key.split("."):
        obj = getattr(obj, part)
    return obj


# Relative paths a doc names: Markdown link targets, and backticked paths that go up a folder.
LINK = re.compile(r"\]\(([^)#\s]+)")
UPWARD = re.compile(r"`((?:\.\./)+[^`\s]*)`")


@pytest.mark.parametrize("doc", DOCS, ids=lambda p: p.name)
def test_no_doc_points_outside_the_repository_or_at_one_machine(doc: Path) -> None:
    text = doc.read_text(encoding="utf-8")
    for target in [*LINK.findall(text), *UPWARD.findall(text)]:
        if "://" in target:
            continue
        resolved = (doc.parent / target).resolve()
        assert resolved.is_relative_to(ROOT.resolve()), f"{doc.name} points outside: {target}"
    # The paper's digest is not in the repository: the docs restate what they need of it.
    for phrase in ("DIGEST.md", "this machine", "this 2-core"):
        assert phrase not in text, f"{doc.name} mentions {phrase!r}"
    assert not re.search(r"\((?:works|fails) here", text), doc.name


def test_the_outside_check_catches_a_path_above_the_repository() -> None:
    doc = ROOT / "docs" / "control.md"
    outside = "../" * (len(doc.relative_to(ROOT).parts) + 1) + "elsewhere/notes.md"
    assert not (doc.parent / outside).resolve().is_relative_to(ROOT.resolve())
    assert LINK.findall(f"see [notes]({outside})") == [outside]
    assert UPWARD.findall(f"read `{outside}`") == [outside]


@pytest.mark.parametrize("doc", DOCS, ids=lambda p: p.name)
def test_the_tables_of_defaults_are_current(doc: Path) -> None:
    text = doc.read_text(encoding="utf-8")
    assert refresh_tables(text) == text, f"{doc.name} is stale: run python tools/doc_tables.py"


def test_every_default_mentioned_in_the_docs_is_the_codes() -> None:
    checked = 0
    for doc in DOCS:
        text = MARKER.sub("", doc.read_text(encoding="utf-8"))  # the tables are checked above
        for key, number in MENTION.findall(text):
            value = _default(key)
            if isinstance(value, tuple):
                value = value[0]  # "(`planner.proactive.rest_velocity`, 0.04 m/s, ...)"
            if isinstance(value, bool) or not isinstance(value, int | float):
                continue
            assert float(number) == pytest.approx(float(value)), f"{doc.name}: {key} = {number}"
            checked += 1
    assert checked >= 20  # the partner's and the controller's defaults, at least


def test_the_partner_and_control_docs_list_every_parameter() -> None:
    partner = (ROOT / "docs" / "partner.md").read_text(encoding="utf-8")
    for f in dataclasses.fields(Scenario().human):
        assert f"`human.{f.name}`" in partner
    control = (ROOT / "docs" / "control.md").read_text(encoding="utf-8")
    assert "<!-- defaults: control -->" in control and "<!-- defaults: planner -->" in control


def test_control_md_restates_the_papers_equations() -> None:
    control = (ROOT / "docs" / "control.md").read_text(encoding="utf-8")
    for number in ("(3)", "(4)", "(5)", "(6)", "(7)", "(9)", "(10)", "(11)"):
        assert f"**{number}" in control, number
    assert "F = -B dX + K (X0 - X)" in control
    assert "X0 = K^-1 (M (ddXd - G) + B dXd + K Xd)" in control
