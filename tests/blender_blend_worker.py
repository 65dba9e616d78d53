"""Open .blend files in headless Blender and evaluate their objects' location F-curves.

Usage: ``python blender_blend_worker.py OUT.npz FRAMES.npy IN.blend...`` (run by
tests/test_keys_export.py). Run in a subprocess, a fresh Blender per run: each input is
opened with ``bpy.ops.wm.open_mainfile``; every animated object's ``location``
F-curves are evaluated (``fcurve.evaluate``) at the frames of FRAMES.npy, and the scene
itself at every integer frame among them (``frame_set`` and ``matrix_world``). Also
written: the objects' names, the scene's rate (``fps``, ``fps_base``), unit scale and
``dppla_bench`` property, and every keyframe's interpolation and handle types and its
``co`` and handles. Exit status 3: ``bpy`` cannot be imported.
"""

import sys

import numpy as np


def sample(path, frames):
    import bpy

    bpy.ops.wm.open_mainfile(filepath=path)
    scene = bpy.context.scene
    objs = sorted((o for o in bpy.data.objects if o.animation_data and o.animation_data.action),
                  key=lambda o: o.name)
    curves = np.full((len(objs), len(frames), 3), np.nan)
    types, keyframes = set(), []
    for j, obj in enumerate(objs):
        for i in range(3):
            fc = obj.animation_data.action.fcurves.find("location", index=i)
            if fc is None:
                continue
            curves[j, :, i] = [fc.evaluate(float(f)) for f in frames]
            for kp in fc.keyframe_points:
                types.add(f"{kp.interpolation} {kp.handle_left_type} {kp.handle_right_type}")
            keyframes.append(np.array([(*kp.co, *kp.handle_left, *kp.handle_right)
                                       for kp in fc.keyframe_points]))
    whole = np.flatnonzero(frames == np.round(frames))
    world = np.full((len(objs), len(frames), 3), np.nan)
    for t in whole:
        scene.frame_set(int(frames[t]))
        for j, obj in enumerate(objs):
            world[j, t] = obj.matrix_world.translation
    return {"names": np.array([o.name for o in objs]), "curves": curves, "world": world,
            "fps": np.array(scene.render.fps), "fps_base": np.array(scene.render.fps_base),
            "scale_length": np.array(scene.unit_settings.scale_length),
            "meta": np.array(str(scene.get("dppla_bench", ""))), "types": np.array(sorted(types)),
            "frame_range": np.array([scene.frame_start, scene.frame_end]),
            "keyframes": np.concatenate(keyframes) if keyframes else np.zeros((0, 6))}


def main(argv):
    """Sample every input file; write ``KEY_i`` for each key of :func:`sample` to OUT.npz."""
    try:
        import bpy
    except Exception as exc:  # ImportError, or a broken native module
        print(f"{type(exc).__name__}: {exc}", file=sys.stderr)
        return 3
    out_path, frames, paths = argv[0], np.load(argv[1]), argv[2:]
    out = {"version": np.array(bpy.app.version_string)}
    for i, path in enumerate(paths):
        out.update({f"{k}_{i}": v for k, v in sample(path, frames).items()})
    np.savez(out_path, **out)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
