"""Drives JSBSim take-offs and reconciles them with the hand methods in ``analytic``."""
from harness._version import __version__ as __version__
