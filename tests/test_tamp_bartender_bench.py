"""benchmarks/tamp_bartender.py: the success count and the section's text (no solve runs here)."""

from __future__ import annotations

import importlib
import sys
from pathlib import Path

BENCH = Path(__file__).resolve().parents[1] / "benchmarks"


def _module():
    sys.path.insert(0, str(BENCH))
    try:
        return importlib.import_module("tamp_bartender")
    finally:
        sys.path.remove(str(BENCH))


def _row(seed, solved=True, valid=True, wall=5.0):
    r = {"seed": seed, "solved": solved, "valid": valid, "wall": wall, "code": 0 if solved else 1}
    if solved:
        r.update(task=0.3, motion=3.0, validation=0.2, steps=17, plans=1)
    else:
        r["error"] = "no refinable plan"
    return r


def test_success_counts_solved_and_validated_seeds_and_names_the_others():
    tb = _module()
    rows = [_row(1), _row(2, valid=False), _row(3, solved=False, valid=None), _row(4)]
    text = "\n".join(tb.success(rows, "Success"))
    assert "2 of 4 seeds (seeds 1–4)" in text
    assert "seed 2 (validate rejected)" in text and "seed 3 (no refinable plan)" in text
    assert "1: 5.0, 2: 5.0, 3: 5.0, 4: 5.0" in text


def test_section_has_the_command_the_targets_and_the_extra_config_without_targets(tmp_path):
    tb = _module()
    rows = [_row(s, wall=4.0 + s) for s in (1, 2, 3)]
    extra = (tmp_path / "two.xml", [_row(1, wall=12.0)])
    text = tb.section([([], rows)], "python benchmarks/tamp_bartender.py --success 3", tmp_path / "bar.xml",
                      runs=rows, extra=extra)
    assert text.startswith("## TAMP: bartender\n") and "`python benchmarks/tamp_bartender.py --success 3`" in text
    assert "**6.00 s** end to end" in text and "end to end under 10 s (met)" in text
    assert "3 of 3 seeds" in text
    head, tail = text.split("### `")
    assert "two.xml" in tail and "**12.00 s**" in tail and "Targets" not in tail
