#!/usr/bin/env python3
"""The floor, the walls and the liquid of an exported liquid frame, and their radiance under
Mitsuba 3's `volpath` against ours. Used by `crates/cli/tests/export.rs` and
`tools/volpath_time.py`.

    python3 tools/volpath_regions.py SCENE.xml --spp 1024 [--ours IMAGE.exr] [--variant V]

prints one line a region, `REGION PIXELS MITSUBA [OURS]`: the region's pixels and its mean
radiance (over the pixels and the three channels) in Mitsuba's image and, with `--ours`, in
ours (an EXR of linear radiance of the same size).

A pixel belongs to a region when every one of 16 primary rays through random points of it
(Mitsuba's `aov` integrator, `shape_index`, one sample a render) first hits that region's
shapes: the floor is `solid0`, the walls every other solid (`solidN`), the liquid every
`liquid_*` shape of the export. Pixels on a border (their rays hit two regions) belong to
none, so a region's mean is not moved by how the two renderers filter an edge.

Needs `pip install mitsuba numpy`. The `llvm_*` variants need an LLVM newer than Debian's:
the Rust toolchain's libLLVM works and is found automatically (DRJIT_LIBLLVM_PATH).
"""

import argparse
import glob
import os
import subprocess
import sys
import time



def _rust_llvm():
    """The Rust toolchain's libLLVM (newer than Debian's, which Dr.Jit refuses), if any."""
    dirs = [os.path.expanduser("~/.rustup/toolchains/*/lib")]
    try:
        sysroot = subprocess.run(["rustc", "--print", "sysroot"], capture_output=True,
                                 text=True).stdout.strip()
        if sysroot:
            dirs.insert(0, os.path.join(sysroot, "lib"))
    except OSError:
        pass
    for d in dirs:
        libs = sorted(glob.glob(os.path.join(d, "libLLVM.so.*")))
        if libs:
            return libs[0]
    return None


if "DRJIT_LIBLLVM_PATH" not in os.environ and _rust_llvm():
    os.environ["DRJIT_LIBLLVM_PATH"] = _rust_llvm()
import drjit as dr  # noqa: E402
import mitsuba as mi  # noqa: E402
import numpy as np  # noqa: E402

REGIONS = ("floor", "walls", "liquid")
# Rays a pixel is tested with before it counts as inside one region.
CLASS_RAYS = 16


def use_variant(variant="auto"):
    """Selects Mitsuba's variant and returns its name: `auto` is `llvm_ad_rgb` (vectorised,
    about twice as fast here) where LLVM loads, else `scalar_rgb` (needs no LLVM)."""
    for v in ["llvm_ad_rgb", "scalar_rgb"] if variant == "auto" else [variant]:
        try:
            mi.set_variant(v)
            if v.startswith("llvm"):
                dr.eval(mi.Float(1.0) + 1.0)  # fails here, not mid-render, without LLVM
            return v
        except Exception as e:
            print(f"# Mitsuba variant {v} unavailable: {e}", file=sys.stderr)
    raise RuntimeError(f"Mitsuba variant {variant} unavailable")


def region_of(shape_id):
    """The region a shape of the export belongs to (None for lights)."""
    if shape_id == "solid0":
        return "floor"
    if shape_id.startswith("solid"):
        return "walls"
    if shape_id.startswith("liquid_"):
        return "liquid"
    return None


def regions(xml):
    """{region: boolean mask (H, W)} of the pixels whose every test ray hits that region."""
    # `optimize=False` keeps every shape as written, in the file's order, with its id (the
    # default merges shapes that share a material).
    scene = mi.load_file(xml, optimize=False)
    ids = [s.id() for s in scene.shapes()]
    # What `shape_index` holds for each shape: in the scalar variants the shape's place in the
    # scene's list plus one, in the vectorised ones the shape's registry number (0: no hit).
    if mi.variant().startswith("scalar"):
        index = list(range(1, len(ids) + 1))
    else:
        index = [int(i) for i in dr.reinterpret_array(mi.UInt32, scene.shapes_dr())]
    aov = mi.load_dict({"type": "aov", "aovs": "si:shape_index"})
    first = None
    pure = None
    for seed in range(CLASS_RAYS):
        # One sample a pixel through the box filter: the value is the shape that sample hit.
        k = np.rint(np.array(mi.render(scene, integrator=aov, spp=1, seed=seed))[..., 0])
        k = k.astype(np.int64)
        unknown = set(np.unique(k).tolist()) - set(index) - {0}
        if unknown:
            raise RuntimeError(f"shape_index values {sorted(unknown)} name no shape of {xml}")
        if first is None:
            first, pure = k, np.ones(k.shape, dtype=bool)
        else:
            pure &= k == first
    out = {}
    for r in REGIONS:
        hit = np.zeros(first.shape, dtype=bool)
        for i, sid in zip(index, ids):
            if region_of(sid) == r:
                hit |= first == i
        out[r] = hit & pure
    return out


def render(xml, spp, seed=0, scene=None):
    """(image (H, W, 3) of linear radiance, wall seconds of the render alone)."""
    if scene is None:
        scene = mi.load_file(xml)
    t = time.perf_counter()
    img = mi.render(scene, spp=spp, seed=seed)
    dr.eval(img)
    dr.sync_thread()
    secs = time.perf_counter() - t
    return np.array(img)[..., :3].astype(np.float64), secs


def read_exr(path):
    """An EXR's first three channels as (H, W, 3) float64."""
    return np.array(mi.Bitmap(path))[..., :3].astype(np.float64)


def region_mean(img, mask):
    """Mean radiance over the pixels of `mask` and the three channels."""
    return float(img[mask].mean())


def block_error(img, ref, mask, block=4):
    """Mean absolute relative error over the `block`×`block` pixel blocks that lie wholly in
    `mask`: mean over those blocks of |mean(img) / mean(ref) − 1|, each mean over the block's
    pixels and channels. (The region-mean error can hide noise that cancels; this cannot.)"""
    h, w = mask.shape
    errs = []
    for y in range(0, h - block + 1, block):
        for x in range(0, w - block + 1, block):
            if mask[y:y + block, x:x + block].all():
                r = ref[y:y + block, x:x + block].mean()
                if r > 0:
                    errs.append(abs(img[y:y + block, x:x + block].mean() / r - 1.0))
    return float(np.mean(errs)) if errs else float("nan"), len(errs)


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("xml")
    p.add_argument("--spp", type=int, default=1024)
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--ours", help="our EXR of the same frame, same size")
    p.add_argument("--variant", default="auto", help="auto: llvm_ad_rgb, else scalar_rgb")
    a = p.parse_args()
    variant = use_variant(a.variant)
    masks = regions(a.xml)
    img, secs = render(a.xml, a.spp, a.seed)
    ours = read_exr(a.ours) if a.ours else None
    if ours is not None and ours.shape != img.shape:
        sys.exit(f"{a.ours} is {ours.shape[1]}x{ours.shape[0]}, Mitsuba's image "
                 f"{img.shape[1]}x{img.shape[0]}")
    for r in REGIONS:
        n = int(masks[r].sum())
        if n == 0:
            print(f"{r} 0 nan" + (" nan" if ours is not None else ""))
            continue
        line = f"{r} {n} {region_mean(img, masks[r]):.6g}"
        if ours is not None:
            line += f" {region_mean(ours, masks[r]):.6g}"
        print(line)
    print(f"# {variant} volpath {a.spp} spp in {secs:.2f} s", file=sys.stderr)


if __name__ == "__main__":
    main()
