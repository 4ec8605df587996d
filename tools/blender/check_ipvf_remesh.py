# The headless check of the ipvf Remesh add-on (tools/blender/ipvf_remesh.py), in Blender itself:
#
#   blender -b --factory-startup --python tools/blender/check_ipvf_remesh.py -- \
#     --ipvf=build/ipvf --mesh=../shared/meshes/fandisk.off --mesh=../shared/meshes/aircraft.obj
#
# Prints one line per check, "PASS name: details" or "FAIL name: details" ("SKIP name: why" for
# what background mode cannot do), then "N passed, N failed"; exits 1 if any check failed.
#
# What it checks:
#   install      the file installs and enables through Blender's own "Install add-on from
#                file" (bpy.ops.preferences.addon_install), in a second Blender with a throwaway
#                user folder, so the user's own configuration is not touched;
#   ui           the button in the Remesh panel and the entry in the Object menu are there;
#   per mesh     (each --mesh, read here with this script's own OBJ/OFF reader into an object
#                with a non-identity transform and a material): the add-on's operator with
#                --target_quads against the same ipvf command run here in a subprocess on the
#                same vertices (written by this script, independently of the add-on): the
#                command's flags, every vertex position (exactly the single-precision value of
#                quads.obj's number), every face, closedness (every edge in two faces when the
#                input is closed; the same boundary edges otherwise), and that the object's
#                name, transform and materials are kept; with --hausdorff, the Hausdorff
#                distance to the input of Blender's mesh and of quads.obj (benchmarks/hausdorff);
#                then the time the add-on adds; where ipvf's exit code is 3-5, the same run with
#                Keep Imperfect Quads off is an error report and changes nothing;
#   options      new object, applied modifiers, several materials;
#   cancel       a run ended after its first progress line (the add-on's set_cancel_hook, the
#                background path's stand-in for Esc): CANCELLED, the object unchanged, no new
#                mesh, the ipvf process gone, its temporary folder removed;
#   errors       ipvf's own rejection of a non-manifold mesh (exit code 1), a mesh without faces,
#                a bad executable path and none on PATH: each an error report naming the problem,
#                the object unchanged; an empty path in the preferences runs the ipvf on PATH;
#   undo         bpy.ops.ed.undo after a remesh, where background mode allows it.
# The options, cancel, error and undo checks use a small mesh (--small; default the repository's
# tests/data/meshes/torus.obj).
import argparse
import os
import shutil
import subprocess
import sys
import tempfile
import time

import addon_utils
import bpy
from mathutils import Matrix, Vector
from mathutils.bvhtree import BVHTree

HERE = os.path.dirname(os.path.abspath(__file__))
results = []


def check(name, ok, details):
    results.append(bool(ok))
    print(f"{'PASS' if ok else 'FAIL'} {name}: {details}", flush=True)


def skip(name, why):
    print(f"SKIP {name}: {why}", flush=True)


def parse_args():
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    p = argparse.ArgumentParser(prog="check_ipvf_remesh.py")
    p.add_argument("--ipvf", required=True, help="the ipvf executable")
    p.add_argument("--mesh", action="append", required=True, help="OBJ or OFF triangle mesh")
    p.add_argument("--small", default=os.path.join(HERE, "..", "..", "tests", "data", "meshes",
                                                    "torus.obj"),
                   help="mesh for the option, cancel, error and undo checks (default: the "
                   "repository's tests/data/meshes/torus.obj, 1152 faces)")
    p.add_argument("--timing_runs", type=int, default=1,
                   help="times each mesh's ipvf alone and the operator this many times, "
                   "alternately, and prints the fastest and the median of each")
    p.add_argument("--target_quads", type=int, default=1000)
    p.add_argument("--addon", default=os.path.join(HERE, "ipvf_remesh.py"))
    p.add_argument("--hausdorff", help="benchmarks' hausdorff tool (build/benchmarks/hausdorff): "
                   "also compares the Hausdorff distance to the input of Blender's quad mesh and "
                   "of quads.obj")
    return p.parse_args(argv)


# -- this script's own mesh files (not the add-on's code) ---------------------------------------

def read_mesh(path):
    """(vertices, faces) of an OBJ ('v', 'f' lines) or ASCII OFF file."""
    with open(path, encoding="utf-8", errors="replace") as f:
        text = f.read()
    if path.lower().endswith(".off"):
        tokens = [t for line in text.splitlines() for t in line.split("#")[0].split()]
        assert tokens[0] == "OFF", f"{path}: not an OFF file"
        nv, nf = int(tokens[1]), int(tokens[2])
        pos = 4
        vertices = []
        for _ in range(nv):
            vertices.append(tuple(float(x) for x in tokens[pos:pos + 3]))
            pos += 3
        faces = []
        for _ in range(nf):
            n = int(tokens[pos])
            faces.append([int(x) for x in tokens[pos + 1:pos + 1 + n]])
            pos += 1 + n
        return vertices, faces
    vertices, faces = [], []
    for line in text.splitlines():
        fields = line.split()
        if fields and fields[0] == "v":
            vertices.append(tuple(float(x) for x in fields[1:4]))
        elif fields and fields[0] == "f":
            faces.append([int(c.split("/")[0]) - 1 for c in fields[1:]])
    return vertices, faces


def write_obj(path, vertices, faces):
    with open(path, "w") as f:
        for v in vertices:
            f.write("v %.17g %.17g %.17g\n" % tuple(v))
        for face in faces:
            f.write("f " + " ".join(str(i + 1) for i in face) + "\n")


def mesh_arrays(mesh):
    return ([tuple(v.co) for v in mesh.vertices], [list(p.vertices) for p in mesh.polygons])


def edge_face_counts(faces):
    counts = {}
    for face in faces:
        for a, b in zip(face, face[1:] + face[:1]):
            key = (min(a, b), max(a, b))
            counts[key] = counts.get(key, 0) + 1
    return counts


def single(x):
    """x rounded to single precision, as Blender stores a coordinate."""
    import struct
    return struct.unpack("f", struct.pack("f", x))[0]


# -- scene helpers -------------------------------------------------------------------------------

def make_object(name, vertices, faces, material_count=1):
    mesh = bpy.data.meshes.new(name + "_mesh")
    mesh.from_pydata(vertices, [], faces)
    mesh.update()
    obj = bpy.data.objects.new(name, mesh)
    bpy.context.scene.collection.objects.link(obj)
    obj.matrix_world = (Matrix.Translation((1.5, -2.0, 0.25)) @ Matrix.Rotation(0.4, 4, 'Z')
                        @ Matrix.Diagonal((2.0, 2.0, 2.0, 1.0)))
    for i in range(material_count):
        mesh.materials.append(bpy.data.materials.new(f"{name}_material_{i}"))
    activate(obj)
    # matrix_world is recomputed from location, rotation and scale on the next update, a few
    # ulps from the matrix assigned; take the state after that update.
    bpy.context.view_layer.update()
    return obj


def activate(obj):
    for o in bpy.context.view_layer.objects:
        o.select_set(False)
    obj.select_set(True)
    bpy.context.view_layer.objects.active = obj


def object_state(obj):
    return (obj.name, obj.data.name, len(obj.data.vertices), len(obj.data.polygons),
            [tuple(r) for r in obj.matrix_world], [m.name if m else None for m in obj.data.materials])


def run_operator(**kwargs):
    """bpy.ops.object.ipvf_remesh(**kwargs): (result set, error text or '', seconds)."""
    t0 = time.perf_counter()
    try:
        result = bpy.ops.object.ipvf_remesh(**kwargs)
        error = ""
    except RuntimeError as e:  # bpy.ops raises on an ERROR report
        result, error = {'CANCELLED'}, str(e).strip()
    return result, error, time.perf_counter() - t0


def process_gone(pid):
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return True
    return not os.path.exists(f"/proc/{pid}") or open(f"/proc/{pid}/stat").read().split()[2] == "Z"


# -- the checks ----------------------------------------------------------------------------------

def check_install(args):
    with tempfile.TemporaryDirectory(prefix="ipvf_check_user_") as user:
        env = dict(os.environ, BLENDER_USER_CONFIG=os.path.join(user, "config"),
                   BLENDER_USER_SCRIPTS=os.path.join(user, "scripts"))
        expr = ("import bpy, sys\n"
                f"bpy.ops.preferences.addon_install(filepath={args.addon!r})\n"
                "bpy.ops.preferences.addon_enable(module='ipvf_remesh')\n"
                "ok = hasattr(bpy.types, 'OBJECT_OT_ipvf_remesh') and "
                "'ipvf_remesh' in bpy.context.preferences.addons\n"
                "print('INSTALLED' if ok else 'NOT INSTALLED', flush=True)\n")
        p = subprocess.run([bpy.app.binary_path, "-b", "--factory-startup", "--python-expr", expr],
                           env=env, capture_output=True, text=True, timeout=120)
        installed = os.path.isfile(os.path.join(user, "scripts", "addons", "ipvf_remesh.py"))
        check("install", "INSTALLED" in p.stdout and installed,
              "Install add-on from file copied it to the user's addons folder and enabled it"
              if installed else f"addon_install did not work: {p.stdout[-300:]} {p.stderr[-300:]}")


def check_mesh(args, path, addon):
    work = tempfile.mkdtemp(prefix="ipvf_check_")
    try:
        check_mesh_in(args, path, addon, work)
    finally:
        shutil.rmtree(work, ignore_errors=True)


def check_mesh_in(args, path, addon, work):
    name = os.path.splitext(os.path.basename(path))[0]
    vertices, faces = read_mesh(path)
    input_closed = all(c == 2 for c in edge_face_counts(faces).values())
    obj = make_object(name, vertices, faces)
    before = object_state(obj)
    old_mesh = obj.data
    flags = [f"--target_quads={args.target_quads}"]

    # ipvf alone, as a user runs it in a terminal, on the vertices as Blender holds them.
    ref_input = os.path.join(work, "input.obj")
    write_obj(ref_input, *mesh_arrays(obj.data))
    ref_out = os.path.join(work, "out")
    t0 = time.perf_counter()
    ref = subprocess.run([args.ipvf, f"--mesh={ref_input}", f"--output_dir={ref_out}"] + flags,
                         capture_output=True, text=True)
    ipvf_seconds = time.perf_counter() - t0
    ref_vertices, ref_faces = read_mesh(os.path.join(ref_out, "quads.obj"))

    result, error, addon_seconds = run_operator(target_quads=args.target_quads)
    run = dict(addon.last_run)  # a copy: the timing runs below start new runs
    added = run["command"][3:]
    check(f"{name} command", added == flags and result == {'FINISHED'},
          f"{result}, ipvf exit code {run.get('exit_code')} (alone: {ref.returncode}), "
          f"the add-on ran ipvf --mesh=<temp>/input.obj --output_dir=<temp>/out {' '.join(added)}"
          + (f"; error: {error}" if error else ""))
    if result != {'FINISHED'}:
        return
    got_vertices, got_faces = mesh_arrays(obj.data)
    max_diff = max((abs(a - b) for v, w in zip(got_vertices, ref_vertices) for a, b in zip(v, w)),
                   default=0.0)
    exact = (len(got_vertices) == len(ref_vertices) and
             all(a == single(b) for v, w in zip(got_vertices, ref_vertices) for a, b in zip(v, w)))
    extent = max(max(abs(c) for c in v) for v in ref_vertices)
    check(f"{name} vertices", exact,
          f"{len(got_vertices)} in Blender, {len(ref_vertices)} in quads.obj; each the "
          f"single-precision value of quads.obj's (largest difference {max_diff:.2e}, "
          f"{max_diff / extent:.1e} of the largest coordinate {extent:.3g})")
    quads = sum(1 for f in got_faces if len(f) == 4)
    check(f"{name} faces", got_faces == ref_faces,
          f"{len(got_faces)} in Blender ({quads} quads), {len(ref_faces)} in quads.obj; "
          f"{'every face the same vertices in the same order' if got_faces == ref_faces else 'faces differ'}")
    got_edges = edge_face_counts(got_faces)
    ref_edges = edge_face_counts(ref_faces)
    got_boundary = sum(1 for c in got_edges.values() if c == 1)
    ref_boundary = sum(1 for c in ref_edges.values() if c == 1)
    other = sum(1 for c in got_edges.values() if c > 2)
    closed_ok = other == 0 and got_boundary == ref_boundary and (got_boundary == 0 or not input_closed)
    check(f"{name} closedness", closed_ok,
          f"input {'closed' if input_closed else 'open'}; {got_boundary} boundary edges in Blender, "
          f"{ref_boundary} in quads.obj, {other} edges in more than two faces")
    # The quads' distance to the input surface, in object space: the one ipvf measures.
    tree = BVHTree.FromPolygons([Vector(v) for v in vertices], [tuple(f) for f in faces])
    far = max(tree.find_nearest(Vector(v))[3] for v in got_vertices)
    after = object_state(obj)
    kept = (after[0] == before[0] and after[4] == before[4] and after[5] == before[5]
            and obj.data is not old_mesh and old_mesh.name in bpy.data.meshes)
    check(f"{name} object", kept,
          f"name {after[0]!r}, transform and materials {after[5]} kept, new mesh "
          f"{obj.data.name!r} (the old one kept for undo); quad vertices at most {far:.2e} "
          f"from the input surface (object space)")
    if args.hausdorff:
        blender_quads = os.path.join(work, "blender_quads.obj")
        write_obj(blender_quads, got_vertices, got_faces)
        rows = [subprocess.run([args.hausdorff, f"--a={ref_input}", f"--b={b}"], capture_output=True,
                               text=True).stdout.strip()
                for b in (blender_quads, os.path.join(ref_out, "quads.obj"))]
        check(f"{name} hausdorff", rows[0] == rows[1] and rows[0].startswith("|"),
              f"benchmarks/hausdorff (input to quads, quads to input, Hausdorff, / diagonal): "
              f"Blender's mesh {rows[0]}, quads.obj {rows[1]}")
    seconds = run["seconds"]
    # Two measures of what the add-on adds: the operator against ipvf alone (includes the noise
    # of a shared machine: two ipvf runs differ by more than the add-on's work; --timing_runs
    # repeats both, alternately), and the operator against the ipvf process it ran (writing,
    # starting, polling, reading, making the mesh).
    alone, operator = [ipvf_seconds], [addon_seconds]
    for i in range(1, args.timing_runs):
        t0 = time.perf_counter()
        subprocess.run([args.ipvf, f"--mesh={ref_input}", f"--output_dir={ref_out}_{i}"] + flags,
                       capture_output=True)
        alone.append(time.perf_counter() - t0)
        make_object(f"{name}_timing_{i}", vertices, faces)
        operator.append(run_operator(target_quads=args.target_quads)[2])
    if args.timing_runs > 1:
        alone.sort()
        operator.sort()
        mid = len(alone) // 2
        print(f"TIME {name} ({args.timing_runs} runs each, alternately): ipvf alone fastest "
              f"{alone[0]:.2f} s, median {alone[mid]:.2f} s; the operator fastest {operator[0]:.2f} s, "
              f"median {operator[mid]:.2f} s ({operator[0] - alone[0]:+.2f} s and "
              f"{operator[mid] - alone[mid]:+.2f} s)", flush=True)
    print(f"TIME {name}: ipvf alone {ipvf_seconds:.2f} s, the add-on's operator {addon_seconds:.2f} s "
          f"({addon_seconds - ipvf_seconds:+.2f} s); inside the operator, ipvf's process "
          f"{seconds['ipvf']:.2f} s and the add-on's own work {addon_seconds - seconds['ipvf']:.3f} s "
          f"(writing the input {seconds['write']:.3f} s, reading quads.obj {seconds['read']:.3f} s, "
          f"making the mesh {seconds['import']:.3f} s)", flush=True)
    print(f"REPORT {name}: {run['summary']}", flush=True)
    if run["exit_code"] in addon.EXIT_CODES_WITH_QUADS:
        # The same imperfect result as an error: Keep Imperfect Quads off.
        obj = make_object(f"{name}_strict", vertices, faces)
        before = object_state(obj)
        result, error, _ = run_operator(target_quads=args.target_quads, keep_imperfect=False)
        check(f"{name} imperfect as error", result == {'CANCELLED'}
              and f"exit code {run['exit_code']}" in error and object_state(obj) == before,
              f"Keep Imperfect Quads off: {result}, report {error[:160]!r}..., object unchanged")


def check_options(args, small):
    vertices, faces = small
    # A new object beside the input.
    obj = make_object("options_new", vertices, faces)
    before = object_state(obj)
    result, error, _ = run_operator(target_quads=300, new_object=True)
    new = bpy.context.view_layer.objects.active
    ok = (result == {'FINISHED'} and new is not obj and object_state(obj) == before
          and new.matrix_world == obj.matrix_world and list(new.data.materials) == list(obj.data.materials)
          and set(new.users_collection) == set(obj.users_collection))
    check("new object", ok, f"{result} {error}: {new.name!r} ({len(new.data.polygons)} faces) beside "
          f"{obj.name!r} (unchanged), same transform, materials and collections")

    # Modifiers applied: the input is the evaluated mesh, and the modifiers go.
    obj = make_object("options_modifiers", vertices, faces)
    mod = obj.modifiers.new("subdivide", 'SUBSURF')
    mod.subdivision_type = 'SIMPLE'
    mod.levels = 1
    depsgraph = bpy.context.evaluated_depsgraph_get()
    evaluated = obj.evaluated_get(depsgraph).to_mesh()
    evaluated.calc_loop_triangles()
    expected = len(evaluated.loop_triangles)
    obj.evaluated_get(depsgraph).to_mesh_clear()
    result, error, _ = run_operator(target_quads=300, apply_modifiers=True)
    ran_on = (addon_module().last_run.get("report") or {}).get("mesh", {}).get("faces")
    check("apply modifiers", result == {'FINISHED'} and ran_on == expected and len(obj.modifiers) == 0,
          f"{result} {error}: ipvf got {ran_on} triangles (the subdivided mesh has {expected}, the "
          f"base mesh {len(faces)}); modifiers left: {len(obj.modifiers)}")

    # Not applied: the base mesh, and the modifier stays.
    obj = make_object("options_base", vertices, faces)
    obj.modifiers.new("subdivide", 'SUBSURF').levels = 1
    result, error, _ = run_operator(target_quads=300, apply_modifiers=False)
    ran_on = (addon_module().last_run.get("report") or {}).get("mesh", {}).get("faces")
    check("base mesh", result == {'FINISHED'} and ran_on == len(faces) and len(obj.modifiers) == 1,
          f"{result} {error}: ipvf got {ran_on} triangles (base mesh {len(faces)}); the modifier stays")

    # Two materials: each quad takes the material of the nearest input face.
    obj = make_object("options_materials", vertices, faces, material_count=2)
    cx = sum(v[0] for v in vertices) / len(vertices)
    obj.data.polygons.foreach_set("material_index",
                                  [1 if sum(vertices[i][0] for i in f) / len(f) > cx else 0 for f in faces])
    result, error, _ = run_operator(target_quads=300)
    used = {p.material_index for p in obj.data.polygons}
    check("materials", result == {'FINISHED'} and used == {0, 1} and len(obj.data.materials) == 2,
          f"{result} {error}: 2 material slots kept, the quads use slots {sorted(used)}")


def addon_module():
    return sys.modules["ipvf_remesh"]


def check_cancel(small):
    addon = addon_module()
    obj = make_object("cancel", *small)
    before = object_state(obj)
    meshes = len(bpy.data.meshes)
    seen = []

    def cancel_after_first_line(run):
        seen.append(run.status)
        return True

    addon.set_cancel_hook(cancel_after_first_line)
    try:
        t0 = time.perf_counter()
        result, error, _ = run_operator(target_quads=1000)
        seconds = time.perf_counter() - t0
    finally:
        addon.set_cancel_hook(None)
    run = addon.last_run
    gone = process_gone(run["pid"])
    ok = (result == {'CANCELLED'} and run.get("cancelled") and object_state(obj) == before
          and len(bpy.data.meshes) == meshes and gone and not os.path.exists(run["temp_dir"]))
    check("cancel", ok, f"{result} after {seconds:.2f} s at {seen[:1]}: object unchanged, no new "
          f"mesh, ipvf (pid {run['pid']}, exit {run.get('exit_code')}) "
          f"{'gone' if gone else 'STILL RUNNING'}, temp dir "
          f"{'removed' if not os.path.exists(run['temp_dir']) else 'left'}")


def check_errors(args, small):
    addon = addon_module()
    prefs = bpy.context.preferences.addons["ipvf_remesh"].preferences
    # ipvf's own rejection: three faces on one edge.
    obj = make_object("error_nonmanifold",
                      [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1), (0, -1, 0.5)],
                      [[0, 1, 2], [0, 1, 3], [0, 1, 4]])
    before = object_state(obj)
    result, error, _ = run_operator(target_quads=100)
    check("error: ipvf rejects the mesh", result == {'CANCELLED'} and "non-manifold" in error
          and "exit code 1" in error and object_state(obj) == before
          and not os.path.exists(addon.last_run["temp_dir"]),
          f"{result}, report {error!r}, object unchanged")

    obj = make_object("error_empty", [(0, 0, 0), (1, 0, 0)], [])
    before = object_state(obj)
    result, error, _ = run_operator(target_quads=100)
    check("error: no faces", result == {'CANCELLED'} and "no faces" in error
          and object_state(obj) == before, f"{result}, report {error!r}, object unchanged")

    obj = make_object("error_executable", *small)
    before = object_state(obj)
    prefs.executable = "/nonexistent/ipvf"
    try:
        result, error, _ = run_operator(target_quads=100)
    finally:
        prefs.executable = os.path.abspath(args.ipvf)
    check("error: bad executable", result == {'CANCELLED'} and "not found" in error
          and object_state(obj) == before, f"{result}, report {error!r}, object unchanged")

    # An empty path in the preferences means the ipvf on PATH (when the file is named ipvf).
    path = os.environ.get("PATH", "")
    prefs.executable = ""
    try:
        os.environ["PATH"] = "/nonexistent"
        result, error, _ = run_operator(target_quads=100)
        check("error: none on PATH", result == {'CANCELLED'} and "not found on PATH" in error
              and object_state(obj) == before, f"{result}, report {error!r}, object unchanged")
        if os.path.basename(args.ipvf) == "ipvf":
            os.environ["PATH"] = os.path.dirname(args.ipvf) + os.pathsep + path
            result, error, _ = run_operator(target_quads=100)
            check("ipvf on PATH", result == {'FINISHED'} and addon.last_run["command"][0] == args.ipvf,
                  f"{result} {error}: with an empty path in the preferences the add-on ran "
                  f"{addon.last_run['command'][0]}")
    finally:
        os.environ["PATH"] = path
        prefs.executable = os.path.abspath(args.ipvf)


def check_undo(small):
    obj = make_object("undo", *small)
    before = object_state(obj)
    try:
        bpy.ops.ed.undo_push(message="before ipvf")
    except RuntimeError as e:
        skip("undo", f"background mode has no undo stack ({str(e).strip()}); bl_options has UNDO, "
             "and the replaced mesh stays in bpy.data (checked above)")
        return
    result, error, _ = run_operator(target_quads=300)
    try:
        bpy.ops.ed.undo()
    except RuntimeError as e:
        skip("undo", f"bpy.ops.ed.undo is not available in background mode ({str(e).strip()}); "
             "gui_check_ipvf_remesh.py checks it in a window")
        return
    obj = bpy.data.objects.get("undo")
    check("undo", result == {'FINISHED'} and obj is not None and object_state(obj) == before,
          f"{result}; after ed.undo the object has {len(obj.data.polygons) if obj else '?'} faces "
          f"(before: {before[3]})")


def main():
    args = parse_args()
    args.ipvf = os.path.abspath(args.ipvf)
    bpy.ops.wm.read_factory_settings(use_empty=True)
    check_install(args)
    sys.path.insert(0, os.path.dirname(os.path.abspath(args.addon)))
    addon_utils.enable("ipvf_remesh", default_set=True, handle_error=None)
    addon = addon_module()
    bpy.context.preferences.addons["ipvf_remesh"].preferences.executable = args.ipvf
    # Where the UI shows the operator: functions appended to a panel or menu are in its draw's
    # _draw_funcs.
    panel = addon.draw_remesh_panel in getattr(bpy.types.DATA_PT_remesh.draw, "_draw_funcs", [])
    menu = addon.draw_object_menu in getattr(bpy.types.VIEW3D_MT_object.draw, "_draw_funcs", [])
    check("ui", panel and menu and bpy.ops.object.ipvf_remesh.idname() == "OBJECT_OT_ipvf_remesh",
          f"'Remesh with ipvf' drawn in Properties > Object Data > Remesh ({panel}) and in the 3D "
          f"Viewport's Object menu ({menu}); bpy.ops.object.ipvf_remesh registered")
    for path in args.mesh:
        check_mesh(args, path, addon)
    small = read_mesh(args.small)
    check_options(args, small)
    check_cancel(small)
    check_errors(args, small)
    check_undo(small)
    failed = results.count(False)
    print(f"{results.count(True)} passed, {failed} failed", flush=True)
    sys.exit(1 if failed else 0)


if __name__ == "__main__":  # also when run by blender --python; not when imported
    try:
        main()
    except SystemExit:
        raise
    except Exception:  # noqa: BLE001 -- Blender would print it and exit 0
        import traceback
        traceback.print_exc()
        print("FAIL check script: an exception (above)", flush=True)
        sys.exit(1)
