"""harness.io.output.csv_text: the text pandas' to_csv writes, character for character.

The fast row formatter writes every run's time history; pandas' own formatter is the
independent reference it must equal, for any numbers, missing ones and names included.
"""
import numpy as np
import pandas as pd
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp

from harness.io.output import CSV_FLOAT_FORMAT, csv_text


def _pandas(df):
    return df.to_csv(index=False, float_format=CSV_FLOAT_FORMAT)


@settings(max_examples=60, deadline=None)
@given(hnp.arrays(np.float64, hnp.array_shapes(min_dims=2, max_dims=2, min_side=0, max_side=12),
                  elements=st.floats(allow_nan=True, allow_infinity=True, width=64)),
       st.lists(st.integers(-10**12, 10**12), min_size=0, max_size=12))
def test_csv_text_is_pandas_to_csv_for_any_numbers(values, ints):
    df = pd.DataFrame(values, columns=[f"c{i}" for i in range(values.shape[1])])
    if len(ints) >= len(df) and len(df.columns):
        df["n"] = np.array(ints[:len(df)], dtype=np.int64)
    assert csv_text(df) == _pandas(df)


def test_csv_text_quotes_names_and_keeps_what_it_cannot_format_to_pandas():
    df = pd.DataFrame({"t_s": [0.0, -0.0, 1e-300], "a,b": [np.nan, np.inf, -np.inf], 'say "x"': [1, 2, 3]})
    assert csv_text(df) == _pandas(df)
    assert csv_text(df).splitlines()[0] == 't_s,"a,b","say ""x"""'
    assert csv_text(df.iloc[:0]) == _pandas(df.iloc[:0])
    one = pd.DataFrame({"a": [np.nan, 1.5]})           # pandas writes the missing one as "" here
    assert csv_text(one) == _pandas(one) == 'a\n""\n1.5\n'
    text = df.assign(note=["x", "y", "z"])
    assert csv_text(text) == _pandas(text)


_WORDS = st.one_of(st.none(), st.sampled_from(["ok", "", "nan", "a,b", 'say "x"', "line\nbreak", "x\ry", " sp ",
                                                 "failed: mass_kg = 1000.0, mu = 0.4: not reached"]),
                   st.text(max_size=6))


@settings(max_examples=60, deadline=None)
@given(st.lists(st.tuples(_WORDS, st.floats(allow_nan=True, allow_infinity=True, width=64), _WORDS),
                min_size=0, max_size=12))
def test_csv_text_is_pandas_to_csv_for_words_as_categories_beside_numbers(rows):
    # a what-if's rows: its words (method, status, surface) are categories, quoted as the csv module quotes them,
    # a missing one written as nothing, and a missing number as nothing though a word may read "nan"
    df = pd.DataFrame({"method": pd.Categorical([r[0] for r in rows]), "s_m": np.array([r[1] for r in rows]),
                       "status": pd.Categorical([r[2] for r in rows]), "n": np.arange(len(rows))})
    assert csv_text(df) == _pandas(df)
    assert csv_text(df, header=False) == df.to_csv(index=False, float_format=CSV_FLOAT_FORMAT, header=False)


def test_csv_text_leaves_categories_of_numbers_to_pandas():
    df = pd.DataFrame({"surface": pd.Categorical([1.5, 2.5, None]), "s_m": [1.0, np.nan, 3.0]})
    assert csv_text(df) == _pandas(df)


def test_csv_text_leaves_nullable_sparse_and_odd_names_to_pandas():
    nullable = pd.DataFrame({"a": pd.array([1, None, 3], dtype="Int64"), "b": [0.5, np.nan, 2.0]})
    sparse = pd.DataFrame({"a": pd.arrays.SparseArray([0.0, 1.0, 0.0]), "b": [1.0, 2.0, 3.0]})
    float_names = pd.DataFrame([[1.0, 2.0]], columns=[0.1, 2.5])
    two_rows = pd.DataFrame([[1.0, 2.0]], columns=pd.MultiIndex.from_tuples([("x", "a"), ("x", "b")]))
    for df in (nullable, sparse, float_names, two_rows):
        assert csv_text(df) == _pandas(df)


def test_write_csv_in_blocks_is_the_whole_frames_text(tmp_path, monkeypatch):
    # the CSV goes out a block of rows at a time; the file is what pandas writes whole
    from harness.io import output
    monkeypatch.setattr(output, "CSV_BLOCK_ROWS", 7)
    words = pd.DataFrame({"mass_kg": np.linspace(900.0, 1100.0, 23),
                          "method": pd.Categorical(["eq5", "ode"] * 11 + [None]),
                          "s_m": np.r_[np.nan, np.arange(22.0) * 1.25],
                          "status": ["ok"] * 22 + ["failed, it says why"]})
    numbers = pd.DataFrame({"t_s": np.arange(30) / 120.0, "n": np.arange(30)})
    for name, df in (("words", words), ("numbers", numbers), ("empty", words.iloc[:0])):
        output.write_csv(tmp_path / f"{name}.csv", df)
        assert (tmp_path / f"{name}.csv").read_text() == df.to_csv(index=False, float_format=CSV_FLOAT_FORMAT), name
    assert [p.name for p in tmp_path.iterdir() if p.name.startswith(".")] == []     # no temporary file left


def test_an_interrupted_write_csv_leaves_the_previous_file(tmp_path, monkeypatch):
    from harness.io import output
    path = tmp_path / "w.csv"
    path.write_text("before\n")
    monkeypatch.setattr(output, "CSV_BLOCK_ROWS", 2)
    calls = []

    def failing(df, float_format=CSV_FLOAT_FORMAT, header=True):
        calls.append(len(df))
        if len(calls) == 2:
            raise KeyboardInterrupt
        return csv_text(df, float_format, header)
    monkeypatch.setattr(output, "csv_text", failing)
    with pytest.raises(KeyboardInterrupt):
        output.write_csv(path, pd.DataFrame({"a": np.arange(5.0), "b": np.arange(5)}))
    assert path.read_text() == "before\n" and len(list(tmp_path.iterdir())) == 1
