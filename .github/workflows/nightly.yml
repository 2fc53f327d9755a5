# The nightly regression of the README ("Nightly regression: `harness nightly`, `harness history`"):
# the committed suite against the committed baseline, its JUnit file published as test results,
# the nightly page and the report uploaded, and the history database carried from night to night.
# The GitLab CI recipe of the same steps is docs/ci.md. tests/regression/test_workflow.py reads this file: every
# `harness ...` line must parse with the CLI's own parser, the paths must agree from step to step,
# and its `harness nightly` line is run in the test suite.
name: nightly

on:
  schedule:
    - cron: "17 3 * * *"        # every night at 03:17 UTC (off the full hour, when GitHub's queue is long)
  workflow_dispatch:             # and by hand, from the Actions tab

permissions:
  contents: read
  checks: write                  # the JUnit report's check run

concurrency:                     # one nightly at a time: each continues the history the last one saved
  group: nightly
  cancel-in-progress: false

jobs:
  nightly:
    runs-on: ubuntu-latest
    timeout-minutes: 60
    steps:
      - uses: actions/checkout@v4

      - uses: actions/setup-python@v5
        with:
          python-version: "3.11"
          cache: pip                           # pip's downloads, keyed by the dependencies' one file
          cache-dependency-path: pyproject.toml

      - name: Install
        id: install
        # editable, as `make` installs it: the aircraft and the baseline are read from the checkout, and
        # the nightly's provenance names this commit (a wheel's copy in site-packages is no git checkout,
        # and "why it moved" could not say "commit a -> b")
        run: pip install -e .

      # The history database comes back from the actions cache, not from the previous run's artifact:
      # restoring needs no token, no query for the last run's id and no third-party action, and a
      # cache entry is written once, so each run saves under a key of its own (the run's id) and the
      # next restores the newest by the prefix. A cache unused for 7 days is evicted: a nightly that
      # stops for a week starts a new history (the nightly artifact below keeps a copy of each).
      - name: Restore the history database
        uses: actions/cache/restore@v4
        with:
          path: results/history.sqlite
          key: nightly-history-${{ github.run_id }}-${{ github.run_attempt }}
          restore-keys: nightly-history-

      # Exit 1 when a figure moved or an invariant broke, 2 when it cannot run: the step fails, the
      # steps below still run (if: always()), and the job then ends as failed.
      - name: Nightly regression
        id: nightly
        run: harness nightly --history results/history.sqlite --junit results/nightly/junit.xml --out results/nightly

      - name: Report
        if: always() && steps.install.outcome == 'success'
        run: harness report --out results/report

      - name: Publish the test results
        if: always()
        uses: mikepenz/action-junit-report@v5
        with:
          report_paths: results/nightly/junit.xml
          check_name: nightly regression

      - name: Upload the nightly page
        if: always()
        uses: actions/upload-artifact@v4
        with:
          name: nightly
          path: |
            results/nightly/
            results/history.sqlite

      - name: Upload the report
        if: always()
        uses: actions/upload-artifact@v4
        with:
          name: report
          path: results/report/report.html

      - name: Save the history database
        if: always()
        uses: actions/cache/save@v4
        with:
          path: results/history.sqlite
          key: nightly-history-${{ github.run_id }}-${{ github.run_attempt }}
