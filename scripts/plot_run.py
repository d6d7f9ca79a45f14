#!/usr/bin/env python3
"""One figure of one run: the output directory of `mmbench run` or `mmbench render`, or one run
of an ablation recorded with its time series (runs/<scenario>/<controller>/seed_<n>).

    scripts/plot_run.py DIR [--out FILE] [--format png,svg]

Reads DIR/metrics.json (the run's status, metrics, health and metric windows),
DIR/timeseries.csv and the resolved scenario (DIR/scenario.resolved.yaml; for an ablation's run,
the ablation's scenarios/<scenario>.resolved.yaml): the duration, the task timeline,
robot.torque_limits, metrics.joint_speed_limits and metrics.min_coverage. Writes one figure,
time on a shared axis from 0 to the scenario's duration, top to bottom:

- the task's phases, and every metric window of metrics.json as recorded there, each with the
  metrics it scores; a window that the run recorded under metrics.min_coverage of (its metrics
  null) is grey and says so, the part of a window after the run's last row is hatched;
- the normal force on the wall, measured (wall_force) and desired (ref_fy), the time in contact
  (wall_force > 0) shaded, the contact health checks' measurements above it; the highest 0.5 %
  of the samples (impacts) may be beyond the axis, the peak then marked;
- the tool centre's position error tool - ref along x, y and z of {I} (mm);
- the base's twist (v_x, v_y, omega_z) and its lateral position and yaw in {I};
- every joint torque as a percentage of its limit (robot.torque_limits), the limits at +-100 %,
  with health.saturation_time;
- every joint speed as a percentage of its rating (metrics.joint_speed_limits), with
  health.speed_ratio.

A run that diverged is drawn up to where it stopped, a line there, the rest of the duration
hatched; the reasons of a degraded run (or a diverged one's health) are printed under the
figure with its provenance. A column missing from timeseries.csv leaves its panel empty, naming
the column, and is named on stderr. FILE defaults to DIR/run.png, written as PNG and SVG
(DIR/run.svg); a FILE alone is written in the format of its suffix; with --format, FILE with its
suffix replaced by each format. PNGs are for print, 7.5 x 11.5 in at 300 dpi (2250 x 3450
pixels), with no text under 7.5 pt, written with 256 colours (through Pillow, which matplotlib
needs): a third of the size. Exit codes: 0 success, 1 internal failure (for example
an unwritable FILE), 2 bad input (DIR is not a run: no or malformed metrics.json,
timeseries.csv or resolved scenario; an unknown format).
"""

import argparse
import io
import json
import pathlib
import re
import sys
import textwrap
import warnings

try:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np
except ImportError as error:
    sys.exit(f"plot_run: {error}; install python3-matplotlib and python3-numpy")

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from plot_ablation import InputError as FormatError  # noqa: E402
from plot_ablation import apply_paper_style, parse_formats  # noqa: E402

PROGRAM = "plot_run"
FIGURE_SIZE = (7.5, 11.5)  # in: a page's width
PRINT_DPI = 300  # dots per inch of the PNG: 2250 x 3450 pixels, for print
# height of each panel, top to bottom (windows, force, error, base twist, base pose, torque,
# speed)
HEIGHT_RATIOS = [2.0, 2.2, 1.8, 1.3, 1.3, 1.8, 1.3]
# Okabe-Ito colours, told apart with every common colour-vision deficiency
XYZ_COLOURS = ["#0072B2", "#D55E00", "#009E73"]
JOINT_COLOURS = ["#0072B2", "#D55E00", "#009E73", "#CC79A7", "#E69F00", "#56B4E9", "#000000"]
MEASURED_COLOUR, DESIRED_COLOUR = "#D55E00", "black"
CONTACT_COLOUR = "0.88"
WINDOW_COLOUR, UNSCORED_COLOUR, TASK_COLOUR = "#9ecae1", "0.82", "0.9"
NO_DATA_HATCH, NO_DATA_COLOUR = "////", "0.55"
LIMIT_COLOUR = "#B2182B"
DIVERGED_COLOUR, DEGRADED_COLOUR = "#B2182B", "#B35806"
FORCE_TOP_QUANTILE = 99.5  # the force axis leaves out the highest 0.5 % of samples (impacts)
AXIS_CAP = 300.0  # % of a limit: the joint axes end here at most, the cut said in the legend
SMALL = 7.5  # pt, text inside the axes

# The metrics that each window of metrics.json scores (docs/metrics.md): the window's path, then
# (metric path, label, unit, scale). A window not listed here is drawn without values.
WINDOW_ORDER = ["run_window", "base.drive_window", "force.window", "force.tracking_window",
                "force.sse_window", "motion.final_window", "motion.hold_window"]
WINDOW_METRICS = {
    "run_window": [("force.peak", "peak force", "N", 1.0),
                   ("torque.peak", "peak |τ|", "N m", 1.0), ("torque.rms", "RMS τ", "N m", 1.0)],
    "base.drive_window": [("base.speed_mean", "mean speed", "m/s", 1.0)],
    "force.window": [("force.rmse", "RMSE", "N", 1.0), ("force.mae", "MAE", "N", 1.0)],
    "force.tracking_window": [("force.tracking_rmse", "RMSE", "N", 1.0),
                              ("force.tracking_mae", "MAE", "N", 1.0)],
    "force.sse_window": [("force.sse", "SSE", "N", 1.0)],
    "motion.final_window": [("motion.final_rmse_xyz", "RMSE x, y, z", "mm", 1e3)],
    "motion.hold_window": [("motion.steady_error_norm", "|mean error|", "mm", 1e3)],
}

TIMESERIES_COLUMNS = {  # what each panel needs; joint columns are added per joint
    "force": ["wall_force", "ref_fy"],
    "error": ["tool_x", "tool_y", "tool_z", "ref_x", "ref_y", "ref_z"],
    "twist": ["base_vx", "base_vy", "base_wz"],
    "pose": ["base_y", "base_yaw"],
}


class InputError(Exception):
    """A problem with the run directory, reported as bad input (exit code 2)."""


def note(message):
    """A message for the user on stderr."""
    print(f"{PROGRAM}: {message}", file=sys.stderr)


# ---------------------------------------------------------------------------------------------
# reading the run directory


def read_metrics(directory):
    """The parsed DIR/metrics.json; InputError when DIR is not a run's output."""
    if not directory.is_dir():
        raise InputError(f"{directory}: no such directory")
    path = directory / "metrics.json"
    if not path.is_file():
        raise InputError(f"{path}: no such file (is {directory} the --out of mmbench run?)")
    try:
        metrics = json.loads(path.read_text())
    except json.JSONDecodeError as error:
        raise InputError(f"{path}: not JSON ({error})") from error
    if not isinstance(metrics, dict) or not isinstance(metrics.get("status"), dict) or \
            "state" not in metrics["status"]:
        raise InputError(f"{path}: not a run's metrics, no status.state")
    return metrics


def resolved_scenario_path(directory):
    """DIR/scenario.resolved.yaml, or for a run of an ablation (DIR = ABL/runs/<scenario>/
    <controller>/seed_<n>) the ablation's ABL/scenarios/<scenario>.resolved.yaml."""
    own = directory / "scenario.resolved.yaml"
    if own.is_file():
        return own
    parts = directory.resolve().parts
    if len(parts) >= 4 and parts[-4] == "runs" and parts[-1].startswith("seed_"):
        ablation = directory.resolve().parents[3]
        shared = ablation / "scenarios" / f"{parts[-3]}.resolved.yaml"
        if shared.is_file():
            return shared
    raise InputError(f"{own}: no such file (is {directory} the --out of mmbench run?)")


def parse_scalar(text, path, number):
    """A value of the resolved scenario's YAML: a number, a "string", a [flow, list] of either;
    its trailing comment dropped."""
    text = text.strip()
    if text.startswith('"'):
        end = re.match(r'"((?:[^"\\]|\\.)*)"', text)
        if not end:
            raise InputError(f"{path}:{number}: unterminated string")
        return json.loads(end.group(0))
    text = text.split(" #", 1)[0].strip()
    if text.startswith("["):
        items = [item.strip() for item in text.strip("[]").split(",") if item.strip()]
        return [parse_scalar(item, path, number) for item in items]
    try:
        return float(text)
    except ValueError:
        return text


def read_resolved(path):
    """The maps and scalars of a resolved scenario as nested dicts. mmbench writes it one key a
    line, two spaces an indent, lists in flow style; the block lists of maps (the filters) are
    skipped, no figure needs them."""
    root = {}
    stack = [(-1, root)]  # (indent, map) of the maps the line may be in
    for number, line in enumerate(path.read_text().splitlines(), start=1):
        stripped = line.strip()
        if not stripped or stripped.startswith("#") or stripped.startswith("- "):
            continue
        match = re.match(r"^( *)([A-Za-z0-9_]+):(.*)$", line)
        if not match:
            raise InputError(f"{path}:{number}: not a key: value line of a resolved scenario")
        indent, key, rest = len(match.group(1)), match.group(2), match.group(3).strip()
        while stack[-1][0] >= indent:
            stack.pop()
        parent = stack[-1][1]
        if not rest or rest.startswith("#"):
            parent[key] = {}
            stack.append((indent, parent[key]))
        else:
            parent[key] = parse_scalar(rest, path, number)
    return root


def setting(scenario, dotted, path, kind=float):
    """A value of the resolved scenario by its dotted key; InputError naming it when missing."""
    value = scenario
    for key in dotted.split("."):
        if not isinstance(value, dict) or key not in value:
            raise InputError(f"{path}: no {dotted}")
        value = value[key]
    if kind is list:
        if not isinstance(value, list) or not all(isinstance(v, float) for v in value):
            raise InputError(f"{path}: {dotted} is not a list of numbers")
        return value
    if kind is float and not isinstance(value, float):
        raise InputError(f"{path}: {dotted} is not a number")
    return value


def read_timeseries(directory, wanted):
    """The columns of DIR/timeseries.csv that are in `wanted` (and t) as {name: array}, and the
    list of wanted columns that the file lacks."""
    path = directory / "timeseries.csv"
    if not path.is_file():
        raise InputError(f"{path}: no such file (a run without its time series: "
                         "ablation --timeseries none or first?)")
    with path.open() as f:
        header = f.readline().strip().split(",")
    if "t" not in header:
        raise InputError(f"{path}: no column t (not a run's time series)")
    present = ["t"] + [c for c in wanted if c in header and c != "t"]
    missing = [c for c in wanted if c not in header]
    try:
        with warnings.catch_warnings():  # a header alone: no rows, said below
            warnings.simplefilter("ignore", UserWarning)
            data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2,
                              usecols=[header.index(c) for c in present])
    except ValueError as error:
        raise InputError(f"{path}: {error}") from error
    if missing:
        note(f"{path}: no column {', '.join(missing)}; their panels are left empty")
    if not len(data):
        note(f"{path}: no rows")
    return {c: data[:, i] for i, c in enumerate(present)}, missing


def metric_windows(metrics):
    """[(path, window)] of every object named window or *_window in metrics.json, the known
    ones in the order of WINDOW_ORDER, any other after them."""
    found = []

    def walk(node, prefix):
        for key, value in node.items():
            path = f"{prefix}.{key}" if prefix else key
            if isinstance(value, dict) and (key == "window" or key.endswith("_window")) and \
                    "intervals" in value:
                found.append((path, value))
            elif isinstance(value, dict):
                walk(value, path)

    walk(metrics, "")
    rank = {p: i for i, p in enumerate(WINDOW_ORDER)}
    return sorted(found, key=lambda pw: rank.get(pw[0], len(rank)))


def metric_value(metrics, dotted):
    """The value at a dotted path of metrics.json; None when missing or null."""
    value = metrics
    for key in dotted.split("."):
        if not isinstance(value, dict):
            return None
        value = value.get(key)
    return value


# ---------------------------------------------------------------------------------------------
# drawing helpers


def format_value(value, unit, scale):
    """'0.845 N', '[11.6, 27.5, 7.6] mm' or 'null'."""
    if value is None:
        return "null"
    if isinstance(value, list):
        return ", ".join("null" if v is None else f"{scale * v:.3g}" for v in value) + f" {unit}"
    return f"{scale * value:.3g} {unit}"


def window_text(path, window, metrics, min_coverage):
    """The label of a window's bar: its name, the metrics it scores (when it has them) and how
    much of it the run recorded; and whether its metrics are scored (not null by coverage)."""
    name = path.removesuffix("_window").removesuffix(".window")
    samples, expected = window.get("samples", 0), window.get("expected", 0)
    coverage = window.get("coverage") or 0.0
    if not window["intervals"]:
        return f"{name}: empty window (no interval before the run's end)", False
    if samples == 0:
        return f"{name}: no data, 0 of {expected} rows recorded: metrics null", False
    if coverage < min_coverage:
        return (f"{name}: {100 * coverage:.0f} % of its rows recorded, under min_coverage: "
                "metrics null"), False
    values = [f"{label} {format_value(metric_value(metrics, m), unit, scale)}"
              for m, label, unit, scale in WINDOW_METRICS.get(path, [])]
    text = f"{name}: " + ", ".join(values) if values else name
    if samples < expected:
        text += f" ({samples} of {expected} rows recorded)"
    return text, True


def place_label(ax, text, start, y, x_max, **style):
    """A window's label before its start, right-aligned, if it fits there, else inside the bar;
    a phase's label (start a pair: the phase) centred in it, or none if it does not fit. The
    width of the text is estimated from the font size and the axes' width."""
    width_in = ax.get_position().width * ax.figure.get_figwidth()
    seconds_per_char = 0.55 * SMALL / 72 * x_max / width_in
    style = {**style, "clip_on": True}  # never wider than the axes
    if isinstance(start, tuple):
        if start[1] - start[0] >= seconds_per_char * (len(text) + 1):
            ax.text(sum(start) / 2, y, text, ha="center", va="center", **style)
        return
    start = min(max(start, 0.0), x_max)  # a hold window may start before 0
    if start >= seconds_per_char * (len(text) + 2):
        ax.text(start - seconds_per_char, y, text, ha="right", va="center", **style)
    else:
        ax.text(start + seconds_per_char, y, text, ha="left", va="center",
                bbox={"facecolor": "white", "alpha": 0.8, "lw": 0, "pad": 0.8}, **style)


def task_phases(scenario, path, duration):
    """[(start, end, label)] of the task's timeline, cut to the duration."""
    times = [setting(scenario, f"task.{k}", path) for k in
             ("approach_start", "contact_start", "release_start", "release_end")]
    edges = [0.0] + times + [duration]
    labels = ["free motion", "approach", "motion/force", "release", "motion"]
    return [(a, min(b, duration), label) for a, b, label in zip(edges, edges[1:], labels)
            if a < duration and b > a]


def finite_max(values):
    """The largest finite value, 0 when there is none (a run that diverged to NaN or inf)."""
    finite = values[np.isfinite(values)]
    return float(finite.max()) if finite.size else 0.0


def spans(t, mask):
    """The [start, end) times of the runs of True in mask, each end one sample on."""
    if not mask.any():
        return []
    step = np.median(np.diff(t)) if len(t) > 1 else 0.0
    edges = np.flatnonzero(np.diff(np.concatenate(([0], mask.astype(np.int8), [0]))))
    return [(t[a], t[b - 1] + step) for a, b in zip(edges[::2], edges[1::2])]


def mark_not_recorded(ax, end, duration, label=None):
    """The time after the last row, up to the duration, hatched as not recorded."""
    if end < duration:
        ax.axvspan(end, duration, facecolor="none", edgecolor="0.75", hatch=NO_DATA_HATCH, lw=0,
                   zorder=0, label=label)


def mark_missing(ax, missing):
    """An empty panel saying which columns of timeseries.csv it lacks."""
    ax.text(0.5, 0.5, "timeseries.csv has no column " + ", ".join(missing), ha="center",
            va="center", transform=ax.transAxes, color=DIVERGED_COLOUR, fontsize=8)
    ax.set_yticks([])


def mark_clipped_peak(ax, t, y, top, colour):
    """A triangle at the top edge where a curve peaks beyond the axis; the peak's text, or ''
    when it is within the axis."""
    finite = np.isfinite(y)
    if not finite.any() or finite_max(y) <= top:
        return ""
    peak = np.flatnonzero(finite)[np.argmax(y[finite])]
    ax.plot(t[peak], top, "v", color=colour, clip_on=False, markersize=4, zorder=5)
    return f"; axis cut: peak {y[peak]:.3g} N at {t[peak]:.1f} s"


def health_value(metrics, key, unit, digits=3):
    """'0.712 s' or 'null' for health.<key>."""
    value = metric_value(metrics, f"health.{key}")
    return "null" if value is None else f"{value:.{digits}g}{unit}"


def legend_above(ax, ncol=None, title=None):
    """The axes' legend above it, in one row unless ncol is given, without a frame; its title
    (the health measurements of the panel) left-aligned above the entries."""
    handles, _ = ax.get_legend_handles_labels()
    if handles:
        legend = ax.legend(loc="lower left", bbox_to_anchor=(0.0, 1.0), ncol=ncol or len(handles),
                           frameon=False, borderaxespad=0.1, handlelength=1.6, columnspacing=1.2,
                           fontsize=7.5, title=title, title_fontsize=7.5, alignment="left")
        legend.get_title().set_color("0.25")


# ---------------------------------------------------------------------------------------------
# panels


def draw_windows(ax, metrics, phases, duration, min_coverage, t_end):
    """The task's phases on the top row, then one row per metric window of metrics.json: its
    intervals, the part of them after the run's last row hatched. Returns the bars' labels, to
    place once the figure's layout is done: [(text, start, y, style)]."""
    windows = metric_windows(metrics)
    rows, labels = len(windows) + 1, []  # a phase's label: centred in it if it fits
    for start, end, label in phases:
        ax.broken_barh([(start, end - start)], (rows - 0.9, 0.8), facecolor=TASK_COLOUR,
                       edgecolor="white", lw=1.0)
        labels.append((label, (start, end), rows - 0.5, {"fontsize": SMALL}))
    for k, (path, window) in enumerate(windows):
        y = rows - 1.5 - k
        intervals = [(a, b) for a, b in window["intervals"]]
        text, scored = window_text(path, window, metrics, min_coverage)
        style = {"fontsize": SMALL, "color": "black" if scored else NO_DATA_COLOUR}
        if not intervals:
            ax.text(0.01, y, text, ha="left", va="center", fontstyle="italic", clip_on=True,
                    transform=ax.get_yaxis_transform(), **style)
            continue
        recorded = [(a, min(b, t_end) - a) for a, b in intervals if a < t_end]
        unrecorded = [(max(a, t_end), b - max(a, t_end)) for a, b in intervals if b > t_end]
        ax.broken_barh(recorded, (y - 0.4, 0.8), lw=0,
                       facecolor=WINDOW_COLOUR if scored else UNSCORED_COLOUR)
        ax.broken_barh(unrecorded, (y - 0.4, 0.8), facecolor="none", edgecolor=NO_DATA_COLOUR,
                       hatch=NO_DATA_HATCH, lw=0.6)
        labels.append((text, intervals[0][0], y, style))
    ax.set_ylim(-0.1, rows)
    ax.set_yticks([])
    ax.grid(axis="y", visible=False)
    ax.set_title("task phases; metric windows of metrics.json with the metrics they score "
                 "(hatched: not recorded)", fontsize=7.5, loc="left")
    return labels


def draw_force(ax, s, missing, t_end, duration, metrics):
    """Measured and desired normal force, the time in contact shaded."""
    ax.set_ylabel("normal force (N)")
    if missing:
        return mark_missing(ax, missing)
    t, force = s["t"], s["wall_force"]
    for k, (a, b) in enumerate(spans(t, force > 0.0)):
        ax.axvspan(a, b, color=CONTACT_COLOUR, lw=0, zorder=0,
                   label="in contact ($f_y > 0$)" if k == 0 else None)
    finite = force[np.isfinite(force)]
    top = max(1.4 * finite_max(s["ref_fy"]),
              1.15 * np.percentile(finite, FORCE_TOP_QUANTILE) if finite.size else 0.0, 1.0)
    clipped = mark_clipped_peak(ax, t, force, top, MEASURED_COLOUR)
    ax.plot(t, force, color=MEASURED_COLOUR, lw=0.8, label="measured $f_y$ (wall_force)")
    ax.plot(t, s["ref_fy"], color=DESIRED_COLOUR, lw=1.0, ls="--",
            label="desired $f_d$ (ref_fy)")
    ax.set_ylim(0.0, top)
    mark_not_recorded(ax, t_end, duration)
    legend_above(ax, title="health (tracking window): contact_loss_time "
                 f"{health_value(metrics, 'contact_loss_time', ' s')}, tracking_force_peak "
                 f"{health_value(metrics, 'tracking_force_peak', ' N')}{clipped}")


def draw_error(ax, s, missing, t_end, duration):
    """Tool centre minus reference along x, y, z of {I}."""
    ax.set_ylabel("tool position error (mm)")
    if missing:
        return mark_missing(ax, missing)
    for axis, colour in zip("xyz", XYZ_COLOURS):
        ax.plot(s["t"], 1e3 * (s[f"tool_{axis}"] - s[f"ref_{axis}"]), color=colour, lw=0.8,
                label=f"$e_{axis} = {axis} - {axis}_d$")
    mark_not_recorded(ax, t_end, duration)
    legend_above(ax)


def draw_twist(ax, s, missing, t_end, duration, start_time):
    """The base's velocity in {I}."""
    ax.set_ylabel("base twist in {I}")
    if missing:
        return mark_missing(ax, missing)
    signals = [("base_vx", "$v_x$ (m/s)"), ("base_vy", "$v_y$ (m/s)"),
               ("base_wz", r"$\omega_z$ (rad/s)")]
    for (column, label), colour in zip(signals, XYZ_COLOURS):
        ax.plot(s["t"], s[column], color=colour, lw=0.8, label=label)
    ax.axvline(start_time, color="0.4", lw=0.7, ls=":", label=f"base starts ({start_time:g} s)")
    mark_not_recorded(ax, t_end, duration)
    legend_above(ax)


def draw_pose(ax, s, missing, t_end, duration):
    """The base's lateral position and yaw in {I} (its forward x is the ramp to forward_speed)."""
    ax.set_ylabel("base pose in {I}")
    if missing:
        return mark_missing(ax, missing)
    ax.plot(s["t"], s["base_y"], color=XYZ_COLOURS[1], lw=0.9, label="lateral $y_b$ (m)")
    ax.plot(s["t"], s["base_yaw"], color=XYZ_COLOURS[2], lw=0.9, label=r"yaw $\psi_b$ (rad)")
    mark_not_recorded(ax, t_end, duration)
    legend_above(ax)


def limit_text(limits, unit):
    """'150 N m' when every joint has the same limit, else None (each is in the legend)."""
    return f"{limits[0]:.3g} {unit}" if len(set(limits)) == 1 else None


def axis_top(peaks):
    """The top of a joint axis (% of the limits): room above 100 %, and above the peaks up to
    AXIS_CAP."""
    return min(max(112.0, 1.05 * max(peaks, default=0.0)), AXIS_CAP)


def cut_text(peaks, top):
    """'; axis cut at 300 %' when a peak is beyond the axis."""
    return f"; axis cut at {top:.0f} %" if max(peaks, default=0.0) > top else ""


def draw_torque(ax, s, missing, t_end, duration, limits, metrics):
    """Each joint torque as a percentage of its limit, the limits at +-100 %."""
    common = limit_text(limits, "N m")
    ax.set_ylabel(rf"$\tau_j$ / {common or 'limit'} (%)")
    if missing:
        return mark_missing(ax, missing)
    peaks = []
    for j, (limit, colour) in enumerate(zip(limits, JOINT_COLOURS), start=1):
        ratio = 100.0 * s[f"tau{j}"] / limit
        peaks.append(finite_max(np.abs(ratio)))
        of = "" if common else f" / {limit:.3g} N m"
        ax.plot(s["t"], ratio, color=colour, lw=0.6, label=rf"$\tau_{j}${of}: {peaks[-1]:.0f} %")
    for level in (-100.0, 100.0):
        ax.axhline(level, color=LIMIT_COLOUR, lw=1.0, ls="--", zorder=1)
    top = axis_top(peaks)
    ax.set_ylim(-top, top)
    if top < 200.0:
        ax.set_yticks([-100, -50, 0, 50, 100])
    mark_not_recorded(ax, t_end, duration)
    ax.plot([], [], color=LIMIT_COLOUR, lw=1.0, ls="--", label="limit (robot.torque_limits)")
    legend_above(ax, ncol=4, title="peak |τ| / limit; health: saturation_time "
                 f"{health_value(metrics, 'saturation_time', ' s')} (time at a limit)"
                 f"{cut_text(peaks, top)}")


def draw_speed(ax, s, missing, t_end, duration, limits, metrics):
    """Each joint speed as a percentage of its rated speed, the rating at 100 %."""
    common = limit_text(limits, "rad/s")
    ax.set_ylabel(rf"$|\dot q_j|$ / {common or 'rating'} (%)")
    if missing:
        return mark_missing(ax, missing)
    peaks = []
    for j, (limit, colour) in enumerate(zip(limits, JOINT_COLOURS), start=1):
        ratio = 100.0 * np.abs(s[f"qd{j}"]) / limit
        peaks.append(finite_max(ratio))
        of = "" if common else f" / {limit:.3g} rad/s"
        ax.plot(s["t"], ratio, color=colour, lw=0.6, label=rf"$\dot q_{j}${of}: {peaks[-1]:.0f} %")
    ax.axhline(100.0, color=LIMIT_COLOUR, lw=1.0, ls="--", zorder=1)
    top = axis_top(peaks)
    ax.set_ylim(0.0, top)
    mark_not_recorded(ax, t_end, duration)
    ax.plot([], [], color=LIMIT_COLOUR, lw=1.0, ls="--",
            label="rating (metrics.joint_speed_limits)")
    legend_above(ax, ncol=4, title="peak |q̇| / rating; health: speed_ratio "
                 f"{health_value(metrics, 'speed_ratio', '')} (the largest)"
                 f"{cut_text(peaks, top)}")


# ---------------------------------------------------------------------------------------------
# the figure


def title_lines(metrics, scenario, scenario_path, directory):
    """'high_dynamic, C1, seed 1: ok', and a diverged run's reason on a second line."""
    status = metrics["status"]
    name = scenario.get("name", directory.name)
    if resolved_is_shared(directory, scenario_path):  # an ablation's: runs/<s>/<c>/seed_<n>
        controller = directory.resolve().parent.name
        seed = directory.resolve().name.removeprefix("seed_")
    else:
        controller = setting(scenario, "control.controller", scenario_path, str)
        seed = f"{setting(scenario, 'seed', scenario_path):.0f}"
    head = f"{name}, {controller}, seed {seed}: {status['state']}"
    if status["state"] == "diverged":
        time = status.get("time")
        head += "" if time is None else f" at t = {time:.3f} s"
        return [head, status.get("reason", "")]
    return [head]


def footer_lines(directory, metrics):
    """A degraded (or diverged) run's reasons, and the run's folder and provenance."""
    status = metrics["status"]
    lines = []
    if status.get("reasons"):
        lines = textwrap.wrap(f"{status['state']}: " + "; ".join(status["reasons"]), 150)
    p = metrics.get("provenance", {})
    lines.append(f"{directory}   mmbench {p.get('mmbench', '?')} (git {p.get('git', '?')}), "
                 f"MuJoCo {p.get('mujoco', '?')}, scenario hash {p.get('scenario_hash', '?')}")
    return lines


def plot_run(directory, metrics, scenario, scenario_path, s, missing):
    """The whole figure."""
    duration = setting(scenario, "duration", scenario_path)
    torque_limits = setting(scenario, "robot.torque_limits", scenario_path, list)
    speed_limits = setting(scenario, "metrics.joint_speed_limits", scenario_path, list)
    min_coverage = setting(scenario, "metrics.min_coverage", scenario_path)
    start_time = setting(scenario, "base.motion.start_time", scenario_path)
    phases = task_phases(scenario, scenario_path, duration)
    record_period = setting(scenario, "output.record_period", scenario_path)
    t = s["t"]
    t_end = t[-1] if len(t) else 0.0
    if duration - t_end < 1.5 * record_period:  # the last row of a complete run
        t_end = duration

    fig, axes = plt.subplots(len(HEIGHT_RATIOS), 1, sharex=True, figsize=FIGURE_SIZE,
                             layout="constrained", height_ratios=HEIGHT_RATIOS)
    for ax in axes[1:]:  # no '1e-5' above an axis, where its legend is
        ax.ticklabel_format(axis="y", style="plain", useOffset=False)
    labels = draw_windows(axes[0], metrics, phases, duration, min_coverage, t_end)
    if len(t):
        draw_force(axes[1], s, missing["force"], t_end, duration, metrics)
        draw_error(axes[2], s, missing["error"], t_end, duration)
        draw_twist(axes[3], s, missing["twist"], t_end, duration, start_time)
        draw_pose(axes[4], s, missing["pose"], t_end, duration)
        draw_torque(axes[5], s, missing["torque"], t_end, duration, torque_limits, metrics)
        draw_speed(axes[6], s, missing["speed"], t_end, duration, speed_limits, metrics)
    else:
        for ax in axes[1:]:
            ax.text(0.5, 0.5, "timeseries.csv has no rows", ha="center", va="center",
                    transform=ax.transAxes, color=DIVERGED_COLOUR)
    status = metrics["status"]
    if status["state"] == "diverged" and status.get("time") is not None:
        for ax in axes:
            ax.axvline(status["time"], color=DIVERGED_COLOUR, lw=1.2, zorder=6)
    axes[0].set_xlim(0.0, duration)
    axes[-1].set_xlabel("time $t$ (s)")
    title = title_lines(metrics, scenario, scenario_path, directory)
    colour = {"ok": "black", "degraded": DEGRADED_COLOUR}.get(status["state"], DIVERGED_COLOUR)
    fig.suptitle("\n".join(title), fontsize=11, color=colour)
    fig.supxlabel("\n".join(footer_lines(directory, metrics)), fontsize=7.5, color="0.3",
                  ha="left", x=0.01)
    fig.canvas.draw()  # the layout, which sets the width the labels of the windows can take
    for text, start, y, style in labels:
        place_label(axes[0], text, start, y, duration, **style)
    return fig


def resolved_is_shared(directory, scenario_path):
    """Whether the resolved scenario is an ablation's, shared by its seeds."""
    return scenario_path.name != "scenario.resolved.yaml"


def output_paths(directory, out, format_text):
    """The files to write: FILE in its own format, or FILE's stem in each --format."""
    if out is None:
        out = directory / "run.png"
        format_text = format_text or "png,svg"
    if format_text is None:
        suffix = out.suffix.lstrip(".")
        if not suffix:
            raise InputError(f"--out {out}: no suffix to tell the format; add one or --format")
        format_text = suffix
    return [out.with_suffix(f".{fmt}") for fmt in parse_formats(format_text)]


def save(fig, path):
    """Writes the figure; a PNG as 256 adaptive colours through Pillow (matplotlib's own
    dependency) when it is there: a third of the size, the same to the eye."""
    if path.suffix != ".png":
        fig.savefig(path, metadata={"Date": None} if path.suffix == ".svg" else None)
        return
    try:
        from PIL import Image
    except ImportError:
        fig.savefig(path)
        return
    buffer = io.BytesIO()
    fig.savefig(buffer, format="png")
    buffer.seek(0)
    with Image.open(buffer) as image:
        image.convert("RGB").quantize(colors=256).save(path, optimize=True)


def parse_arguments(argv):
    """The command line."""
    parser = argparse.ArgumentParser(
        prog="plot_run.py",
        description="One figure of one mmbench run: force, position error, base motion, joint "
                    "torques and speeds against their limits, and the metric windows.")
    parser.add_argument("directory", type=pathlib.Path,
                        help="the --out DIR of mmbench run (or an ablation's runs/S/C/seed_N)")
    parser.add_argument("--out", type=pathlib.Path,
                        help="figure file (default DIR/run.png, and DIR/run.svg)")
    parser.add_argument("--format", help="comma-separated file formats, each written as FILE "
                        "with that suffix (default: FILE's suffix; png,svg without --out)")
    return parser.parse_args(argv)


def main(argv):
    """Writes the figure; returns the exit code."""
    args = parse_arguments(argv)
    try:
        metrics = read_metrics(args.directory)
        scenario_path = resolved_scenario_path(args.directory)
        scenario = read_resolved(scenario_path)
        joints = len(setting(scenario, "robot.torque_limits", scenario_path, list))
        if len(setting(scenario, "metrics.joint_speed_limits", scenario_path, list)) != joints:
            raise InputError(f"{scenario_path}: robot.torque_limits and "
                             "metrics.joint_speed_limits differ in length")
        if joints > len(JOINT_COLOURS):
            raise InputError(f"{scenario_path}: {joints} joints, at most {len(JOINT_COLOURS)}")
        columns = dict(TIMESERIES_COLUMNS)
        columns["torque"] = [f"tau{j}" for j in range(1, joints + 1)]
        columns["speed"] = [f"qd{j}" for j in range(1, joints + 1)]
        s, missing_columns = read_timeseries(args.directory,
                                             [c for cs in columns.values() for c in cs])
        missing = {panel: [c for c in cs if c in missing_columns]
                   for panel, cs in columns.items()}
        paths = output_paths(args.directory, args.out, args.format)
        apply_paper_style()
        plt.rcParams["savefig.dpi"] = PRINT_DPI
        fig = plot_run(args.directory, metrics, scenario, scenario_path, s, missing)
        for path in paths:
            path.parent.mkdir(parents=True, exist_ok=True)
            save(fig, path)
        plt.close(fig)
    except (InputError, FormatError) as error:
        note(str(error))
        return 2
    except OSError as error:
        note(str(error))
        return 1
    print(f"{PROGRAM}: wrote {', '.join(str(p) for p in paths)}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
