"""The package list, found by setuptools rather than typed by hand; everything else is in pyproject.toml.

``harness.jsbsim_root`` is the repo root itself (``package-dir`` in pyproject.toml): no folder names
it, so ``find_packages`` cannot see it, and it is added by name. It carries data only (the aircraft,
engines, systems, scripts and reference figures): the root's own Python file, this one, is no module
of it.
"""
from pathlib import Path

from setuptools import find_packages, setup
from setuptools.command.build_py import build_py

DATA_ONLY = "harness.jsbsim_root"
TOP_PACKAGES = ("analytic", "harness")


class _BuildPy(build_py):
    def run(self):
        super().run()
        # setuptools copies modules into build/lib and keeps there any it copied before: a module moved or
        # deleted since the last build would ship in the wheel beside its successor. What this build did not
        # put there goes
        built = {Path(p).resolve() for p in self.get_outputs(include_bytecode=False)}
        for top in TOP_PACKAGES:
            for path in sorted((Path(self.build_lib) / top).rglob("*")):
                if path.is_file() and path.resolve() not in built:
                    path.unlink()

    def find_package_modules(self, package, package_dir):
        return [] if package == DATA_ONLY else super().find_package_modules(package, package_dir)


setup(packages=[*find_packages(include=[p for top in TOP_PACKAGES for p in (top, f"{top}.*")]), DATA_ONLY],
      cmdclass={"build_py": _BuildPy})
