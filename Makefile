# Benchmarks of the fetch-and-deliver example (benchmarks/*.py; they need matplotlib for the
# plots: pip install -e ".[bench]"). TIME_LIMIT is per analysis, in seconds.

PYTHON ?= python3
TIME_LIMIT ?= 3600

.PHONY: benchmark table1 random-injection scaling

benchmark: table1

table1:
	$(PYTHON) benchmarks/table1.py --time-limit $(TIME_LIMIT)

random-injection:
	$(PYTHON) benchmarks/random_injection.py --time-limit $(TIME_LIMIT)

scaling:
	$(PYTHON) benchmarks/scaling.py
