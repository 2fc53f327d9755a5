"""Where the project's JSBSim root is: the package data of an install, or the checkout."""
from functools import lru_cache
from importlib import resources
from pathlib import Path


def _jsbsim_root() -> Path:
    """The project's JSBSim root (aircraft/, engine/, systems/, scripts/, reference/).

    Installed, it is the package data ``harness/jsbsim_root`` (pyproject maps the checkout's
    top-level folders into it); in a checkout (an editable install, or the source on
    ``sys.path``), where that folder does not exist, the checkout itself.
    """
    # the data subpackage has no __init__.py of its own, so it is reached through its parent
    root = Path(str(resources.files("harness") / "jsbsim_root"))
    if (root / "scripts" / "takeoff.xml").is_file():
        return root
    return Path(__file__).resolve().parents[2]


JSBSIM_ROOT = _jsbsim_root()
#: a git checkout of the project (where the committed baseline may be rewritten), or None
CHECKOUT = JSBSIM_ROOT if (JSBSIM_ROOT / ".git").exists() else None


@lru_cache(maxsize=1)
def package_root() -> Path:
    """The jsbsim wheel's own root (its stock aircraft, engines and systems): beside the jsbsim module, where the
    wheel puts it. ``jsbsim.get_default_root_dir()`` only looks in the interpreter's site directories, which
    misses a jsbsim that is on ``sys.path`` another way."""
    import jsbsim
    beside = Path(jsbsim.__file__).resolve().parent
    return beside if (beside / "aircraft").is_dir() else Path(jsbsim.get_default_root_dir())
