"""The nightly where teams run it: the GitHub Actions workflow
``.github/workflows/nightly.yml`` and the GitLab CI recipe of ``docs/ci.md``, held to the CLI.

Sources: the CLI's own parser (``harness.cli.build_parser``), so that a recipe cannot name an option
the harness does not have; GitHub's workflow syntax (``on.schedule[].cron``, five fields; a step's
``if: always()`` runs after a failed step, and a failed step without ``continue-on-error`` fails the
job; ``actions/cache`` entries are written once, under a new key per run, restored by a key prefix)
and GitLab's (``artifacts:reports:junit``, ``artifacts:when``, ``cache:when``,
``$CI_PIPELINE_SOURCE == "schedule"``); ``harness nightly``'s own outputs (docs/commands/nightly.md:
``DIR/nightly.md``, ``DIR/nightly.html``, ``DIR/figures.csv``, one run per nightly in the history). Each recipe's
``harness nightly`` line is run here, on the committed suite and baseline (``ci_nightly`` in
``tests/conftest.py``, the flights ``tests/regression/test_nightly.py`` checks too: flown once for both).
"""
import shlex
import xml.etree.ElementTree as ET

import ci_recipes
import pytest
from ci_recipes import option, paths_of, resolve

from harness.cli import build_parser
from harness.io import history

RECIPES = ("github", "gitlab")


def _github():
    return ci_recipes.github_workflow()


def _gitlab():
    return ci_recipes.gitlab_config()


def commands(recipe, workspace):
    """Every ``harness`` command of a recipe, as argument lists, in order."""
    if recipe == "github":
        scripts = [s["run"] for s in ci_recipes.github_steps(_github()) if "run" in s]
    else:
        scripts = [job["script"] for job in ci_recipes.gitlab_jobs(_gitlab()).values()]
    return [args for script in scripts for args in ci_recipes.harness_commands(script, workspace)]


def the(recipe, subcommand, workspace):
    [args] = [a for a in commands(recipe, workspace) if a[0] == subcommand]
    return args


def steps_using(action):
    return [s for s in ci_recipes.github_steps(_github()) if str(s.get("uses", "")).startswith(action + "@")]


def _always(step):
    return "always()" in str(step.get("if", ""))


# --- both recipes: every harness line is one the CLI takes ----------------------------------------

@pytest.mark.parametrize("recipe", RECIPES)
def test_every_harness_line_parses_with_the_clis_own_parser(recipe, tmp_path):
    found = commands(recipe, tmp_path)
    assert [a[0] for a in found] == ["nightly", "report"]       # the nightly, and the report beside it
    for args in found:
        try:
            parsed = build_parser().parse_args(args)
        except SystemExit:
            pytest.fail(f"{recipe}: `harness {' '.join(args)}` does not parse (argparse's message above)")
        assert parsed.command == args[0] and parsed.out == option(args, "--out")


def test_the_parse_check_catches_an_option_the_cli_does_not_have():
    with pytest.raises(SystemExit):
        build_parser().parse_args(ci_recipes.harness_commands(
            "harness nightly --junitxml results/nightly/junit.xml", "/tmp")[0])


def test_shell_lines_are_read_as_a_shell_reads_them(tmp_path):
    script = "# a comment\nharness nightly --out ${{ github.workspace }}/n \\\n  --junit $CI_PROJECT_DIR/j.xml\nls\n"
    assert ci_recipes.harness_commands(script, tmp_path) == [
        ["nightly", "--out", f"{tmp_path}/n", "--junit", f"{tmp_path}/j.xml"]]


# --- GitHub Actions ---------------------------------------------------------------------------------

def test_the_workflow_runs_every_night_and_by_hand():
    triggers = ci_recipes.github_triggers(_github())
    crons = [entry["cron"] for entry in triggers["schedule"]]
    assert crons and all(len(c.split()) == 5 for c in crons)        # minute hour day month weekday
    assert "workflow_dispatch" in triggers


def test_the_workflow_installs_python_3_11_and_the_project():
    [setup] = steps_using("actions/setup-python")
    assert str(setup["with"]["python-version"]) == "3.11"
    assert steps_using("actions/checkout")
    runs = [line for s in ci_recipes.github_steps(_github()) if "run" in s for line in ci_recipes.shell_lines(s["run"])]
    assert any(line.startswith("pip install") and "." in shlex.split(line) for line in runs)   # the checkout


def test_the_published_junit_file_is_the_one_the_nightly_writes(tmp_path):
    nightly = the("github", "nightly", tmp_path)
    [publish] = steps_using("mikepenz/action-junit-report")
    assert publish["uses"].split("@")[1] == "v5"                            # pinned to a major version
    assert _always(publish)
    assert [resolve(p, tmp_path) for p in paths_of(publish["with"]["report_paths"])] == [
        resolve(option(nightly, "--junit"), tmp_path)]


def test_the_artifacts_are_the_folders_given_to_out(tmp_path):
    nightly, report = the("github", "nightly", tmp_path), the("github", "report", tmp_path)
    uploads = steps_using("actions/upload-artifact")
    assert uploads and all(s["uses"].endswith("@v4") and _always(s) for s in uploads)
    uploaded = {s["with"]["name"]: [resolve(p, tmp_path) for p in paths_of(s["with"]["path"])] for s in uploads}
    nightly_out, report_out = resolve(option(nightly, "--out"), tmp_path), resolve(option(report, "--out"), tmp_path)
    assert nightly_out in uploaded["nightly"]                           # the nightly's page folder, whole
    assert report_out / "report.html" in uploaded["report"]             # harness report's DIR/report.html
    for paths in uploaded.values():                                     # nothing that no command writes
        for p in paths:
            assert p in (nightly_out, resolve(option(nightly, "--history"), tmp_path)) or p.parent == report_out, p


def test_the_history_is_restored_before_the_nightly_and_saved_after_it_whatever_its_exit(tmp_path):
    steps = ci_recipes.github_steps(_github())
    nightly_args = the("github", "nightly", tmp_path)
    [at] = [i for i, s in enumerate(steps) if "run" in s and "harness nightly" in s["run"]]
    [restore], [save] = steps_using("actions/cache/restore"), steps_using("actions/cache/save")
    db = resolve(option(nightly_args, "--history"), tmp_path)
    for step in (restore, save):
        assert [resolve(p, tmp_path) for p in paths_of(step["with"]["path"])] == [db]
    assert steps.index(restore) < at < steps.index(save) and _always(save)
    # a cache entry is never overwritten: a key of its own per run, the last one found by its prefix
    key, prefix = restore["with"]["key"], restore["with"]["restore-keys"].strip()
    assert save["with"]["key"] == key and key.startswith(prefix) and "github.run_id" in key


def test_the_job_fails_when_the_nightly_fails_after_publishing_and_uploading():
    steps = ci_recipes.github_steps(_github())
    [at] = [i for i, s in enumerate(steps) if "run" in s and "harness nightly" in s["run"]]
    assert not steps[at].get("continue-on-error")                   # exit 1 or 2 fails the step, so the job
    assert steps[at + 1:] and all(_always(s) for s in steps[at + 1:])


# --- GitLab CI (docs/ci.md) -------------------------------------------------------------------------

def test_the_gitlab_pipeline_runs_on_a_schedule():
    config = _gitlab()
    rules = [r["if"] for r in config["workflow"]["rules"]]
    assert '$CI_PIPELINE_SOURCE == "schedule"' in rules
    jobs = ci_recipes.gitlab_jobs(config)
    assert all(str(j["image"]) == "python:3.11" for j in jobs.values())
    assert all(any(line.startswith("pip install") for line in ci_recipes.shell_lines(j["script"]))
               for j in jobs.values())


def test_the_gitlab_reports_artifacts_and_cache_are_the_commands_paths(tmp_path):
    jobs = ci_recipes.gitlab_jobs(_gitlab())
    [nightly_job] = [j for j in jobs.values() if "harness nightly" in "\n".join(j["script"])]
    [report_job] = [j for j in jobs.values() if "harness report" in "\n".join(j["script"])]
    nightly, report = the("gitlab", "nightly", tmp_path), the("gitlab", "report", tmp_path)
    # the nightly is the job's last command: nothing after it is skipped when it fails
    assert ci_recipes.shell_lines(nightly_job["script"])[-1].startswith("harness nightly")
    art = nightly_job["artifacts"]
    assert art["when"] == "always" and report_job["artifacts"]["when"] == "always"
    assert resolve(art["reports"]["junit"], tmp_path) == resolve(option(nightly, "--junit"), tmp_path)
    assert resolve(option(nightly, "--out"), tmp_path) in [resolve(p, tmp_path) for p in art["paths"]]
    assert [resolve(p, tmp_path) for p in report_job["artifacts"]["paths"]] == [
        resolve(option(report, "--out"), tmp_path) / "report.html"]
    cache = nightly_job["cache"]
    assert cache["when"] == "always"
    assert [resolve(p, tmp_path) for p in cache["paths"]] == [resolve(option(nightly, "--history"), tmp_path)]


# --- run here: the recipes' nightly on the committed suite and baseline ------------------------------

@pytest.mark.jsbsim
def test_the_workflows_nightly_writes_what_its_steps_publish_upload_and_save(ci_nightly):
    workspace, args, got = ci_nightly
    assert got.returncode == 0, got.stderr[-3000:]
    [publish] = steps_using("mikepenz/action-junit-report")
    [junit] = [resolve(p, workspace) for p in paths_of(publish["with"]["report_paths"])]
    suite = ET.parse(junit).getroot().find("testsuite")
    assert int(suite.get("failures")) == 0 and int(suite.get("tests")) > 1000
    [upload] = [s for s in steps_using("actions/upload-artifact") if s["with"]["name"] == "nightly"]
    uploaded = [resolve(p, workspace) for p in paths_of(upload["with"]["path"])]
    assert all(p.exists() for p in uploaded), uploaded
    folder = resolve(option(args, "--out"), workspace)
    assert folder in uploaded and {"nightly.md", "nightly.html", "figures.csv"} <= {p.name for p in folder.iterdir()}
    [save] = steps_using("actions/cache/save")
    [db] = [resolve(p, workspace) for p in paths_of(save["with"]["path"])]
    runs = history.runs(db)                                 # the one run this night adds to the history
    assert list(runs.kind) == ["nightly"] and list(runs.exit_code) == [0]


@pytest.mark.jsbsim
def test_the_gitlab_nightly_is_the_workflows_and_writes_what_it_keeps(ci_nightly):
    workspace, args, got = ci_nightly
    # the same command: the one run above is the GitLab job's too (no second flight of the suite)
    assert ci_recipes.nightly_commands(workspace)["gitlab"] == args
    assert got.returncode == 0, got.stderr[-3000:]
    [job] = [j for j in ci_recipes.gitlab_jobs(_gitlab()).values() if "harness nightly" in "\n".join(j["script"])]
    assert resolve(job["artifacts"]["reports"]["junit"], workspace).is_file()
    for p in job["artifacts"]["paths"] + job["cache"]["paths"]:
        assert resolve(p, workspace).exists(), p
    assert (resolve(job["artifacts"]["paths"][0], workspace) / "nightly.html").is_file()
