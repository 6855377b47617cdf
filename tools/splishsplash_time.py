#!/usr/bin/env python3
"""Times SPlisHSPlasH (pysplishsplash) on its bundled DamBreakModel at the particle radius of
`scenes/splishsplash_dam_break.toml` (0.015 m, 32 768 particles), for the side-by-side
comparison with that scene. Not part of CI.

    pip install pysplishsplash
    python3 tools/splishsplash_time.py [STOP_AT_SECONDS] [PARTICLE_RADIUS]

Prints particles, simulated time, steps, wall time and simulated seconds per wall-clock second,
timed from the first step (the boundary maps are built before it, inside runSimulation).
Run `liquidsim simulate scenes/splishsplash_dam_break.toml` in the same session to compare;
its summary line prints the same rate.
"""

import ctypes
import json
import os
import shutil
import sys
import sysconfig
import tempfile
import time

# pysplishsplash segfaults on import unless the system GL is loaded first.
try:
    ctypes.CDLL("libGL.so.1", mode=ctypes.RTLD_GLOBAL)
except OSError:
    pass
import pysplishsplash as sph  # noqa: E402


def bundled_scene():
    """The DamBreakModel.json installed with pysplishsplash (beside its `bin/data`)."""
    candidates = [
        os.path.join(sysconfig.get_path("scripts"), "data", "Scenes", "DamBreakModel.json"),
        os.path.join(os.path.dirname(sys.executable), "data", "Scenes", "DamBreakModel.json"),
    ]
    for c in candidates:
        if os.path.exists(c):
            return c
    sys.exit("DamBreakModel.json not found beside the pysplishsplash install: " + ", ".join(candidates))


def main():
    stop = float(sys.argv[1]) if len(sys.argv) > 1 else 1.0
    radius = float(sys.argv[2]) if len(sys.argv) > 2 else 0.015
    src = bundled_scene()
    work = tempfile.mkdtemp(prefix="splishsplash_")
    try:
        # The scene refers to ../models/UnitBox.obj: keep that layout.
        os.makedirs(os.path.join(work, "Scenes"))
        os.symlink(os.path.join(os.path.dirname(os.path.dirname(src)), "models"),
                   os.path.join(work, "models"))
        with open(src) as f:
            scene = json.load(f)
        scene["Configuration"]["particleRadius"] = radius
        path = os.path.join(work, "Scenes", "DamBreakModel.json")
        with open(path, "w") as f:
            json.dump(scene, f, indent=1)

        steps = [0]
        first = [None]

        def on_step():
            steps[0] += 1
            if first[0] is None:
                first[0] = time.time()

        base = sph.Exec.SimulatorBase()
        base.init(sceneFile=path, useGui=False, outputDir=os.path.join(work, "out"),
                  stopAt=stop, useCache=False)
        base.setTimeStepCB(on_step)
        base.initSimulation()
        start = time.time()
        base.runSimulation()
        end = time.time()
        n = sph.Simulation.getCurrent().getFluidModel(0).numActiveParticles()
        simulated = sph.TimeManager.getCurrent().getTime()
        wall = end - (first[0] or start)
        print(f"SPlisHSPlasH DFSPH DamBreakModel r={radius}: {n} particles, {simulated:.3f} s in "
              f"{steps[0]} steps, {wall:.2f} s wall ({end - start:.2f} s with setup): "
              f"{simulated / wall:.4f} simulated s per wall s, {wall / max(steps[0], 1) * 1e3:.1f} ms "
              f"per step of {simulated / max(steps[0], 1) * 1e3:.2f} ms")
        base.cleanup()
    finally:
        shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    main()
