"""Studies over many cases: what-if grids, sampled what-ifs and their spread, the runway limit."""
