"""The nightly regression: its suite of cases and their comparison with the committed baseline."""
