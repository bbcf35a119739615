"""The speed benchmarks (``make bench``, ``python scripts/bench.py``): each figure beside its
reference in the same run."""
