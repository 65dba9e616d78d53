"""Import glTF files into headless Blender and sample their nodes.

Usage: ``python blender_gltf_worker.py OUT.npz FS N IN.gltf...`` (run by tests/test_data_export.py).

Run in a subprocess (``bpy`` is optional and a native crash must not take the caller
down). For each input, after ``bpy.ops.wm.read_factory_settings(use_empty=True)`` and the
scene rate set to ``FS``, the file is imported with ``bpy.ops.import_scene.gltf``; every
node's ``location`` F-curves are evaluated at the frames of samples ``0 .. N - 1``
(``frame = t / FS * fps``, the importer's time-to-frame map) as imported ("raw"), and
again after :func:`dppla_bench.keys.export.apply_gltf_tangents_in_blender` ("fixed"); the scene itself is
also evaluated (``frame_set`` and ``matrix_world``) after the fix. Positions are turned
back from Blender's Z-up to glTF's Y-up axes. Exit status 3: ``bpy`` cannot be imported.
"""

import sys

import numpy as np


def sample(path, fs, n):
    import bpy

    from dppla_bench.keys import export

    bpy.ops.wm.read_factory_settings(use_empty=True)
    scene = bpy.context.scene
    fps = round(fs)
    scene.render.fps, scene.render.fps_base = fps, fps / fs  # Blender's rate is fps / fps_base
    result = bpy.ops.import_scene.gltf(filepath=path)
    if "FINISHED" not in result:
        raise RuntimeError(f"import of {path} returned {result}")
    tracks = export.read_gltf_tracks(path)
    F = scene.render.fps * scene.render.fps_base  # what the importer multiplies times by
    frames = np.arange(n) / fs * F
    to_gltf = export.GLTF_TO_BLENDER.T  # orthogonal: its inverse is its transpose

    def curves():
        out = np.empty((len(tracks), n, 3))
        for j, tr in enumerate(tracks):
            action = export.blender_action(bpy.data.objects[tr.name])
            for i in range(3):
                fc = action.fcurves.find("location", index=i)
                out[j, :, i] = [fc.evaluate(float(f)) for f in frames]
        return out @ to_gltf.T

    raw = curves()
    info = []
    for tr in tracks:
        obj = bpy.data.objects[tr.name]
        ipo = [fc.keyframe_points[0].interpolation for fc in export.blender_action(obj).fcurves]
        info.append(f"{tr.name}: {obj.type} {tr.interpolation} {ipo}")
    n_fixed = export.apply_gltf_tangents_in_blender(path)
    fixed = curves()
    world = np.full((len(tracks), n, 3), np.nan)
    if F == fs:  # sample t is frame t: let the scene itself evaluate
        for t in range(n):
            scene.frame_set(t)
            for j, tr in enumerate(tracks):
                world[j, t] = bpy.data.objects[tr.name].matrix_world.translation
        world = world @ to_gltf.T
    return raw, fixed, world, n_fixed, info


def main(argv):
    """Sample every input file; write ``raw_i``, ``fixed_i``, ``world_i`` to OUT.npz."""
    try:
        import bpy
    except Exception as exc:  # ImportError, or a broken native module
        print(f"{type(exc).__name__}: {exc}", file=sys.stderr)
        return 3
    out_path, fs, n, paths = argv[0], float(argv[1]), int(argv[2]), argv[3:]
    out = {"version": np.array(bpy.app.version_string)}
    for i, path in enumerate(paths):
        raw, fixed, world, n_fixed, info = sample(path, fs, n)
        out.update({f"raw_{i}": raw, f"fixed_{i}": fixed, f"world_{i}": world,
                    f"n_fixed_{i}": np.array(n_fixed), f"info_{i}": np.array(info)})
    np.savez(out_path, **out)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
