"""The real CRAM tree for the tests that run on it: found through CRAM_ROOT, else skipped."""

from __future__ import annotations

import os
from pathlib import Path

import pytest

SKIP_REASON = ("CRAM_ROOT is not set: point it at a CRAM checkout (.ci/run uses "
               "../shared/corpus/cram) to run the tests on real CRAM code")


def cram_root() -> Path:
    """The CRAM tree's root folder; skips the calling test when CRAM_ROOT is unset."""
    root = os.environ.get("CRAM_ROOT")
    if not root:
        pytest.skip(SKIP_REASON)
    path = Path(root)
    if not path.is_dir():
        pytest.fail(f"CRAM_ROOT={root} is not a directory")
    return path
