# Renders OBJ files of the character with Blender (headless):
#   blender -b --python render_preview.py -- OUT.png VIEW MESH.obj [TEXTURE.png] [--wire]
# VIEW: front, side, three_quarter, hand (close-up of the left hand), elbow (left elbow),
# head or profile. --wire overlays the triangle edges.
# Cycles on the CPU, so it needs no display or GPU.
import math
import sys

import bpy

argv = sys.argv[sys.argv.index("--") + 1:]
out, view, obj_path = argv[0], argv[1], argv[2]
texture = argv[3] if len(argv) > 3 and not argv[3].startswith("--") else None
wire = "--wire" in argv

bpy.ops.wm.read_factory_settings(use_empty=True)
scene = bpy.context.scene
bpy.ops.wm.obj_import(filepath=obj_path, forward_axis="Y", up_axis="Z")
obj = bpy.context.selected_objects[0]
# The OBJ is Y-up; Blender is Z-up: rotate so the character stands on the XY plane.
obj.rotation_euler = (math.radians(90), 0, 0)
for poly in obj.data.polygons:
    poly.use_smooth = True

mat = bpy.data.materials.new("skin")
mat.use_nodes = True
nodes = mat.node_tree.nodes
bsdf = nodes["Principled BSDF"]
bsdf.inputs["Roughness"].default_value = 0.6
if texture:
    tex = nodes.new("ShaderNodeTexImage")
    tex.image = bpy.data.images.load(texture)
    tex.interpolation = "Linear"
    mat.node_tree.links.new(tex.outputs["Color"], bsdf.inputs["Base Color"])
else:
    bsdf.inputs["Base Color"].default_value = (0.8, 0.75, 0.7, 1)
obj.data.materials.clear()
obj.data.materials.append(mat)
if wire:
    mod = obj.modifiers.new("wire", "WIREFRAME")
    mod.thickness = 0.0006
    mod.use_replace = False
    mod.material_offset = 1
    wmat = bpy.data.materials.new("wire")
    wmat.use_nodes = True
    wmat.node_tree.nodes["Principled BSDF"].inputs["Base Color"].default_value = (0.02, 0.02, 0.02, 1)
    obj.data.materials.append(wmat)

# Views: camera position (Blender coordinates: x right, -y front, z up) and target.
views = {
    "front": ((0.0, -4.2, 0.95), (0.0, 0.0, 0.9), 32),
    "side": ((4.2, 0.0, 0.95), (0.0, 0.0, 0.9), 32),
    "three_quarter": ((2.6, -3.4, 1.5), (0.0, 0.0, 0.9), 32),
    "hand": ((0.8, -0.45, 1.75), (0.79, 0.0, 1.42), 20),
    "elbow": ((0.75, -1.0, 1.6), (0.45, 0.0, 1.35), 30),
    "head": ((0.35, -0.9, 1.7), (0.0, 0.0, 1.62), 22),
    "profile": ((0.9, 0.0, 1.62), (0.0, 0.0, 1.62), 22),
}
cam_pos, target, fov = views[view]
cam_data = bpy.data.cameras.new("cam")
cam_data.angle = math.radians(fov)
cam = bpy.data.objects.new("cam", cam_data)
scene.collection.objects.link(cam)
cam.location = cam_pos
direction = [t - c for t, c in zip(target, cam_pos)]
cam.rotation_euler = (0, 0, 0)
import mathutils
cam.rotation_euler = mathutils.Vector(direction).to_track_quat("-Z", "Y").to_euler()
scene.camera = cam

for name, loc, energy in (("key", (3, -4, 5), 250), ("fill", (-4, -2, 2), 80), ("rim", (0, 5, 4), 120)):
    light = bpy.data.lights.new(name, "AREA")
    light.energy = energy
    light.size = 3
    lo = bpy.data.objects.new(name, light)
    lo.location = loc
    lo.rotation_euler = mathutils.Vector([-v for v in loc]).to_track_quat("-Z", "Y").to_euler()
    scene.collection.objects.link(lo)

world = bpy.data.worlds.new("w")
world.use_nodes = True
world.node_tree.nodes["Background"].inputs["Color"].default_value = (0.25, 0.27, 0.3, 1)
scene.world = world
bpy.ops.mesh.primitive_plane_add(size=6, location=(0, 0, 0))

scene.render.engine = "CYCLES"
scene.cycles.device = "CPU"
scene.cycles.samples = 64
scene.cycles.use_denoising = False  # Debian's Blender has no OpenImageDenoise
scene.cycles.filter_width = 2.0     # softer pixel filter: less noise, smaller PNG
scene.render.resolution_x = 640
scene.render.resolution_y = 640
scene.render.filepath = out
bpy.ops.render.render(write_still=True)
