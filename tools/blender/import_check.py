# Imports a .glb in headless Blender and prints what became of it as JSON: each mesh object's
# shape keys, its shape-key action and the action's fcurve values at the asked scene frames.
#   blender -b --factory-startup --python tools/blender/import_check.py -- FILE.glb OUT.json FRAME...
# Debian's numpy 1.24 removed np.bool, which Blender 3.4's glTF importer still uses: alias it.
import json
import sys

import numpy

if not hasattr(numpy, "bool"):
    numpy.bool = bool

import bpy

args = sys.argv[sys.argv.index("--") + 1:]
glb, out, frames = args[0], args[1], [float(f) for f in args[2:]]
bpy.ops.wm.read_factory_settings(use_empty=True)
bpy.ops.import_scene.gltf(filepath=glb)
report = {"fps": bpy.context.scene.render.fps, "objects": []}
for obj in bpy.data.objects:
    if obj.type != "MESH" or obj.data.shape_keys is None:
        continue
    key = obj.data.shape_keys
    anim = key.animation_data
    action = anim.action if anim else None
    entry = {
        "name": obj.name,
        "reference": key.reference_key.name,
        "shapeKeys": [kb.name for kb in key.key_blocks if kb != key.reference_key],
        "action": action.name if action else None,
        "values": {},
    }
    if action:
        for f in frames:
            values = {}
            for fc in action.fcurves:
                if fc.data_path.startswith('key_blocks["') and fc.data_path.endswith('"].value'):
                    values[fc.data_path[len('key_blocks["'):-len('"].value')]] = fc.evaluate(f)
            entry["values"][str(f)] = values
    report["objects"].append(entry)
with open(out, "w") as fh:
    json.dump(report, fh)
