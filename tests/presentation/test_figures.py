"""The report's figures as a reader sees them: no tick labels on top of each other, no
value label cut at the frame.

Source: matplotlib's own layout (each text's extent on the drawn canvas). Each check is also run
on the figure drawn with matplotlib's defaults (a negative control), so that it is seen to fail there.
"""
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

from analytic import builtin_case, euler, ode_reference
from harness.presentation.figures.methods import euler_convergence_figure, ground_roll_bars_figure
from harness.report.document_example import EULER_STEPS_S


def overlapping_tick_labels(ax):
    """Pairs of drawn tick labels (major and minor, each axis) whose extents overlap."""
    fig = ax.figure
    fig.canvas.draw()
    renderer = fig.canvas.get_renderer()
    pairs = []
    for axis, (lo, hi) in ((ax.xaxis, ax.get_xlim()), (ax.yaxis, ax.get_ylim())):
        ticks = axis.get_major_ticks() + axis.get_minor_ticks()
        shown = [t.label1 for t in ticks if t.label1.get_visible() and t.label1.get_text()
                 and min(lo, hi) <= t.get_loc() <= max(lo, hi)]
        boxes = [(t.get_text(), t.get_window_extent(renderer)) for t in shown]
        pairs += [(a, b) for i, (a, ba) in enumerate(boxes) for b, bb in boxes[i + 1:] if ba.overlaps(bb)]
    return pairs


def labels_outside_the_axes(ax):
    fig = ax.figure
    fig.canvas.draw()
    renderer = fig.canvas.get_renderer()
    frame = ax.get_window_extent(renderer)
    return [t.get_text() for t in ax.texts if t.get_window_extent(renderer).y1 > frame.y1 + 0.5]


def test_euler_convergence_tick_labels_do_not_run_into_each_other():
    case = builtin_case()
    rolls = [euler(case, dt_s=dt) for dt in EULER_STEPS_S]
    fig, _ = euler_convergence_figure(EULER_STEPS_S, rolls, ode_reference(case))
    assert overlapping_tick_labels(fig.axes[0]) == []
    plt.close(fig)


def test_the_tick_check_sees_crowded_labels():
    # the same axes with matplotlib's default log labels on a range under two decades
    fig, ax = plt.subplots(figsize=(6, 4.5))
    ax.loglog(EULER_STEPS_S, np.asarray(EULER_STEPS_S) * 3.0, "o-")
    assert overlapping_tick_labels(ax) != []
    plt.close(fig)


def test_bar_value_labels_stay_inside_the_frame():
    values = [232.2, 297.3, 308.4, 305.7, 384.1]
    fig = ground_roll_bars_figure([f"m{i}" for i in range(5)], values, ["C0"] * 5, 264.0, "t")
    assert labels_outside_the_axes(fig.axes[0]) == []
    ax = fig.axes[0]
    ax.set_ylim(0.0, max(values))           # the frame as matplotlib sets it: up to the tallest bar
    assert labels_outside_the_axes(ax) == ["384"]
    plt.close(fig)
