"""The documentation stands alone: users of the repository have no pages outside it."""

import re
from pathlib import Path

import pytest

ROOT = Path(__file__).parent.parent
PAGES = [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md")),
         *sorted((ROOT / "examples").glob("*/README.md"))]


@pytest.mark.parametrize("page", PAGES, ids=lambda page: str(page.relative_to(ROOT)))
def test_a_page_cites_no_document_outside_the_repository(page):
    text = page.read_text()
    cited = re.findall(r"CPL\.md|DESIGN\.md|BENCHMARK\.md|\.\./shared|\(R\d+\)|\bR\d+\b", text)
    assert cited == [], f"{page.name} cites {sorted(set(cited))}"
