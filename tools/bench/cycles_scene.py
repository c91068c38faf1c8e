# Blender (3.4) script: renders yuz bench's comparison scene with Cycles, so the two renderers
# can be compared on the same mesh and light. Run by tools/bench/compare_cycles.sh:
#
#   blender -b --factory-startup --python cycles_scene.py -- MESH.obj OUT.exr W H SPP SECONDS
#
# SECONDS > 0 renders for that long (Cycles' time limit, samples uncapped); 0 renders SPP samples.
# The scene is yuz bench's defaults: camera at (0,0,3) looking at the origin, 45 degree vertical
# field of view, a delta sun travelling along (-1,-1,-1) with irradiance 3, a constant sky of
# radiance 0.3, one smooth grey Lambert material (albedo 0.8), path length 4 (the camera ray and
# three bounces), a one-pixel box filter, no denoising, no adaptive sampling, 2 threads.
import sys

import bpy
from mathutils import Vector

mesh, out, width, height, spp, seconds = sys.argv[sys.argv.index("--") + 1 :]
width, height, spp, seconds = int(width), int(height), int(spp), float(seconds)

bpy.ops.wm.read_factory_settings(use_empty=True)
scene = bpy.context.scene


# OBJ is y-up; Blender is z-up: (x, y, z) -> (x, -z, y), as the OBJ importer converts.
def blender(x, y, z):
    return Vector((x, -z, y))


bpy.ops.wm.obj_import(filepath=mesh)
obj = bpy.context.selected_objects[0]
bpy.context.view_layer.objects.active = obj
bpy.ops.object.shade_smooth()
material = bpy.data.materials.new("grey")
material.use_nodes = True
nodes = material.node_tree.nodes
nodes.clear()
diffuse = nodes.new("ShaderNodeBsdfDiffuse")
diffuse.inputs["Color"].default_value = (0.8, 0.8, 0.8, 1.0)
diffuse.inputs["Roughness"].default_value = 0.0
output = nodes.new("ShaderNodeOutputMaterial")
material.node_tree.links.new(diffuse.outputs["BSDF"], output.inputs["Surface"])
obj.data.materials.clear()
obj.data.materials.append(material)

camera_data = bpy.data.cameras.new("camera")
camera_data.sensor_fit = "VERTICAL"
camera_data.angle_y = 45.0 * 3.141592653589793 / 180.0
camera = bpy.data.objects.new("camera", camera_data)
scene.collection.objects.link(camera)
camera.location = blender(0, 0, 3)
camera.rotation_euler = (blender(0, 0, 0) - camera.location).to_track_quat("-Z", "Y").to_euler()
scene.camera = camera

sun_data = bpy.data.lights.new("sun", type="SUN")
sun_data.energy = 3.0  # irradiance, W/m^2, as yuz bench's --sun
sun_data.angle = 0.0
sun = bpy.data.objects.new("sun", sun_data)
scene.collection.objects.link(sun)
sun.rotation_euler = blender(-1, -1, -1).to_track_quat("-Z", "Y").to_euler()

world = bpy.data.worlds.new("sky")
world.use_nodes = True
background = world.node_tree.nodes["Background"]
background.inputs["Color"].default_value = (1.0, 1.0, 1.0, 1.0)
background.inputs["Strength"].default_value = 0.3
scene.world = world

scene.render.engine = "CYCLES"
cycles = scene.cycles
cycles.device = "CPU"
cycles.use_denoising = False
cycles.use_adaptive_sampling = False
cycles.max_bounces = 3
cycles.diffuse_bounces = 3
cycles.glossy_bounces = 3
cycles.transmission_bounces = 3
cycles.transparent_max_bounces = 3
cycles.samples = spp if seconds <= 0 else 1 << 20
cycles.time_limit = max(seconds, 0.0)
cycles.pixel_filter_type = "BOX"
cycles.filter_width = 1.0
scene.render.threads_mode = "FIXED"
scene.render.threads = 2
scene.render.resolution_x = width
scene.render.resolution_y = height
scene.render.resolution_percentage = 100
scene.view_settings.view_transform = "Standard"
scene.render.image_settings.file_format = "OPEN_EXR"
scene.render.image_settings.color_depth = "32"
scene.render.filepath = out
bpy.ops.render.render(write_still=True)
