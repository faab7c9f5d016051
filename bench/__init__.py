"""Benchmarks: ``python -m bench`` (``make bench``). Each part returns a dict of figures
(ratios are baseline time over DT time, measured in the same process); the last line
printed is one JSON object with all of them."""
