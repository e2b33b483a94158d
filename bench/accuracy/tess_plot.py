#!/usr/bin/python3
"""Plots of the tessellation study: bench/accuracy/tess_plot.py RESULTS_DIR [--out DIR].

Reads RESULTS_DIR/results.csv (results schema 2: the tess, triangles, device_mb and frame_ms
columns, docs/compare.md) and writes into DIR (default RESULTS_DIR/plots):

  rms_vs_tess_level.png  RMS uv error vs the uniform tessellation level (log-log), one curve
                         per angle, one subplot per map; the dotted line is slope -2 (linear
                         facets on a smooth surface: 4x less error per doubling)
  time_vs_rms.png        frame_ms (solid: every kernel) and the technique's own kernels
                         (dashed: kernel_ms) vs RMS uv error, tessellation (levels and pixel
                         targets) vs pom vs relief, one subplot per map and angle
  memory_vs_rms.png      device_mb vs RMS uv error, the same layout

Deterministic output (fixed size and dpi, no version in the metadata), as plot.py's.
"""
import argparse
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import plot  # noqa: E402  (read_results, save, views, plain_log_ticks)
from plot import plt  # noqa: E402

NEEDED = ("tess", "triangles", "device_mb", "frame_ms", "kernel_ms", "rms_uv_texels")
STYLE = {"tess-level": ("tab:green", "o", "tessellation (level)"),
         "tess-pixels": ("tab:olive", "^", "tessellation (pixels)"),
         "pom": ("tab:blue", "s", "pom secant:1"),
         "relief": ("tab:orange", "D", "relief binary:4")}


def method(r):
    """The curve a row belongs to: tessellation by dicing kind, pom/relief by technique."""
    if r["technique"] == "tessellation":
        return "tess-level" if r["tess"].startswith("level:") else "tess-pixels"
    return r["technique"] if r["technique"] in ("pom", "relief") else None


def curve(rows, m, ycol):
    """(rms, y) points of one method, ordered by cost so the line runs fine-to-coarse."""
    pts = [(plot.number(r["rms_uv_texels"]), plot.number(r[ycol])) for r in rows if method(r) == m]
    return sorted(p for p in pts if p[0] > 0 and p[1] > 0)


def plot_rms_vs_level(rows, out):
    groups = plot.views(rows)
    fig, axes = plt.subplots(1, len(groups), figsize=(plot.CELL[0] * len(groups), plot.CELL[1]),
                             squeeze=False)
    for ax, (m, angles) in zip(axes[0], groups):
        for a in angles:
            pts = sorted((int(r["tess"].split(":")[1]), plot.number(r["rms_uv_texels"])) for r in rows
                         if r["map"] == m and r["angle"] == a and method(r) == "tess-level")
            if pts:
                ax.plot(*zip(*pts), marker="o", label=f"{a:g}°")
        if m == "sine" and pts:
            x0, y0 = pts[0]
            ax.plot([x0, pts[-1][0]], [y0, y0 * (x0 / pts[-1][0]) ** 2], "k:", lw=1, label="slope −2")
        ax.set(xscale="log", yscale="log", title=m, xlabel="tessellation level (micro-quads a side)",
               ylabel="RMS uv error (texels)")
        ax.axhline(plot.GOOD_RMS, color="grey", lw=0.6, ls="--")
        plot.plain_log_ticks(ax.xaxis)
        ax.grid(True, which="both", lw=0.3)
        ax.legend(fontsize=8)
    plot.save(fig, os.path.join(out, "rms_vs_tess_level.png"))


def cost_figure(rows, ycol, ylabel, path, dashed=None):
    groups = plot.views(rows)
    cols = max(len(a) for _, a in groups)
    fig, axes = plt.subplots(len(groups), cols, figsize=(plot.CELL[0] * cols, plot.CELL[1] * len(groups)),
                             squeeze=False)
    for gi, (m, angles) in enumerate(groups):
        for ai, a in enumerate(angles):
            ax = axes[gi][ai]
            view = [r for r in rows if r["map"] == m and r["angle"] == a]
            for meth, (colour, marker, label) in STYLE.items():
                pts = curve(view, meth, ycol)
                if pts:
                    ax.plot(*zip(*pts), color=colour, marker=marker, ms=4, label=label)
                extra = curve(view, meth, dashed) if dashed else []
                if extra:
                    ax.plot(*zip(*extra), color=colour, ls="--", lw=0.8, marker=marker, ms=2)
            ax.set(xscale="log", yscale="log", title=f"{m}, {a:g}°", xlabel="RMS uv error (texels)",
                   ylabel=ylabel)
            ax.axvline(0.5, color="grey", lw=0.6, ls=":")
            ax.axvline(0.1, color="grey", lw=0.6, ls=":")
            ax.grid(True, which="both", lw=0.3)
            if gi == 0 and ai == 0:
                ax.legend(fontsize=7)
    plot.save(fig, path)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("results_dir")
    ap.add_argument("--out")
    args = ap.parse_args()
    try:
        rows, columns = plot.read_results(os.path.join(args.results_dir, "results.csv"))
    except plot.ResultsError as e:
        sys.exit(f"tess_plot.py: {e}")
    missing = [c for c in NEEDED if c not in columns]
    if missing:
        sys.exit(f"tess_plot.py: results.csv lacks {missing[0]!r} (results schema 2, docs/compare.md)")
    rows = [r for r in rows if method(r) and not math.isnan(plot.number(r["rms_uv_texels"]))]
    out = args.out or os.path.join(args.results_dir, "plots")
    os.makedirs(out, exist_ok=True)
    plot_rms_vs_level(rows, out)
    cost_figure(rows, "frame_ms", "ms (solid: frame_ms; dashed: technique kernels)",
                os.path.join(out, "time_vs_rms.png"), dashed="kernel_ms")
    cost_figure(rows, "device_mb", "device memory (MiB)", os.path.join(out, "memory_vs_rms.png"))


if __name__ == "__main__":
    main()
