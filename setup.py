"""The package list, found by setuptools rather than typed by hand; everything else is in pyproject.toml.

``harness.jsbsim_root`` is the repo root itself (``package-dir`` in pyproject.toml): no folder names
it, so ``find_packages`` cannot see it, and it is added by name. It carries data only (the aircraft,
engines, systems, scripts and reference figures): the root's own Python file, this one, is no module
of it.
"""
from setuptools import find_packages, setup
from setuptools.command.build_py import build_py

DATA_ONLY = "harness.jsbsim_root"


class _BuildPy(build_py):
    def find_package_modules(self, package, package_dir):
        return [] if package == DATA_ONLY else super().find_package_modules(package, package_dir)


setup(packages=[*find_packages(include=["analytic", "analytic.*", "harness", "harness.*"]), DATA_ONLY],
      cmdclass={"build_py": _BuildPy})
