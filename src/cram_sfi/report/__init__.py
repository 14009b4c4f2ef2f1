"""Reports: the canonical results of an analysis and their text and JSON views."""
