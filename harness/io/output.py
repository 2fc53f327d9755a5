"""Writing results: every file lands atomically (temporary file, then rename).

An interrupted run therefore leaves either the previous file or the new one, never
a half-written one.
"""
from __future__ import annotations

import contextlib
import csv
import io
import json
import math
import os
import re
import tempfile
from collections.abc import Iterator, Mapping
from pathlib import Path
from typing import IO, TYPE_CHECKING, Any

import numpy as np
import pandas as pd

if TYPE_CHECKING:
    from harness.sim.record.timehistory import RunResult


def _umask() -> int:
    mask = os.umask(0o022)
    os.umask(mask)
    return mask


#: the mode a file written here gets: what the user's umask gives a new file, as open() would (the temporary
#: file behind each write is made 0600, and a report could not be shared without a chmod)
FILE_MODE = 0o666 & ~_umask()
#: and a folder (calibrate's staging folder, made 0700)
DIR_MODE = 0o777 & ~_umask()


@contextlib.contextmanager
def atomic_file(path: str | Path, mode: str = "wb", durable: bool = True) -> Iterator[IO[Any]]:
    """``with atomic_file(path) as f:`` writes go to a temporary file beside ``path``, renamed to it when
    the block ends without an error; on an error the temporary file goes and ``path`` is as it was.
    ``durable``: fsync first, so that the file survives a power cut too (a cache entry, which can be
    flown again, need not). ``mode``: "wb", or "w" for text (UTF-8, newlines as written)."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    os.fchmod(fd, FILE_MODE)
    try:
        with (os.fdopen(fd, mode) if "b" in mode else os.fdopen(fd, mode, encoding="utf-8", newline="")) as f:
            yield f
            if durable:
                f.flush()
                os.fsync(f.fileno())
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


def atomic_write_bytes(path: str | Path, data: bytes, durable: bool = True) -> None:
    """Write ``data`` to ``path`` through a temporary file and a rename (``atomic_file``)."""
    with atomic_file(path, "wb", durable) as f:
        f.write(data)


def atomic_write_text(path: str | Path, text: str) -> None:
    atomic_write_bytes(path, text.encode("utf-8"))


def _plain(x: Any) -> Any:
    if isinstance(x, dict):
        return {k: _plain(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [_plain(v) for v in x]
    if isinstance(x, (np.floating, np.integer)):
        return x.item()
    if isinstance(x, np.ndarray):
        return x.tolist()
    return x


def _nulled(x: Any) -> Any:
    """``x`` with every NaN and infinity as None: JSON has no such numbers, and a reader's parser may refuse
    Python's ``NaN`` token (a method that cannot be built for a run has no number)."""
    if isinstance(x, dict):
        return {k: _nulled(v) for k, v in x.items()}
    if isinstance(x, list):
        return [_nulled(v) for v in x]
    if isinstance(x, float) and not math.isfinite(x):
        return None
    return x


def to_json(data: Any) -> str:
    """``data`` as standard JSON: numpy numbers as Python's, NaN and infinity as ``null``."""
    return json.dumps(_nulled(_plain(data)), indent=2, allow_nan=False)


def write_json(path: str | Path, data: Any) -> None:
    atomic_write_text(path, to_json(data) + "\n")


CSV_FLOAT_FORMAT = "%.12g"


def csv_text(df: pd.DataFrame, float_format: str = CSV_FLOAT_FORMAT, header: bool = True) -> str:
    """``df.to_csv(index=False, float_format=float_format)``, character for character, formatted a row at a
    time where every column holds numbers or words as categories: a run's time history (30 columns, a thousand
    rows or more) and a what-if's rows (a word a row is a category) then take a fraction of the time pandas'
    formatter takes, value by value."""
    got = _csv_columns(df, float_format)
    if got is None:
        return df.to_csv(index=False, float_format=float_format, header=header)
    columns, has_nan = got
    row = ",".join(piece for piece, _ in columns) + "\n"
    names = io.StringIO()
    if header:
        csv.writer(names, lineterminator="\n").writerow(df.columns)
    # the columns as Python lists, zipped into rows: faster than itertuples, the same values
    body = "".join(map(row.__mod__, zip(*(values for _, values in columns), strict=True)))
    # pandas writes a missing number as nothing (its na_rep); % writes "nan", only ever as a whole field; a frame
    # with no missing number (most time histories) skips the search through its text, and one with words has
    # its missing numbers written as nothing beforehand (a word may read "nan")
    return names.getvalue() + (_NAN_FIELD.sub("", body) if has_nan else body)


def _csv_columns(df: pd.DataFrame, float_format: str) -> tuple[list[tuple[str, list[Any]]], bool] | None:
    """Each column as its piece of the row's format and its values, and whether a number is missing where % will
    write "nan"; None where pandas must write the frame: a single column (it quotes a missing value, "", so that
    its line is not blank), nullable, sparse or object columns, categories that are not words, names that are
    not plain strings."""
    if len(df.columns) < 2 or isinstance(df.columns, pd.MultiIndex) or not all(isinstance(n, str) for n in df.columns):
        return None
    words = [isinstance(d, pd.CategoricalDtype) for d in df.dtypes]
    plain = all(w or (isinstance(d, np.dtype) and d.kind in "fiu") for d, w in zip(df.dtypes, words, strict=True))
    if not plain:
        return None
    out: list[tuple[str, list[Any]]] = []
    has_nan = False
    for name, word in zip(df.columns, words, strict=True):
        column = df[name]
        if word:
            cells = _quoted_categories(column.cat)
            if cells is None:
                return None
            out.append(("%s", [cells[k] for k in column.cat.codes.tolist()]))
        elif column.dtype.kind != "f":
            out.append(("%d", column.tolist()))
        elif any(words) and column.isna().any():
            # written as pandas writes them here, since the search for "nan" fields would find words too
            out.append(("%s", ["" if v != v else float_format % v for v in column.tolist()]))
        else:
            has_nan = has_nan or bool(column.isna().any())
            out.append((float_format, column.tolist()))
    return out, has_nan


def _quoted_categories(cat: Any) -> dict[int, str] | None:
    """A categorical column's cells by code as the csv module pandas writes through writes them (quoted where a
    word holds a comma, a quote or a line break), a missing one (code -1) as nothing; None for categories that
    are not strings."""
    if not all(isinstance(c, str) for c in cat.categories):
        return None
    cells = {-1: ""}
    for code, word in enumerate(cat.categories):
        buf = io.StringIO()
        # a second field: alone, an empty word would be written as "" (so that its line is not blank)
        csv.writer(buf, lineterminator="\n").writerow([word, ""])
        cells[code] = buf.getvalue()[:-2]
    return cells


_NAN_FIELD = re.compile(r"(?<![^,\n])nan(?![^,\n])")


#: rows formatted at once by ``write_csv``: the text of a block, not of the whole frame, is in memory
CSV_BLOCK_ROWS = 5_000


def write_csv(path: str | Path, df: pd.DataFrame) -> None:
    """``csv_text(df)`` written atomically, a block of ``CSV_BLOCK_ROWS`` rows at a time: a 100 000-case
    what-if's rows are some 250 MB of text, which a parent that keeps a few kB a case must not hold at once."""
    with atomic_file(path, "w") as f:
        for start in range(0, max(len(df), 1), CSV_BLOCK_ROWS):
            f.write(csv_text(df.iloc[start:start + CSV_BLOCK_ROWS], header=start == 0))


#: the file of a run's ``--out`` that holds JSBSim's console output, where it printed any
JSBSIM_LOG = "jsbsim.log"


def written_line(result: RunResult, out_dir: str | Path, more: tuple[str, ...] = ()) -> str:
    """The ``written: ...`` line naming what ``write_run`` (and the caller: ``more``) wrote into ``out_dir``."""
    return (f"written: {Path(out_dir) / 'timehistory.csv'}, {', '.join(('events.json', 'run.json', *more))}"
            + (f", {JSBSIM_LOG} (JSBSim's console output)" if result.jsbsim_log else "")
            + (f"; the script's outputs: {', '.join('script-output/' + n for n in result.script_outputs)}"
               if result.script_outputs else ""))


def run_files(result: RunResult, units: str = "si") -> dict[str, bytes]:
    """The files ``write_run`` writes for one JSBSim take-off, by their path inside its folder: timehistory.csv,
    events.json, run.json, JSBSim's console output where it printed any, a user's script's own outputs."""
    from harness.io.output_units import in_units
    run = {"aircraft": result.aircraft, "status": result.status, "rate_hz": result.rate_hz,
           "flown_mass_kg": result.flown_mass_kg, "conditions": result.conditions.as_dict(),
           "model": result.model.as_dict(), "gear": list(result.gear_names), "engine": result.engine,
           "checks": result.checks, "host_properties": result.host_properties}
    files = {"timehistory.csv": csv_text(in_units(result.timehistory, units)).encode("utf-8"),
             "events.json": (to_json(result.events) + "\n").encode("utf-8"),
             "run.json": (to_json(run) + "\n").encode("utf-8")}
    if result.jsbsim_log:
        # JSBSim's own console output (a script's event notices), kept out of the terminal
        files[JSBSIM_LOG] = result.jsbsim_log.encode("utf-8")
    for name, data in getattr(result, "script_outputs", {}).items():
        # what a user's script asked JSBSim to write (harness.sim.flight.userscript), kept inside --out
        files[f"script-output/{name}"] = data
    return files


def write_run(result: RunResult, out_dir: str | Path, units: str = "si") -> None:
    """DIR/timehistory.csv, DIR/events.json and DIR/run.json of one JSBSim take-off (``run_files``); ``units``:
    the time history's columns in SI or in US units (``harness.io.output_units``)."""
    write_files(out_dir, run_files(result, units))


def write_files(out_dir: str | Path, files: Mapping[str, bytes]) -> None:
    """Each of ``files`` (path inside ``out_dir`` -> bytes) written atomically, but where the file already holds
    those bytes: a report written again over itself then rewrites only what changed (its provenance)."""
    out = Path(out_dir)
    for name, data in files.items():
        path = out / name
        try:
            same = path.stat().st_size == len(data) and path.read_bytes() == data
        except OSError:
            same = False
        if not same:
            atomic_write_bytes(path, data)


def check_target(path: str | Path, field: str, folder: bool = True) -> Path:
    """``path`` as a place the command can write, checked before anything flies; ValueError naming ``field``.

    ``folder``: a folder the command writes into (made where it does not exist), else a file. Nothing is made
    here: the nearest part of the path that exists must be a folder this user may write into.
    """
    path = Path(path)
    if path.exists():
        if folder and not path.is_dir():
            raise ValueError(f"{field}: {path} is a file, not a folder")
        if not folder and path.is_dir():
            raise ValueError(f"{field}: {path} is a folder, not a file")
        writable = path if path.is_dir() else path.parent
    else:
        writable = path.parent
        while not writable.exists() and writable != writable.parent:
            writable = writable.parent
        if not writable.is_dir():
            raise ValueError(f"{field}: {path} cannot be made: {writable} is a file")
    try:            # a file made and removed: what the user may do there, whatever the mode bits say to root
        with tempfile.TemporaryFile(dir=writable):
            pass
    except OSError as exc:
        raise ValueError(f"{field}: {path} is not writable ({writable}: {exc.strerror})") from None
    if not folder and path.exists() and not os.access(path, os.W_OK):
        raise ValueError(f"{field}: {path} is not writable (permission denied)")
    return path
