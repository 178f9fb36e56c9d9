#!/usr/bin/env python3
"""Test fixture: configures (first time) and builds the LPC1768 image of preset lpc1768 in its
own build tree, so the emulator tests run on the image of this source tree. Fails, never skips,
when the toolchain or the build fails.

  build_image.py --build-dir DIR [--jobs N]
"""
import argparse
import os
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))))
sys.path.insert(0, os.path.join(ROOT, "tools"))

from m3profile import runner  # noqa: E402


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--build-dir", required=True)
    ap.add_argument("--jobs", type=int, default=2)
    args = ap.parse_args()
    try:
        runner.configure_and_build(ROOT, "lpc1768", args.build_dir, ["wimu-lpc1768"], args.jobs)
    except runner.RunError as e:
        print(f"FAIL: {e}")
        return 1
    elf = os.path.join(args.build_dir, "wimu-lpc1768.elf")
    if not os.path.exists(elf):
        print(f"FAIL: {elf} was not built")
        return 1
    print(f"PASS: {elf}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
