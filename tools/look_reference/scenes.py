# The look reference's scenes, rendered by Blender's Cycles: simple objects
# under Blender's bundled HDR environments, each once bare, once with the
# object's mask and once with particle hair of the object's own colour.
#
# Run by tools/look-reference:
#   blender -b --factory-startup --python scenes.py -- OUT_DIR SIZE SAMPLES
# writes OUT_DIR/<scene>/bare.exr (the "photo": linear RGB, the environment
# behind), mask.png (the object's coverage) and hair.exr (the furry object
# alone: premultiplied RGBA, alpha = object and hair).
#
# The camera is orthographic, as Fur's is: the image's shorter edge spans
# ORTHO_SCALE world units, so Fur's relative sizes (fractions of that edge)
# turn into world units by multiplying with it.

import math
import os
import sys

import bpy
from mathutils import Vector

ORTHO_SCALE = 3.0

# Fur's defaults, as fractions of the image's shorter edge (fur --help-settings).
HAIR_LENGTH = 0.03
HAIR_WIDTH = 0.002
TIP_WIDTH = 0.2        # a fraction of the root's width
HAIR_DENSITY = 5e5     # strands per square of the shorter edge, over the object's projection
HAIR_RANDOMNESS = 0.3
DROOP = 0.5            # how far the strands lean down, against 1 along the normal

# name: (object, base colour (linear RGB), environment, rotation in degrees)
SCENES = {
    "white-sphere": ("sphere", (0.80, 0.80, 0.80), "courtyard.exr", (0, 0, 0)),
    "red-box": ("box", (0.60, 0.04, 0.03), "studio.exr", (25, 0, 35)),
    "grey-torus": ("torus", (0.25, 0.25, 0.25), "sunset.exr", (65, 0, 20)),
}


def world_folder():
    for root in bpy.utils.resource_path("LOCAL"), bpy.utils.resource_path("SYSTEM"), "/usr/share/blender":
        folder = os.path.join(root, "datafiles", "studiolights", "world")
        if os.path.isdir(folder):
            return folder
    raise SystemExit("look reference: Blender's studiolights/world folder is missing")


def clear_scene():
    bpy.ops.wm.read_factory_settings(use_empty=True)


def add_object(kind):
    if kind == "sphere":
        bpy.ops.mesh.primitive_uv_sphere_add(segments=96, ring_count=48, radius=0.85)
    elif kind == "box":
        bpy.ops.mesh.primitive_cube_add(size=1.35)
        bevel = bpy.context.object.modifiers.new("round", "BEVEL")
        bevel.width, bevel.segments = 0.22, 6
        bpy.ops.object.modifier_apply(modifier=bevel.name)
    elif kind == "torus":
        bpy.ops.mesh.primitive_torus_add(major_radius=0.75, minor_radius=0.32,
                                         major_segments=96, minor_segments=32)
    else:
        raise ValueError(kind)
    obj = bpy.context.object
    bpy.ops.object.shade_smooth()
    return obj


def surface_material(color):
    mat = bpy.data.materials.new("surface")
    mat.use_nodes = True
    bsdf = mat.node_tree.nodes["Principled BSDF"]
    bsdf.inputs["Base Color"].default_value = (*color, 1.0)
    bsdf.inputs["Roughness"].default_value = 0.35
    bsdf.inputs["Specular"].default_value = 0.5
    return mat


def hair_material(color):
    mat = bpy.data.materials.new("hair")
    mat.use_nodes = True
    nodes = mat.node_tree.nodes
    nodes.remove(nodes["Principled BSDF"])
    hair = nodes.new("ShaderNodeBsdfHairPrincipled")
    # Direct colouring: Cycles finds the absorption that gives the fibres this
    # colour after multiple scattering, the counterpart of Fur's colour from
    # the object's reflectance.
    hair.parametrization = "COLOR"
    hair.inputs["Color"].default_value = (*color, 1.0)
    hair.inputs["Roughness"].default_value = 0.3
    hair.inputs["Radial Roughness"].default_value = 0.3
    hair.inputs["IOR"].default_value = 1.55
    hair.inputs["Random Color"].default_value = 0.1
    hair.inputs["Random Roughness"].default_value = 0.1
    mat.node_tree.links.new(hair.outputs["BSDF"], nodes["Material Output"].inputs["Surface"])
    return mat


def add_hair(obj, hair_slot):
    """Particle hair at Fur's default length, width and density."""
    mesh_area = sum(p.area for p in obj.data.polygons)  # before the rotation: same area
    # Fur counts strands over the object's projection (eq. 4.13 weighs a
    # triangle's area by its facing, v . n); Blender over the surface. Over a
    # closed surface the front half faces the camera by 1/2 on average, and
    # the back half is hidden: half the surface's area is the projected area.
    per_world_area = HAIR_DENSITY / ORTHO_SCALE ** 2 / 2
    strands = int(per_world_area * mesh_area)
    children = 10  # interpolated children around each parent: fewer particles to make

    obj.modifiers.new("hair", "PARTICLE_SYSTEM")
    ps = obj.particle_systems[0].settings
    ps.type = "HAIR"
    ps.use_advanced_hair = True
    ps.count = strands // children
    ps.hair_step = 5
    ps.render_step = 3
    ps.display_step = 2
    ps.emit_from = "FACE"
    ps.distribution = "RAND"
    ps.use_even_distribution = True
    # With the velocities shown ("advanced"), a strand's direction is its
    # start velocity: the normal, a lean down the image (Fur combs toward
    # g_y = 1; here world -Z, in the object's frame) and a random part; its
    # length is 4 times the velocity (Blender's "Hair Length" is 4 x the
    # normal factor). Scaled so that a strand is Fur's hair_length.
    length = HAIR_LENGTH * ORTHO_SCALE / math.hypot(1.0, DROOP) / 4.0
    ps.normal_factor = length
    ps.object_align_factor = obj.matrix_world.to_3x3().inverted() @ Vector((0.0, 0.0, -DROOP * length))
    ps.factor_random = HAIR_RANDOMNESS * length
    ps.child_type = "INTERPOLATED"
    ps.child_nbr = 1
    ps.rendered_child_count = children
    ps.child_length = 1.0
    ps.root_radius = 1.0
    ps.tip_radius = TIP_WIDTH
    ps.radius_scale = HAIR_WIDTH * ORTHO_SCALE
    ps.material_slot = hair_slot
    obj.show_instancer_for_render = True
    return strands


def set_up(name, size, samples):
    kind, color, env, rotation = SCENES[name]
    clear_scene()
    scene = bpy.context.scene
    scene.render.engine = "CYCLES"
    scene.cycles.device = "CPU"
    scene.cycles.samples = samples
    scene.cycles.use_adaptive_sampling = False
    scene.cycles.use_denoising = False
    scene.cycles.max_bounces = 6
    scene.cycles.seed = 1
    scene.render.threads_mode = "FIXED"
    scene.render.threads = 2
    scene.render.resolution_x = scene.render.resolution_y = size
    scene.render.resolution_percentage = 100
    scene.view_settings.view_transform = "Standard"

    world = bpy.data.worlds.new("environment")
    scene.world = world
    world.use_nodes = True
    texture = world.node_tree.nodes.new("ShaderNodeTexEnvironment")
    texture.image = bpy.data.images.load(os.path.join(world_folder(), env))
    world.node_tree.links.new(texture.outputs["Color"], world.node_tree.nodes["Background"].inputs["Color"])

    # Looking along +Y: the image's up is world +Z, so the sky is above, as in a photo.
    camera = bpy.data.objects.new("camera", bpy.data.cameras.new("camera"))
    scene.collection.objects.link(camera)
    camera.data.type = "ORTHO"
    camera.data.ortho_scale = ORTHO_SCALE
    camera.location = (0.0, -10.0, 0.0)
    camera.rotation_euler = (math.radians(90.0), 0.0, 0.0)
    scene.camera = camera

    obj = add_object(kind)
    obj.rotation_euler = tuple(math.radians(a) for a in rotation)
    bpy.context.view_layer.update()
    obj.data.materials.append(surface_material(color))
    obj.data.materials.append(hair_material(color))
    return scene, obj


def render(scene, path, transparent, samples=None, file_format="OPEN_EXR"):
    scene.render.film_transparent = transparent
    if samples is not None:
        scene.cycles.samples = samples
    settings = scene.render.image_settings
    settings.file_format = file_format
    if file_format == "OPEN_EXR":
        settings.color_mode = "RGBA" if transparent else "RGB"
        settings.color_depth = "32"
        settings.exr_codec = "ZIP"
    else:
        settings.color_mode = "BW"
        settings.color_depth = "16"
    scene.render.filepath = path
    bpy.ops.render.render(write_still=True)


def mask_render(scene, obj, path):
    """The object's coverage: a flat white emitter on a black world, one pass."""
    flat = bpy.data.materials.new("mask")
    flat.use_nodes = True
    nodes = flat.node_tree.nodes
    nodes.remove(nodes["Principled BSDF"])
    emit = nodes.new("ShaderNodeEmission")
    flat.node_tree.links.new(emit.outputs["Emission"], nodes["Material Output"].inputs["Surface"])
    obj.data.materials[0] = flat
    world = bpy.data.worlds.new("black")
    world.use_nodes = True
    world.node_tree.nodes["Background"].inputs["Strength"].default_value = 0.0
    scene.world = world
    scene.cycles.max_bounces = 0
    render(scene, path, transparent=False, samples=16, file_format="PNG")


def main():
    args = sys.argv[sys.argv.index("--") + 1:]
    out, size, samples = args[0], int(args[1]), int(args[2])
    only = args[3:] or list(SCENES)
    for name in only:
        folder = os.path.join(out, name)
        os.makedirs(folder, exist_ok=True)
        scene, obj = set_up(name, size, samples)
        render(scene, os.path.join(folder, "bare.exr"), transparent=False)
        strands = add_hair(obj, obj.data.materials[1].name)
        render(scene, os.path.join(folder, "hair.exr"), transparent=True)
        with open(os.path.join(folder, "strands.txt"), "w") as f:
            f.write(f"{strands}\n")
        obj.particle_systems[0].settings.count = 0
        obj.modifiers.remove(obj.modifiers["hair"])
        mask_render(scene, obj, os.path.join(folder, "mask.png"))


main()
