"""Import a glTF file of keys into Blender with its tangents; ``python -m dppla_bench.keys.blender_import IN.gltf OUT.blend``.

Blender 4.2's glTF importer keeps a CUBICSPLINE sampler's keys but drops its tangents
(Hermite and Bezier keys come in off by millimetres to centimetres). This entry point,
run by an interpreter with ``bpy`` (the ``peers`` extra, which ``make`` installs), starts
an empty scene at the file's rate (``render.fps = round(fs)``, ``fps_base = 1``: the
importer turns seconds into frames by ``fps``, so a key at ``t / fs`` s lands on frame
``t * fps / fs``, sample ``t`` itself at an integer rate), imports the file
(``bpy.ops.import_scene.gltf``: glTF's Y-up becomes Blender's Z-up), runs
:func:`dppla_bench.keys.export.apply_gltf_tangents_in_blender` and saves ``OUT.blend``.

It is its own process, so ``bpy`` is imported here only (never by the library). Exit
status 0, or 2 with one line on stderr: no ``bpy`` (and how to get it), or a file that
cannot be used.
"""

from __future__ import annotations

import json
import os
import struct
import sys
from collections.abc import Sequence

from ..errors import DpplaError
from .blend import GET_BPY, scene_rate
from .export import _fail, apply_gltf_tangents_in_blender, read_gltf_tracks


def _meta(path: str) -> dict:
    """The ``dppla_bench`` extras of a ``.gltf`` or ``.glb`` asset (empty if none)."""
    with open(path, "rb") as fh:
        raw = fh.read()
    if raw[:4] == b"glTF":
        n = struct.unpack_from("<I", raw, 12)[0]
        doc = json.loads(raw[20:20 + n])
    else:
        doc = json.loads(raw)
    return doc.get("asset", {}).get("extras", {}).get("dppla_bench", {})


def import_gltf(path: str, out: str) -> tuple[int, int]:
    """Import ``path`` into an empty Blender scene, give it the file's tangents, save ``out``.

    Parameters
    ----------
    path : str
        A ``.gltf`` or ``.glb`` written by :func:`dppla_bench.keys.export.write_gltf`.
    out : str
        The ``.blend`` to write.

    Returns
    -------
    (int, int)
        The objects animated and the F-curves given tangents.
    """
    import bpy  # only here: this module runs as its own process

    tracks = read_gltf_tracks(path)  # checks the file before Blender starts on it
    meta = _meta(path)
    bpy.ops.wm.read_factory_settings(use_empty=True)
    scene = bpy.context.scene
    if "fs" in meta:
        scene.render.fps, scene.render.fps_base = scene_rate(float(meta["fs"]))[0], 1.0
    result = bpy.ops.import_scene.gltf(filepath=os.path.abspath(path))
    if "FINISHED" not in result:
        _fail(f"{path}: Blender's glTF importer returned {sorted(result)}")
    changed = apply_gltf_tangents_in_blender(path)
    if meta:
        scene["dppla_bench"] = json.dumps(dict(meta, imported_from=os.path.basename(path),
                                               axes="glTF Y-up as Blender Z-up (x, -z, y)"))
    bpy.ops.wm.save_as_mainfile(filepath=os.path.abspath(out), check_existing=False)
    return len(tracks), changed


def main(argv: Sequence[str] | None = None) -> int:
    """Run ``IN.gltf OUT.blend``.

    Parameters
    ----------
    argv : sequence of str, optional
        ``[IN.gltf, OUT.blend]``; default ``sys.argv[1:]``.

    Returns
    -------
    int
        0 on success, 2 with one line on stderr otherwise (no ``bpy``, a bad file).
    """
    argv = list(sys.argv[1:] if argv is None else argv)
    prog = "python -m dppla_bench.keys.blender_import"
    if len(argv) != 2 or argv[0] in ("-h", "--help"):
        print(f"usage: {prog} IN.gltf|IN.glb OUT.blend\n\n{__doc__.splitlines()[0]}",
              file=sys.stdout if argv[:1] in (["-h"], ["--help"]) else sys.stderr)
        return 0 if argv[:1] in (["-h"], ["--help"]) else 2
    src, out = argv
    if os.path.splitext(src)[1].lower() not in (".gltf", ".glb") or not os.path.isfile(src):
        print(f"{prog}: error: {src}: no such .gltf or .glb file", file=sys.stderr)
        return 2
    if os.path.splitext(out)[1].lower() != ".blend":
        print(f"{prog}: error: the output must end in .blend; got {out!r}", file=sys.stderr)
        return 2
    try:
        import bpy  # noqa: F401
    except Exception as exc:  # ImportError, or a broken native module
        print(f"{prog}: error: bpy cannot be imported ({type(exc).__name__}: {exc}): {GET_BPY}",
              file=sys.stderr)
        return 2
    try:
        n, changed = import_gltf(src, out)
    except (DpplaError, OSError, ValueError, KeyError) as exc:
        print(f"{prog}: error: {' '.join(str(exc).split())}", file=sys.stderr)
        return 2
    print(f"wrote {out}: {n} objects, {changed} F-curves given the file's CUBICSPLINE tangents")
    return 0


if __name__ == "__main__":
    sys.exit(main())
