from __future__ import annotations

from pathlib import Path

import pytest

FIXTURES = Path(__file__).parent / "fixtures"
SHARED_PHOTOS = Path(__file__).resolve().parents[1].parent / "shared" / "photos"


@pytest.fixture
def write(tmp_path):
    """Write a knowledge file into a temporary folder and return its path."""

    def _write(name: str, text: str) -> Path:
        path = tmp_path / name
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(text)
        return path

    return _write


# property-based tests draw the same examples on every run (a fixed seed), so a CI failure reproduces
from hypothesis import settings  # noqa: E402

settings.register_profile("kbpaint", derandomize=True)
settings.load_profile("kbpaint")
