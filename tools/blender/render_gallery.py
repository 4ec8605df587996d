# The README's Blender picture: ipvf's quads (through the add-on) and QuadriFlow's (Blender's own
# bpy.ops.object.quadriflow_remesh) on the same model, side by side, rendered by Cycles on the CPU:
#
#   blender -b --factory-startup --python tools/blender/render_gallery.py -- \
#     --ipvf=build/ipvf --mesh=../shared/meshes/fandisk.off --output=docs/gallery/blender_fandisk.png
#
# Both start from the same triangle mesh, read exactly (check_ipvf_remesh.read_mesh). ipvf runs
# with --target_quads=N; QuadriFlow with target_faces = the number of quads ipvf made (its own
# count lands near, not on, its target), mesh symmetry off, seed 0, as in
# benchmarks/quadriflow.py. The quad edges are drawn by a Wireframe modifier (the faces kept,
# the wires in a dark second material). Prints one line per model with its face count and
# irregular interior vertices (valence other than 4, counted here the same way for both).
import argparse
import math
import os
import sys

import addon_utils
import bpy
from mathutils import Vector

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
from check_ipvf_remesh import read_mesh  # noqa: E402 -- the script's folder is on the path now


def parse_args():
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    p = argparse.ArgumentParser(prog="render_gallery.py")
    p.add_argument("--ipvf", required=True)
    p.add_argument("--mesh", required=True)
    p.add_argument("--output", required=True, help="PNG to write")
    p.add_argument("--target_quads", type=int, default=1000)
    p.add_argument("--sharp_angle", type=float, default=0.0,
                   help="degrees: ipvf's --align_sharp_edges and QuadriFlow's preserve sharp "
                   "(0: neither)")
    p.add_argument("--samples", type=int, default=24)
    p.add_argument("--width", type=int, default=800)
    p.add_argument("--height", type=int, default=400)
    p.add_argument("--view", default="1,-1.3,0.9", help="direction from the model to the camera")
    return p.parse_args(argv)


def material(name, rgb, roughness=0.5):
    m = bpy.data.materials.new(name)
    m.use_nodes = True
    bsdf = m.node_tree.nodes["Principled BSDF"]
    bsdf.inputs["Base Color"].default_value = (*rgb, 1.0)
    bsdf.inputs["Roughness"].default_value = roughness
    return m


def irregular_interior_vertices(mesh):
    valence = [0] * len(mesh.vertices)
    faces_per_edge = {}
    for p in mesh.polygons:
        for key in p.edge_keys:
            faces_per_edge[key] = faces_per_edge.get(key, 0) + 1
    boundary = set()
    for (a, b), n in faces_per_edge.items():
        valence[a] += 1
        valence[b] += 1
        if n == 1:
            boundary.update((a, b))
    return sum(1 for v in range(len(valence)) if v not in boundary and valence[v] != 4)


def make_model(name, vertices, faces, surface):
    mesh = bpy.data.meshes.new(name)
    mesh.from_pydata(vertices, [], faces)
    mesh.materials.append(surface)
    obj = bpy.data.objects.new(name, mesh)
    bpy.context.scene.collection.objects.link(obj)
    for o in bpy.context.view_layer.objects:
        o.select_set(False)
    obj.select_set(True)
    bpy.context.view_layer.objects.active = obj
    return obj


def add_wires(obj, wire, thickness):
    obj.data.materials.append(wire)
    mod = obj.modifiers.new("quad edges", 'WIREFRAME')
    mod.use_replace = False
    mod.thickness = thickness
    mod.use_even_offset = True
    mod.material_offset = 1


def main():
    args = parse_args()
    bpy.ops.wm.read_factory_settings(use_empty=True)
    addon_utils.enable("ipvf_remesh", default_set=True, handle_error=None)
    bpy.context.preferences.addons["ipvf_remesh"].preferences.executable = os.path.abspath(args.ipvf)
    vertices, faces = read_mesh(args.mesh)
    surface = material("surface", (0.80, 0.80, 0.78))
    wire = material("wire", (0.02, 0.02, 0.025), roughness=0.8)

    ipvf_obj = make_model("ipvf", vertices, faces, surface)
    bpy.ops.object.ipvf_remesh(target_quads=args.target_quads,
                               sharp_angle=math.radians(args.sharp_angle))
    quads = sum(1 for p in ipvf_obj.data.polygons if p.loop_total == 4)
    qf_obj = make_model("quadriflow", vertices, faces, surface)
    bpy.ops.object.quadriflow_remesh(mode='FACES', target_faces=quads, seed=0,
                                     use_mesh_symmetry=False,
                                     use_preserve_sharp=args.sharp_angle > 0,
                                     use_preserve_boundary=False, smooth_normals=False)
    labels = {}
    for obj, title in ((ipvf_obj, "ipvf"), (qf_obj, "QuadriFlow")):
        n = len(obj.data.polygons)
        q = sum(1 for p in obj.data.polygons if p.loop_total == 4)
        irregular = irregular_interior_vertices(obj.data)
        print(f"{title}: {n} faces ({q} quads), {irregular} irregular interior vertices", flush=True)
        labels[obj.name] = f"{title}: {q} quads, {irregular} irregular"
        obj.data.polygons.foreach_set("use_smooth", [False] * n)

    # Side by side along the camera's right, each centred on its bounding box.
    view = Vector(tuple(float(x) for x in args.view.split(","))).normalized()
    right = Vector((0.0, 0.0, 1.0)).cross(view).normalized()
    lo = Vector([min(v[i] for v in vertices) for i in range(3)])
    hi = Vector([max(v[i] for v in vertices) for i in range(3)])
    centre, size = (lo + hi) / 2, (hi - lo).length
    for obj, side in ((ipvf_obj, -0.5), (qf_obj, 0.5)):
        obj.location = -centre + right * side * size * 0.95
        add_wires(obj, wire, thickness=size * 0.0016)

    scene = bpy.context.scene
    cam = bpy.data.objects.new("camera", bpy.data.cameras.new("camera"))
    scene.collection.objects.link(cam)
    cam.data.type = 'ORTHO'
    cam.data.ortho_scale = size * 1.78
    cam.location = view * size * 3
    cam.rotation_euler = (-view).to_track_quat('-Z', 'Y').to_euler()
    scene.camera = cam
    up = cam.rotation_euler.to_matrix() @ Vector((0.0, 1.0, 0.0))
    ink = material("ink", (0.0, 0.0, 0.0))
    for obj in (ipvf_obj, qf_obj):
        text = bpy.data.objects.new(obj.name + "_label", bpy.data.curves.new(obj.name, 'FONT'))
        text.data.body = labels[obj.name]
        text.data.align_x = 'CENTER'
        text.data.size = size * 0.036
        text.data.materials.append(ink)
        text.rotation_euler = cam.rotation_euler
        text.location = obj.location + centre - up * size * 0.40 + view * size
        scene.collection.objects.link(text)
    sun = bpy.data.objects.new("sun", bpy.data.lights.new("sun", 'SUN'))
    scene.collection.objects.link(sun)
    sun.data.energy = 3.0
    sun.rotation_euler = (-(view + Vector((-0.6, 0.3, 0.8)))).to_track_quat('-Z', 'Y').to_euler()
    scene.world = bpy.data.worlds.new("world")
    scene.world.use_nodes = True
    scene.world.node_tree.nodes["Background"].inputs["Color"].default_value = (1, 1, 1, 1)
    scene.world.node_tree.nodes["Background"].inputs["Strength"].default_value = 0.9

    scene.render.engine = 'CYCLES'
    scene.cycles.device = 'CPU'
    scene.cycles.samples = args.samples
    scene.cycles.use_denoising = False  # Debian's Blender has no OpenImageDenoise
    scene.render.resolution_x, scene.render.resolution_y = args.width, args.height
    scene.render.resolution_percentage = 100
    scene.render.film_transparent = False
    scene.view_settings.view_transform = 'Standard'
    scene.render.image_settings.file_format = 'PNG'
    scene.render.image_settings.color_mode = 'RGB'
    scene.render.image_settings.compression = 100
    scene.render.filepath = os.path.abspath(args.output)
    bpy.ops.render.render(write_still=True)
    print(f"render: {args.output} ({args.width}x{args.height}, Cycles CPU, {args.samples} samples); "
          f"left ipvf, right QuadriFlow", flush=True)


main()
