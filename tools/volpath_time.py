#!/usr/bin/env python3
"""Time to the same error: LiquidSim against Mitsuba 3's `volpath` on the dam-break frame at
0.4 s (checker and Phong lobe removed, 128×96), the frame of the test
`dam_break_frame_matches_mitsuba_volpath_on_the_floor_walls_and_liquid`. Not part of CI.

    cargo build --release -p liquidsim
    python3 tools/volpath_time.py [--ref-spp 4096] [--ladder 1,2,4,...,256] [--ours-spp 16,64,256]

1. Simulates, meshes and exports the frame (`target/release/liquidsim`, into a temporary run
   directory; `--keep DIR` keeps it, and `--run DIR` reuses it and the reference rendered
   there, `DIR/mitsuba/reference_*.exr`, after a change to our renderer).
2. Renders Mitsuba's reference at `--ref-spp` (variant `llvm_ad_rgb` where LLVM loads, else
   `scalar_rgb`).
3. Renders ours at each `--ours-spp` (`liquidsim render`, wall seconds of the whole process:
   loading, hierarchy, photon maps, rendering, writing), then Mitsuba at every spp of the
   ladder, twice with other seeds (wall seconds of `mi.render` alone, the scene loaded
   beforehand; the faster of the two counts, as the first may compile kernels; their errors
   are averaged). The ladder goes on doubling until Mitsuba's block error is below our best
   in every region, or reaches a quarter of the reference's samples.
4. Errors against the reference, per region (floor, walls, liquid: the pixels whose primary
   rays all hit that region, see `volpath_regions.py`):
   - block: mean over the 4×4-pixel blocks wholly inside the region of
     |mean(image) / mean(reference) − 1| — noise and bias both count;
   - mean: |region mean / reference region mean − 1| — bias only, noise averages out.
   The frame's error is the largest of its three regions'. Both renderers are measured
   against the same reference, whose own noise is a floor under either's block error
   (about 2.5 % on the liquid at 4096 spp, 0.4 % on the walls, 0.2 % on the floor).
5. For each of our renders: our time and error, the time Mitsuba needs to reach that error
   (interpolated on the ladder, log time against log error; below the ladder's first rung it
   is at most that rung's time, beyond its last one extrapolated as error ∝ time^−½), and the
   ratio ours / Mitsuba (the target: at most 1 where our error is within 3 %).

Both renderers use every core. Run it on a quiet machine: wall times compare only within one
run.
"""

import argparse
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import volpath_regions as vr  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
FRAME = 12  # 0.4 s at 30 frames a second
# The frame's scene: the bundled dam break to 0.4 s, its checker the floor's own colour and
# the walls' Phong lobe off (the export carries neither), at 128×96. The same overrides as the
# test in crates/cli/tests/export.rs.
OVERRIDES = [
    "simulation.duration=0.4",
    "materials[0].checker.color=[0.75, 0.75, 0.72]",
    "materials[1].specular=[0, 0, 0]",
    "render.resolution=[128, 96]",
]


def liquidsim(binary, *args):
    out = subprocess.run([binary, "--quiet", *args], capture_output=True, text=True)
    if out.returncode != 0:
        sys.exit(f"liquidsim {' '.join(args)} failed:\n{out.stderr}")
    return out


def make_frame(binary, run):
    sets = [a for s in OVERRIDES for a in ("--set", s)]
    liquidsim(binary, "simulate", os.path.join(ROOT, "scenes/dam_break.toml"), "-o", run, *sets)
    liquidsim(binary, "mesh", run, "--frame", str(FRAME))
    liquidsim(binary, "export", run, "--frame", str(FRAME), "--mitsuba",
              os.path.join(run, "mitsuba"))


def errors(img, ref, masks):
    """{region: (block error, region-mean error)}."""
    out = {}
    for r in vr.REGIONS:
        block, _ = vr.block_error(img, ref, masks[r])
        mean = abs(vr.region_mean(img, masks[r]) / vr.region_mean(ref, masks[r]) - 1.0)
        out[r] = (block, mean)
    return out


def time_to(err, ladder):
    """(Mitsuba's seconds to reach `err`, how found) on a ladder of (seconds, error) in
    rising samples."""
    pts = [(t, e) for t, e in ladder if e > 0 and t > 0]
    if err >= pts[0][1]:
        return pts[0][0], "at most (first rung)"
    for (t0, e0), (t1, e1) in zip(pts, pts[1:]):
        if e0 >= err >= e1:
            if e0 == e1:
                return t0, "interpolated"
            f = math.log(err / e0) / math.log(e1 / e0)
            return math.exp(math.log(t0) + f * math.log(t1 / t0)), "interpolated"
    # Past the last rung: error falls as one over the square root of the samples.
    tn, en = pts[-1]
    # If the ladder's errors did not fall monotonically, the best rung still bounds it.
    best = min(pts, key=lambda p: p[1])
    if best[1] <= err:
        return best[0], "at most (ladder not monotone)"
    return tn * (en / err) ** 2, "extrapolated"


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--liquidsim", default=os.path.join(ROOT, "target/release/liquidsim"))
    p.add_argument("--run", help="reuse this run directory (made by --keep)")
    p.add_argument("--keep", help="make the run directory here and keep it")
    p.add_argument("--variant", default="auto", help="auto: llvm_ad_rgb, else scalar_rgb")
    p.add_argument("--ref-spp", type=int, default=4096)
    p.add_argument("--ladder", default="1,2,4,8,16,32,64,128,256")
    p.add_argument("--ours-spp", default="16,64,256")
    a = p.parse_args()

    tmp = None
    if a.run:
        run = a.run
    elif a.keep:
        run = a.keep
        make_frame(a.liquidsim, run)
    else:
        tmp = tempfile.mkdtemp(prefix="volpath_time_")
        run = os.path.join(tmp, "run")
        make_frame(a.liquidsim, run)
    try:
        xml = os.path.join(run, "mitsuba", "scene.xml")
        variant = vr.use_variant(a.variant)
        masks = vr.regions(xml)
        print(f"dam_break frame {FRAME} (0.4 s), 128×96; region pixels: "
              + ", ".join(f"{r} {int(masks[r].sum())}" for r in vr.REGIONS))
        scene = vr.mi.load_file(xml)
        # A kept run directory keeps its reference too (delete it after changing the export).
        cached = os.path.join(run, "mitsuba", f"reference_{variant}_{a.ref_spp}spp.exr")
        if (a.run or a.keep) and os.path.exists(cached):
            ref, ref_secs = vr.read_exr(cached), float("nan")
            print(f"# reference read from {cached}")
        else:
            ref, ref_secs = vr.render(xml, a.ref_spp, seed=0, scene=scene)
            if a.run or a.keep:
                vr.mi.Bitmap(ref.astype("float32")).write(cached)
        print(f"Mitsuba {variant} volpath reference: {a.ref_spp} spp in {ref_secs:.1f} s; "
              "region means " + ", ".join(f"{r} {vr.region_mean(ref, masks[r]):.5f}"
                                          for r in vr.REGIONS))

        print("\nOurs (liquidsim render, whole process) against the reference (block / mean):")
        exr = os.path.join(run, "images", f"{FRAME:06d}.exr")
        rows = []  # (spp, seconds, seconds rendering, {region: (block, mean)})
        for spp in [int(s) for s in a.ours_spp.split(",")]:
            t = time.perf_counter()
            out = liquidsim(a.liquidsim, "render", run, "--frame", str(FRAME), "--spp",
                            str(spp), "--exr", "--force")
            secs = time.perf_counter() - t
            m = re.search(r"in ([0-9.]+) s", out.stdout + out.stderr)
            inner = float(m.group(1)) if m else float("nan")
            img = vr.read_exr(exr)
            e = errors(img, ref, masks)
            rows.append((spp, secs, inner, e))
            signed = [vr.region_mean(img, masks[r]) / vr.region_mean(ref, masks[r]) - 1.0
                      for r in vr.REGIONS]
            print(f"  {spp:5d} spp {secs:7.3f} s ({inner:.2f} s rendering)  " + "  ".join(
                f"{r} {100 * e[r][0]:6.2f}% / {100 * e[r][1]:5.2f}%" for r in vr.REGIONS))
            print("        signed region means against the reference: " + ", ".join(
                f"{r} {100 * d:+.1f}%" for r, d in zip(vr.REGIONS, signed)))

        # The ladder goes on doubling until Mitsuba's block error in every region is below
        # our best there (or a quarter of the reference's samples: beyond it the reference's
        # own noise dominates the error).
        best = {r: min(e[r][0] for _, _, _, e in rows) for r in vr.REGIONS}
        ladder = []  # (spp, seconds, {region: (block, mean)})
        print("\nMitsuba volpath ladder against the reference (block / mean):")
        spps = [int(s) for s in a.ladder.split(",")]
        while spps:
            spp = spps.pop(0)
            secs, errs = [], []
            # Twice, with other seeds: the first may include compiling kernels of this size.
            for k in range(2):
                img, t = vr.render(xml, spp, seed=1000 + 2 * spp + k, scene=scene)
                secs.append(t)
                errs.append(errors(img, ref, masks))
            e = {r: tuple(sum(x[r][i] for x in errs) / len(errs) for i in range(2))
                 for r in vr.REGIONS}
            ladder.append((spp, min(secs), e))
            print(f"  {spp:5d} spp {min(secs):7.3f} s  " + "  ".join(
                f"{r} {100 * e[r][0]:6.2f}% / {100 * e[r][1]:5.2f}%" for r in vr.REGIONS))
            if (not spps and 2 * spp <= a.ref_spp // 4
                    and any(e[r][0] > best[r] for r in vr.REGIONS)):
                spps.append(2 * spp)

        for i, kind in enumerate(("block", "mean")):
            print(f"\nTime to the same {kind} error (Mitsuba interpolated on its ladder):")
            for spp, secs, inner, e in rows:
                for r in (*vr.REGIONS, "frame"):
                    if r == "frame":
                        err = max(e[q][i] for q in vr.REGIONS)
                        lad = [(t, max(le[q][i] for q in vr.REGIONS)) for _, t, le in ladder]
                    else:
                        err = e[r][i]
                        lad = [(t, le[r][i]) for _, t, le in ladder]
                    mt, how = time_to(err, lad)
                    print(f"  ours {spp:4d} spp {r:6s}: {100 * err:6.2f}% in {secs:6.2f} s; "
                          f"Mitsuba {mt:7.3f} s ({how}); ours/Mitsuba {secs / mt:7.2f} "
                          f"({inner / mt:.2f} rendering alone)")
    finally:
        if tmp:
            shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    main()
