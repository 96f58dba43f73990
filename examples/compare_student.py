#!/usr/bin/env python3
"""Compares a framebuffer made by your own renderer with vkx3d's picture of the same scene.

  python examples/compare_student.py SCENE.x3d FRAMEBUFFER.npy [--shading gouraud] [--out diff.png]

FRAMEBUFFER.npy is a (height, width, 3) uint8 numpy array, rows top to bottom (np.save it from
your renderer); vkx3d renders the scene at its size. Prints vkx3d diff's numbers and, with
--out, writes vkx3d's picture beside yours and where they differ.
"""
import argparse

import numpy as np

import vkx3d

parser = argparse.ArgumentParser()
parser.add_argument("scene")
parser.add_argument("framebuffer")
parser.add_argument("--shading", default="gouraud", choices=vkx3d.SHADINGS)
parser.add_argument("--out", help="a PNG: yours | vkx3d's | the difference x4")
args = parser.parse_args()

mine = np.load(args.framebuffer)
height, width = mine.shape[:2]
expected = vkx3d.render(args.scene, width=width, height=height, shading=args.shading)
result = vkx3d.diff(mine, expected)
print(f"MAE {result['mae']:.2f} levels, largest {result['max']}, "
      f"{result['share'] * 100:.1f}% of pixels off by more than 16, bias "
      + " ".join(f"{c} {b:+.2f}" for c, b in zip("RGB", result["bias"])))
if args.out:
    difference = np.clip(np.abs(mine.astype(int) - expected.astype(int)) * 4, 0, 255).astype(np.uint8)
    sheet = np.concatenate([mine, expected, difference], axis=1)
    vkx3d.write_png(args.out, sheet)
    print("wrote", args.out)
