"""Defaults every command shares (imported by the parser and the commands alike)."""
from harness.sim.model.aircraft import DEFAULT_AIRCRAFT

__all__ = ["DEFAULT_AIRCRAFT"]
