#!/usr/bin/python3
"""Plots of an accuracy study: bench/accuracy/plot.py RESULTS_DIR [--out DIR].

Reads RESULTS_DIR/results.csv (written by `hfr compare`, columns in docs/compare.md) and writes
PNGs into DIR (default RESULTS_DIR/plots, where `hfr report` embeds them):

  rms_vs_fetches.png         RMS uv error vs mean fetches per pixel (log-log), a row of views
                             per map: one series per technique and refinement (pom secant:1, ...)
  rms_vs_fetches_<map>.png   the same for one map (only when there are several maps)
  layer_errors_vs_steps.png  % of pixels off by more than a texel vs linear steps, a panel per
                             view, one series per technique and refinement (steep none, ...)
  error_vs_angle.png         RMS uv error vs view angle for the presets

A plot whose columns or techniques are absent is skipped with a note. Output is deterministic:
fixed size and dpi, and no software version or date in the PNG metadata.
Needs numpy and matplotlib (Debian: apt-get install python3-matplotlib python3-numpy).
"""
import argparse
import csv
import io
import math
import os
import re
import sys
from collections import Counter, defaultdict

import matplotlib

matplotlib.use("Agg")  # files only: no display needed
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib import ticker  # noqa: E402

DPI = 100
CELL = (4.6, 3.6)  # inches per subplot
METADATA = {"Software": None}  # no matplotlib version in the file: same input, same bytes
GOOD_RMS = 0.5  # texels: the bound the report's summary uses
PRESETS = ("parallax", "parallax-limited", "steep", "pom", "relief")
PRESET_REFINE = {"pom": "secant:1", "relief": "binary:6"}  # docs/scene-format.md
REQUIRED = ("map", "angle_deg", "technique")


class ResultsError(Exception):
    pass


def note(msg):
    print(f"plot.py: note: {msg}", file=sys.stderr)


def number(text):
    """A CSV number; compare writes non-finite values empty."""
    try:
        return float(text)
    except (TypeError, ValueError):
        return math.nan


def read_results(path):
    """Rows of results.csv as dicts; a torn last line (no newline: an interrupted run) is dropped."""
    try:
        with open(path, newline="", encoding="utf-8") as f:
            text = f.read()
    except OSError as e:
        raise ResultsError(f"{path}: cannot read: {e.strerror}")
    except UnicodeDecodeError:
        raise ResultsError(f"{path}: not UTF-8 text")
    if text and not text.endswith("\n"):
        text = text[: text.rfind("\n") + 1]
        note(f"{path}: ignored its torn last line")
    reader = csv.DictReader(io.StringIO(text))
    if not reader.fieldnames:
        raise ResultsError(f"{path}: no header line")
    missing = [c for c in REQUIRED if c not in reader.fieldnames]
    if missing:
        raise ResultsError(f"{path}: missing column {missing[0]!r} (see docs/compare.md)")
    rows = []
    for row in reader:
        if None in row or any(v is None for v in row.values()):
            raise ResultsError(f"{path}:{reader.line_num}: wrong number of fields")
        row["angle"] = number(row["angle_deg"])
        for optional in ("steps", "refine"):  # the presets' plot can do without them
            row.setdefault(optional, "")
        rows.append(row)
    if not rows:
        raise ResultsError(f"{path}: no result rows")
    return rows, set(reader.fieldnames)


def slug(text):
    return re.sub(r"[^A-Za-z0-9]", "_", text)


def steps_count(text):
    """Fixed linear step counts only: MIN:MAX varies with the angle, so it has no x position."""
    return int(text) if text and text.isdigit() else None


def ordered(values, key=None):
    return sorted(set(values), key=key)


def views(rows):
    """(map, [angles]) in a stable order: maps as they first appear, angles ascending."""
    maps = list(dict.fromkeys(r["map"] for r in rows))
    return [(m, ordered((r["angle"] for r in rows if r["map"] == m and not math.isnan(r["angle"]))))
            for m in maps]


class PlainLogFormatter(ticker.LogFormatter):
    """LogFormatter's choice of which minor ticks to label, printed as plain numbers."""

    def _num_to_string(self, x, vmin, vmax):
        return f"{x:g}"


def plain_log_ticks(axis):
    """6, 10, 20 rather than 6x10^0: the axes often span only a decade."""
    axis.set_major_formatter(ticker.FuncFormatter(lambda v, _: f"{v:g}"))
    axis.set_minor_formatter(PlainLogFormatter(labelOnlyBase=False, minor_thresholds=(2, 0.5)))


# --legends: each saved plot's panel titles and series on stdout, for tests and scripts.
LIST_LEGENDS = False


def print_legends(fig, path):
    for ax in fig.axes:
        legend = ax.get_legend()
        labels = [t.get_text() for t in legend.get_texts()] if legend else []
        if ax.get_title() or labels:
            print(f"legend {os.path.basename(path)}: {ax.get_title()}: {'; '.join(labels)}")


def save(fig, path):
    fig.tight_layout()
    fig.savefig(path, dpi=DPI, metadata=METADATA)
    if LIST_LEGENDS:
        print_legends(fig, path)
    plt.close(fig)
    print(path)


def family_curves(rows, technique):
    """{refine: [(fetches, rms, steps)]} for one technique, points in fetch order."""
    curves = defaultdict(list)
    for r in rows:
        if r["technique"] != technique:
            continue
        x, y = number(r["fetches_mean"]), number(r["rms_uv_texels"])
        if x > 0 and y > 0:  # log axes: a zero error cannot be drawn
            curves[r["refine"] or "none"].append((x, y, r["steps"]))
    return {k: sorted(v) for k, v in curves.items()}


def refine_order(name):
    kind, _, n = name.partition(":")
    return (kind, int(n) if n.isdigit() else 0)


def draw_rms_vs_fetches(ax, rows, title):
    styles = (("pom", plt.cm.Blues, "o", "-"), ("relief", plt.cm.Oranges, "s", "-"))
    drawn = 0
    for technique, cmap, marker, line in styles:
        curves = family_curves(rows, technique)
        names = sorted(curves, key=refine_order)
        for i, name in enumerate(names):
            pts = curves[name]
            shade = 0.45 + 0.5 * (i + 1) / (len(names) + 1)
            ax.plot([p[0] for p in pts], [p[1] for p in pts], line, marker=marker, color=cmap(shade),
                    label=f"{technique} {name}")
            drawn += 1
    steep = family_curves(rows, "steep")
    for name, pts in sorted(steep.items()):
        ax.plot([p[0] for p in pts], [p[1] for p in pts], "--", marker="x", color="0.25",
                label=series_name("steep", name))
        drawn += 1
    ax.axhline(GOOD_RMS, color="0.6", linewidth=0.8, linestyle=":", label=f"{GOOD_RMS} texel")
    ax.set_xscale("log")
    ax.set_yscale("log")
    plain_log_ticks(ax.xaxis)
    plain_log_ticks(ax.yaxis)
    ax.set_xlabel("mean height fetches per pixel")
    ax.set_ylabel("RMS hit-uv error (texels)")
    ax.set_title(title, fontsize=10)
    ax.grid(True, which="both", linewidth=0.3)
    if drawn:
        ax.legend(fontsize=7)
    return drawn


def view_grid(groups):
    """A figure with a panel per (map, view): a row a map, a column a view; the rows' spare
    panels hidden. Returns the figure and [(ax, map, angle)]."""
    ncols = max(len(angles) for _, angles in groups)
    fig, axes = plt.subplots(len(groups), ncols, figsize=(CELL[0] * ncols, CELL[1] * len(groups)),
                             squeeze=False)
    panels = []
    for i, (m, angles) in enumerate(groups):
        for j in range(ncols):
            if j < len(angles):
                panels.append((axes[i][j], m, angles[j]))
            else:
                axes[i][j].set_visible(False)
    return fig, panels


def rms_vs_fetches_figure(rows, groups, path):
    fig, panels = view_grid(groups)
    drawn = 0
    for ax, m, angle in panels:
        view = [r for r in rows if r["map"] == m and r["angle"] == angle]
        names = ", ".join(t for t in ("pom", "relief", "steep") if any(r["technique"] == t for r in view))
        drawn += draw_rms_vs_fetches(ax, view, f"{names or 'no searches'} by refinement: map {m}, "
                                               f"view {angle:g}\u00b0")
    if drawn:
        save(fig, path)
    else:
        plt.close(fig)
    return drawn


def plot_rms_vs_fetches(rows, columns, out):
    if not {"rms_uv_texels", "fetches_mean", "refine"} <= columns:
        return note("rms_vs_fetches: needs rms_uv_texels, fetches_mean and refine; skipped")
    if not any(r["technique"] in ("pom", "relief", "steep") for r in rows):
        return note("rms_vs_fetches: no pom, relief or steep rows; skipped")
    groups = [g for g in views(rows) if g[1]]
    if not rms_vs_fetches_figure(rows, groups, os.path.join(out, "rms_vs_fetches.png")):
        return note("rms_vs_fetches: no positive error and fetch values to draw; skipped")
    if len(groups) > 1:
        for g in groups:
            rms_vs_fetches_figure(rows, [g], os.path.join(out, f"rms_vs_fetches_{slug(g[0])}.png"))


SEARCHES = ("steep", "pom", "relief")


def series_name(technique, refine):
    return f"{technique} {refine or 'none'}"


def layer_series(view):
    """{(technique, refine): {steps: layer %}} of the searching techniques at fixed step counts:
    one series per refinement, never a minimum over refinements."""
    series = defaultdict(dict)
    for r in view:
        n, v = steps_count(r["steps"]), number(r["layer_error_pct"])
        if r["technique"] in SEARCHES and n and not math.isnan(v):
            series[(r["technique"], r["refine"] or "none")][n] = v
    order = {t: i for i, t in enumerate(SEARCHES)}
    return sorted(series.items(), key=lambda kv: (order[kv[0][0]], refine_order(kv[0][1])))


def plot_layer_errors(rows, columns, out):
    if not {"layer_error_pct", "steps"} <= columns:
        return note("layer_errors_vs_steps: needs layer_error_pct and steps; skipped")
    if not any(r["technique"] in SEARCHES for r in rows):
        return note("layer_errors_vs_steps: no steep, pom or relief rows; skipped")
    groups = [g for g in views(rows) if g[1]]
    fig, panels = view_grid(groups)
    drawn = 0
    for ax, m, angle in panels:
        series = layer_series([r for r in rows if r["map"] == m and r["angle"] == angle])
        ticks = set()
        for (technique, refine), pts in series:
            xs = sorted(pts)
            ticks.update(xs)
            ax.plot(xs, [pts[x] for x in xs], "-o", label=series_name(technique, refine))
            drawn += 1
        techniques = ", ".join(dict.fromkeys(t for (t, _), _ in series)) or "no searches"
        ax.set_xscale("log", base=2)
        ax.set_xticks(sorted(ticks), [str(t) for t in sorted(ticks)])
        ax.xaxis.set_minor_locator(ticker.NullLocator())
        ax.set_xlabel("linear search steps")
        ax.set_ylabel("layer errors (% of pixels off by > 1 texel)")
        ax.set_title(f"{techniques} by refinement: map {m}, view {angle:g}\u00b0", fontsize=9)
        ax.grid(True, linewidth=0.3)
        if series:
            ax.legend(title="technique refinement", fontsize=7)
    if not drawn:
        plt.close(fig)
        return note("layer_errors_vs_steps: no rows with a fixed step count; skipped")
    save(fig, os.path.join(out, "layer_errors_vs_steps.png"))


def typical(values, preferred=None):
    """The preset's value when present, else the most common; ties take the lower median."""
    counts = Counter(values)
    if preferred in counts:
        return preferred
    top = max(counts.values())
    tied = sorted((v for v in counts if counts[v] == top), key=lambda v: (steps_count(v) or 0, v))
    return tied[(len(tied) - 1) // 2]


def preset_rows(rows, technique):
    """The rows of a technique at its most common steps (and its preset's refinement)."""
    rows = [r for r in rows if r["technique"] == technique]
    if not rows:
        return [], ""
    refine = typical([r["refine"] for r in rows], PRESET_REFINE.get(technique))
    rows = [r for r in rows if r["refine"] == refine]
    steps = typical([r["steps"] for r in rows])
    rows = [r for r in rows if r["steps"] == steps]
    label = " ".join(x for x in (technique, steps, "" if refine in ("", "none") else refine) if x)
    return rows, label


def plot_error_vs_angle(rows, columns, out):
    if "rms_uv_texels" not in columns:
        return note("error_vs_angle: needs rms_uv_texels; skipped")
    groups = views(rows)
    fig, axes = plt.subplots(1, len(groups), figsize=(CELL[0] * len(groups), CELL[1]), squeeze=False)
    drawn = 0
    for ax, (m, _) in zip(axes[0], groups):
        for technique, marker in zip(PRESETS, "v^xos"):
            chosen, label = preset_rows([r for r in rows if r["map"] == m], technique)
            pts = sorted((r["angle"], number(r["rms_uv_texels"])) for r in chosen)
            pts = [p for p in pts if p[1] > 0]
            if pts:
                ax.plot([p[0] for p in pts], [p[1] for p in pts], "-", marker=marker, label=label)
                drawn += 1
        ax.set_yscale("log")
        plain_log_ticks(ax.yaxis)
        ax.set_xlabel("view angle above the surface (degrees)")
        ax.set_ylabel("RMS hit-uv error (texels)")
        ax.set_title(f"presets, map {m}", fontsize=10)
        ax.grid(True, which="both", linewidth=0.3)
        if ax.get_legend_handles_labels()[0]:
            ax.legend(fontsize=7)
    if not drawn:
        plt.close(fig)
        return note("error_vs_angle: none of the presets has rows; skipped")
    save(fig, os.path.join(out, "error_vs_angle.png"))


def main():
    parser = argparse.ArgumentParser(description="Plots of an hfr accuracy study (hfr compare results).")
    parser.add_argument("results_dir", help="the folder hfr compare wrote (holds results.csv)")
    parser.add_argument("--out", help="folder for the PNGs (default RESULTS_DIR/plots)")
    parser.add_argument("--legends", action="store_true",
                        help="also print each plot's panel titles and series labels")
    args = parser.parse_args()
    global LIST_LEGENDS
    LIST_LEGENDS = args.legends
    out = args.out or os.path.join(args.results_dir, "plots")
    try:
        rows, columns = read_results(os.path.join(args.results_dir, "results.csv"))
        os.makedirs(out, exist_ok=True)
    except ResultsError as e:
        sys.exit(f"plot.py: {e}")
    except OSError as e:
        sys.exit(f"plot.py: {out}: cannot create: {e.strerror}")
    plt.rcParams.update({"font.size": 9, "svg.hashsalt": "hfr"})
    plot_rms_vs_fetches(rows, columns, out)
    plot_layer_errors(rows, columns, out)
    plot_error_vs_angle(rows, columns, out)


if __name__ == "__main__":
    main()
