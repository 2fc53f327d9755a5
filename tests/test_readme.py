"""The README stays true: its key table is the code's, and it shows the two set-up commands."""
from pathlib import Path

from analytic.inputs import keys_markdown

README = (Path(__file__).resolve().parents[1] / "README.md").read_text()


def test_readme_key_table_is_the_codes():
    assert keys_markdown() in README


def test_readme_shows_the_two_commands_first():
    first_block = README.split("```")[1]
    assert "make report" in first_block and "make test" in first_block


def test_readme_names_every_option_of_every_command():
    # the CLI's own parser is the source: each subcommand and each of its options appears in the README
    import argparse

    from harness.cli import build_parser
    parser = build_parser()
    sub = next(a for a in parser._actions if isinstance(a, argparse._SubParsersAction))
    # the options of `harness` itself (--version), then each subcommand's
    missing = [o for action in parser._actions for o in action.option_strings
               if o.startswith("--") and o != "--help" and f"harness {o}" not in README]
    for name, p in sub.choices.items():
        if f"harness {name}" not in README:
            missing.append(f"harness {name}")
        for action in p._actions:
            if action.help == argparse.SUPPRESS:
                continue
            missing += [f"{name} {o}" for o in action.option_strings if o.startswith("--") and o != "--help"
                        and o not in README]
    assert missing == []
