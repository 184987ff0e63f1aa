"""Where the shared Kautham corpus is (../shared beside the repository), and the mark that skips a
test without it; the test modules import these names rather than computing the paths again."""

from __future__ import annotations

from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]                 # the repository
SHARED = ROOT.parent / "shared"
CORPUS = SHARED / "kautham-demos"
DEMOS = CORPUS / "demos" / "OMPL_geo_demos"                # Kautham's problem files
MODELS = CORPUS / "demos" / "models"                       # their robots and obstacles
EXPECTED = CORPUS / "expected"                             # Kautham's own Confs and verdicts
WAREHOUSE = DEMOS / "Tiago_warehouse"

needs_corpus = pytest.mark.skipif(not DEMOS.is_dir(), reason="the shared Kautham corpus is not present")
