# Renders the strands of a HAIR file (Cem Yuksel's format, as `fur grow -o`
# writes it) with Blender's Cycles on the CPU, for bench/bench_cycles.sh: the
# same strands as Fur's render, the same image size and samples a pixel.
#
#   blender -b --factory-startup --python render_hair.py -- \
#       STRANDS.hair WIDTH HEIGHT SAMPLES THREADS OUT.png
#
# Fur's world is the image's pixels (x right, y down, z toward the camera,
# seen by an orthographic camera looking down -z); here it is Blender's
# (x, -y, z), seen by an orthographic camera looking down -Z over the image.
# The strands are lit by 64 directional lights spread over the hemisphere
# toward the camera plus the standard scene's test light, as Fur's standard
# scene is lit by 64 lights cut from the photo and its test light.

import math
import struct
import sys

import bpy
import numpy as np

LIGHTS = 64
TEST_LIGHT = (0.5, 0.5, -1.0)  # Fur's test light, toward the light, Fur's frame


def read_hair(path):
    """The strands' points (n x 3, Fur's frame), radii and points per strand."""
    data = open(path, "rb").read()
    if data[:4] != b"HAIR":
        raise SystemExit(f"{path}: not a HAIR file")
    strands, points, flags, default_segments = struct.unpack_from("<4I", data, 4)
    default_thickness = struct.unpack_from("<f", data, 20)[0]
    at = 128
    if flags & 1:
        segments = np.frombuffer(data, "<u2", strands, at).astype(np.int64)
        at += 2 * strands
    else:
        segments = np.full(strands, default_segments, np.int64)
    if not flags & 2:
        raise SystemExit(f"{path}: no points array")
    xyz = np.frombuffer(data, "<f4", 3 * points, at).reshape(points, 3)
    at += 12 * points
    if flags & 4:
        radius = np.frombuffer(data, "<f4", points, at) / 2.0  # the file holds thickness
    else:
        radius = np.full(points, default_thickness / 2.0, np.float32)
    return xyz, radius, segments + 1


def strands_mesh(xyz, radius, sizes):
    """The strands as a mesh of edge chains, a 'radius' attribute on its points."""
    mesh = bpy.data.meshes.new("strands")
    blender_xyz = xyz * np.array([1.0, -1.0, 1.0], np.float32)
    mesh.vertices.add(len(xyz))
    mesh.vertices.foreach_set("co", blender_xyz.ravel())
    first = np.repeat(np.cumsum(sizes) - sizes, sizes - 1)
    step = np.arange(len(first)) - np.repeat(np.cumsum(sizes - 1) - (sizes - 1), sizes - 1)
    edges = np.stack([first + step, first + step + 1], axis=1)
    mesh.edges.add(len(edges))
    mesh.edges.foreach_set("vertices", edges.astype(np.int32).ravel())
    mesh.attributes.new("radius", "FLOAT", "POINT").data.foreach_set("value", radius.astype(np.float32))
    mesh.update()
    obj = bpy.data.objects.new("strands-mesh", mesh)
    bpy.context.scene.collection.objects.link(obj)
    obj.hide_render = True
    return obj


def hair_material():
    mat = bpy.data.materials.new("hair")
    mat.use_nodes = True
    nodes = mat.node_tree.nodes
    nodes.remove(nodes["Principled BSDF"])
    hair = nodes.new("ShaderNodeBsdfHairPrincipled")
    hair.parametrization = "MELANIN"
    hair.inputs["Melanin"].default_value = 0.5
    mat.node_tree.links.new(hair.outputs["BSDF"], nodes["Material Output"].inputs["Surface"])
    return mat


def curves_from(mesh_obj):
    """A hair curves object whose geometry nodes turn the edge chains into curves."""
    tree = bpy.data.node_groups.new("strands", "GeometryNodeTree")
    tree.outputs.new("NodeSocketGeometry", "Geometry")
    nodes, links = tree.nodes, tree.links
    info = nodes.new("GeometryNodeObjectInfo")
    info.inputs["Object"].default_value = mesh_obj
    to_curve = nodes.new("GeometryNodeMeshToCurve")
    radius = nodes.new("GeometryNodeInputNamedAttribute")
    radius.data_type = "FLOAT"
    radius.inputs["Name"].default_value = "radius"
    set_radius = nodes.new("GeometryNodeSetCurveRadius")
    material = nodes.new("GeometryNodeSetMaterial")
    material.inputs["Material"].default_value = hair_material()
    output = nodes.new("NodeGroupOutput")
    links.new(info.outputs["Geometry"], to_curve.inputs["Mesh"])
    links.new(to_curve.outputs["Curve"], set_radius.inputs["Curve"])
    links.new(radius.outputs["Attribute"], set_radius.inputs["Radius"])
    links.new(set_radius.outputs["Curve"], material.inputs["Geometry"])
    links.new(material.outputs["Geometry"], output.inputs["Geometry"])

    obj = bpy.data.objects.new("strands", bpy.data.hair_curves.new("strands"))
    bpy.context.scene.collection.objects.link(obj)
    obj.modifiers.new("strands", "NODES").node_group = tree
    return obj


def add_sun(direction_fur, strength):
    """A sun shining from direction_fur (toward the light, Fur's frame)."""
    d = np.array(direction_fur, float) * np.array([1.0, -1.0, 1.0])
    d /= np.linalg.norm(d)
    light = bpy.data.lights.new("sun", "SUN")
    light.energy = strength
    light.angle = math.radians(2.0)
    obj = bpy.data.objects.new("sun", light)
    bpy.context.scene.collection.objects.link(obj)
    # A sun shines down its local -Z: turn local +Z onto the direction toward the light.
    obj.rotation_mode = "QUATERNION"
    from mathutils import Vector
    obj.rotation_quaternion = Vector((0.0, 0.0, 1.0)).rotation_difference(Vector(d))


def add_lights():
    # Evenly over the hemisphere toward the camera (a Fibonacci spiral), a
    # third of the light from the test light as Fur's test light adds.
    golden = math.pi * (3.0 - math.sqrt(5.0))
    for i in range(LIGHTS):
        z = 1.0 - (i + 0.5) / LIGHTS
        r = math.sqrt(1.0 - z * z)
        add_sun((r * math.cos(golden * i), r * math.sin(golden * i), z), 2.0 / LIGHTS)
    add_sun(TEST_LIGHT, 1.0)


def main():
    args = sys.argv[sys.argv.index("--") + 1:]
    path, width, height, samples, threads, out = args[0], int(args[1]), int(args[2]), int(args[3]), int(args[4]), args[5]
    bpy.ops.wm.read_factory_settings(use_empty=True)
    scene = bpy.context.scene
    xyz, radius, sizes = read_hair(path)
    curves_from(strands_mesh(xyz, radius, sizes))
    add_lights()

    camera = bpy.data.objects.new("camera", bpy.data.cameras.new("camera"))
    scene.collection.objects.link(camera)
    camera.data.type = "ORTHO"
    camera.data.ortho_scale = max(width, height)
    camera.data.clip_end = 1e5
    camera.location = (width / 2.0, -height / 2.0, 1e4)
    scene.camera = camera

    scene.render.engine = "CYCLES"
    scene.cycles.device = "CPU"
    scene.cycles.samples = samples
    scene.cycles.use_adaptive_sampling = False
    scene.cycles.use_denoising = False
    scene.cycles.max_bounces = 4
    scene.render.threads_mode = "FIXED"
    scene.render.threads = threads
    scene.render.film_transparent = True
    scene.render.resolution_x, scene.render.resolution_y = width, height
    scene.render.resolution_percentage = 100
    scene.render.image_settings.file_format = "PNG"
    scene.render.image_settings.color_mode = "RGBA"
    scene.render.filepath = out
    print(f"cycles: {len(sizes)} strands, {len(xyz)} points, {width}x{height}, {samples} samples a pixel")
    bpy.ops.render.render(write_still=True)


main()
