# Benchmarks of the fetch-and-deliver example (benchmarks/*.py; they need matplotlib for the
# plots: pip install -e ".[bench]"). TIME_LIMIT is per analysis, in seconds; REPEAT is how
# often each cached analysis of Table 1 runs (the median is kept).

PYTHON ?= python3
TIME_LIMIT ?= 3600
REPEAT ?= 1

.PHONY: benchmark table1 random-injection scaling

benchmark: table1

table1:
	$(PYTHON) benchmarks/table1.py --time-limit $(TIME_LIMIT) --repeat $(REPEAT)

random-injection:
	$(PYTHON) benchmarks/random_injection.py --time-limit $(TIME_LIMIT)

scaling:
	$(PYTHON) benchmarks/scaling.py
