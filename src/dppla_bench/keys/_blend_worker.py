"""Write F-curves into a new ``.blend`` file; ``python -m dppla_bench.keys._blend_worker IN.npz OUT.blend``.

Run by :func:`dppla_bench.keys.blend.write_blend` in a subprocess: ``bpy`` is optional
and a native crash must not take the caller down. ``IN.npz`` holds the curves of
:func:`dppla_bench.keys.blend.blend_curves` (names, index, interpolation, co, left,
right) and ``meta`` (JSON). Exit status 3: ``bpy`` cannot be imported (the message on
stderr).
"""

import json
import sys

import numpy as np

from ..utils import NO_BPY, bpy_importable


def write(z, out_path):
    import bpy

    meta = json.loads(str(z["meta"]))
    bpy.ops.wm.read_factory_settings(use_empty=True)
    scene = bpy.context.scene
    scene.name = meta["name"]
    scene.render.fps, scene.render.fps_base = int(meta["fps"]), float(meta["fps_base"])
    scene.unit_settings.system, scene.unit_settings.scale_length = "METRIC", 1.0
    scene.unit_settings.length_unit = "METERS"
    scene.frame_start, scene.frame_end = int(meta["key_samples"][0]), int(meta["key_samples"][-1])
    scene["dppla_bench"] = json.dumps(meta)
    coll = bpy.data.collections.new(meta["name"])
    scene.collection.children.link(coll)
    names, index, ipo = [str(v) for v in z["names"]], z["index"], [str(v) for v in z["interpolation"]]
    co, left, right = z["co"], z["left"], z["right"]
    objects = {}
    for c, nm in enumerate(names):
        obj = objects.get(nm)
        if obj is None:
            obj = bpy.data.objects.new(nm, None)
            if obj.name != nm:
                raise RuntimeError(f"Blender named the object {obj.name!r}, not {nm!r}")
            obj.empty_display_type, obj.empty_display_size = "SPHERE", 0.02
            coll.objects.link(obj)
            obj.animation_data_create()
            obj.animation_data.action = bpy.data.actions.new(f"{meta['name']}: {nm}")
            objects[nm] = obj
        fc = obj.animation_data.action.fcurves.new("location", index=int(index[c]), action_group=nm)
        kps = fc.keyframe_points
        kps.add(len(co[c]))
        kps.foreach_set("co", co[c].astype(np.float32).ravel())
        kps.foreach_set("handle_left", left[c].astype(np.float32).ravel())
        kps.foreach_set("handle_right", right[c].astype(np.float32).ravel())
        for kp in kps:
            kp.interpolation = ipo[c]
            kp.handle_left_type = kp.handle_right_type = "FREE"
        fc.extrapolation = "CONSTANT"
        fc.update()
        got = np.empty(2 * len(kps), dtype=np.float32)
        kps.foreach_get("handle_right", got)
        if not np.array_equal(got, right[c].astype(np.float32).ravel()):  # update() kept FREE handles
            raise RuntimeError(f"{nm} location[{int(index[c])}]: Blender moved the handles")
    scene.frame_set(scene.frame_start)
    bpy.ops.wm.save_as_mainfile(filepath=out_path, check_existing=False)
    return len(names)


def main(argv):
    """Write ``argv[1]`` (a .blend) from the curves of ``argv[0]`` (an .npz)."""
    if not bpy_importable():
        return NO_BPY
    with np.load(argv[0]) as z:
        n = write(z, argv[1])
    print(f"wrote {argv[1]}: {n} F-curves")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
