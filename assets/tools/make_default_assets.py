#!/usr/bin/python3
"""Interim generator of the default scene's textures (a running-bond brick wall), until
`hfr gen` (issue 3) produces every shipped asset. Writes 16-bit PGM / 8-bit PPM and lets
oiiotool convert them to PNG. Usage: make_default_assets.py OUT_DIR"""
import os
import subprocess
import sys

import numpy as np

SIZE = 512
ROWS, COLS = 8, 4           # bricks per texture: rows, bricks per row
MORTAR = 0.06               # mortar half-width as a fraction of a brick's height
BEVEL = 0.10                # bevel width, same units


def brick_field():
    v, u = np.mgrid[0:SIZE, 0:SIZE].astype(np.float64)
    u = (u + 0.5) / SIZE * COLS
    v = (v + 0.5) / SIZE * ROWS
    row = np.floor(v)
    u = u + 0.5 * (row % 2)              # running bond: odd rows shifted half a brick
    col = np.floor(u)
    fu, fv = u - col, v - row
    # distance to the brick's edge in units of brick height (bricks are 2:1)
    edge = np.minimum(np.minimum(fu, 1 - fu) * (SIZE / COLS) / (SIZE / ROWS), np.minimum(fv, 1 - fv))
    rng = np.random.default_rng(7)
    jitter = rng.uniform(0.85, 1.0, size=(ROWS + 1, COLS + 2))
    top = jitter[row.astype(int) % (ROWS + 1), col.astype(int) % (COLS + 2)]
    ramp = np.clip((edge - MORTAR) / BEVEL, 0.0, 1.0)
    height = 0.15 + (top - 0.15) * np.sin(ramp * np.pi / 2)
    return height, (edge > MORTAR), top


def write_pnm(path, data, maxval):
    h, w = data.shape[:2]
    magic = b"P5" if data.ndim == 2 else b"P6"
    dtype = ">u2" if maxval > 255 else "u1"
    with open(path, "wb") as f:
        f.write(magic + b"\n%d %d\n%d\n" % (w, h, maxval))
        f.write(np.round(data * maxval).astype(dtype).tobytes())


def main(out_dir):
    height, brick, top = brick_field()
    rng = np.random.default_rng(11)
    noise = rng.uniform(-0.04, 0.04, size=height.shape)
    brick_col = np.stack([0.55 + 0.3 * (top - 0.9), 0.22 + 0.1 * (top - 0.9), 0.15 + 0 * top], -1)
    mortar_col = np.array([0.55, 0.53, 0.50])
    albedo = np.where(brick[..., None], brick_col, mortar_col) + noise[..., None]
    albedo = np.clip(albedo, 0, 1) ** (1 / 2.2)   # stored sRGB-ish; the loader linearises
    os.makedirs(out_dir, exist_ok=True)
    for name, data, maxval in (("bricks_height", height, 65535), ("bricks_albedo", albedo, 255)):
        pnm = os.path.join(out_dir, name + (".pgm" if data.ndim == 2 else ".ppm"))
        write_pnm(pnm, data, maxval)
        subprocess.run(["oiiotool", pnm, "-o", os.path.join(out_dir, name + ".png")], check=True)
        os.remove(pnm)


if __name__ == "__main__":
    main(sys.argv[1])
