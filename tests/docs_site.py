"""The documentation as the site shows it: a page of ``docs/`` with its generated blocks put in.

``docs/hooks.py`` replaces each ``<!-- generated: NAME -->`` marker when MkDocs reads a page; ``page`` does
the same here, so that a test reads what a reader of the site reads without building it
(``tests/test_docs.py`` builds it).
"""
import importlib.util
from functools import cache
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
DOCS = ROOT / "docs"
README = ROOT / "README.md"


@cache
def hooks():
    spec = importlib.util.spec_from_file_location("docs_hooks", DOCS / "hooks.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def source(name):
    """The page ``docs/NAME`` as committed, markers and all."""
    return (DOCS / name).read_text()


@cache
def page(name):
    """The page ``docs/NAME`` as the site shows it: every generated block put in."""
    return hooks().expand(source(name), name)


def command_page(command):
    """The guide of ``harness COMMAND``, as the site shows it."""
    return page(f"commands/{command}.md")
