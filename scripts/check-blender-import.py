# Run by scripts/check-blender inside Blender (blender --background --factory-startup --python
# this -- GLB OUT.json FRAME...): imports the glTF file into an empty scene with Blender's own
# importer and writes, at each frame, the world location and rotation quaternion of every
# animated object, in Blender's axes (z up), as JSON: {"fps":F,"objects":{name:[{"frame":f,
# "location":[x,y,z],"quaternion":[w,x,y,z]}, ...]}}.
import json
import sys

# Blender 3.4's glTF importer still uses numpy.bool, which numpy 1.24 (Debian's) removed.
import numpy

numpy.bool = bool

import bpy  # noqa: E402

args = sys.argv[sys.argv.index("--") + 1:]
source, target, frames = args[0], args[1], [int(f) for f in args[2:]]

bpy.ops.wm.read_factory_settings(use_empty=True)
bpy.ops.import_scene.gltf(filepath=source)
scene = bpy.context.scene

animated = [o for o in scene.objects if o.animation_data and o.animation_data.action]
result = {"fps": scene.render.fps / scene.render.fps_base, "objects": {}}
for o in animated:
    result["objects"][o.name] = []
for frame in frames:
    scene.frame_set(frame)
    for o in animated:
        m = o.matrix_world
        loc = m.to_translation()
        q = m.to_quaternion()
        result["objects"][o.name].append({
            "frame": frame,
            "location": [loc.x, loc.y, loc.z],
            "quaternion": [q.w, q.x, q.y, q.z],
        })
with open(target, "w") as f:
    json.dump(result, f)
