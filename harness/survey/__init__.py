"""Surveys of the jsbsim package: every stock aircraft and take-off script through the harness, no baseline."""
