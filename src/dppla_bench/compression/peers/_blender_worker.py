"""Blender F-curve Decimate of one trajectory at several settings; ``python -m ... IN.npz OUT.npz``.

Kept apart from the caller: ``bpy`` is optional and a native crash must not take the
caller down. Exit status 3: ``bpy`` cannot be imported (the message on stderr).
"""

import sys

import numpy as np

from ...utils import NO_BPY, bpy_importable


def decimate(X, mode, factor, margin):
    import bpy

    bpy.ops.wm.read_factory_settings(use_empty=True)
    n, d = X.shape
    curves = []
    for k in range((d + 2) // 3):
        obj = bpy.data.objects.new(f"channels{k}", None)
        bpy.context.scene.collection.objects.link(obj)
        obj.animation_data_create()
        obj.animation_data.action = bpy.data.actions.new(f"action{k}")
        for i in range(min(3, d - 3 * k)):
            fc = obj.animation_data.action.fcurves.new("location", index=i)
            fc.keyframe_points.add(n)
            fc.keyframe_points.foreach_set("co", np.c_[np.arange(n), X[:, 3 * k + i]].ravel().astype(np.float32))
            for kp in fc.keyframe_points:
                kp.interpolation = "BEZIER"
                kp.select_control_point = True
            fc.update()
            curves.append(fc)
        obj.select_set(True)
        bpy.context.view_layer.objects.active = obj
    win = bpy.context.window_manager.windows[0]
    area = win.screen.areas[0]
    area.type = "GRAPH_EDITOR"
    area.spaces.active.dopesheet.show_only_selected = False
    with bpy.context.temp_override(window=win, area=area, region=area.regions[-1]):
        if mode == "ratio":
            bpy.ops.graph.decimate(mode="RATIO", factor=factor)
        else:
            bpy.ops.graph.decimate(mode="ERROR", remove_error_margin=margin)
    keys, Y = [], np.empty((n, d))
    for j, fc in enumerate(curves):
        pts = fc.keyframe_points
        keys.append(np.array([(*p.co, *p.handle_left, *p.handle_right) for p in pts], dtype=np.float64))
        Y[:, j] = [fc.evaluate(float(t)) for t in range(n)]
    return keys, Y, bpy.app.version_string


def main(argv):
    """Decimate ``X`` once per setting of the input file (one Blender start for all)."""
    if not bpy_importable():
        return NO_BPY
    with np.load(argv[0]) as z:
        X, modes = z["X"], [str(m) for m in z["modes"]]
        factors, margins = z["factors"], z["margins"]
    out = {}
    for i, mode in enumerate(modes):
        keys, Y, version = decimate(X, mode, float(factors[i]), float(margins[i]))
        out.update({f"s{i}_keys{j}": k for j, k in enumerate(keys)}, **{f"s{i}_Y": Y})
    np.savez(argv[1], version=np.array(version), **out)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
