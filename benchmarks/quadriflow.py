# QuadriFlow (Huang et al. 2018) as shipped inside Blender (Debian 12: blender 3.4.1), run on one
# triangle mesh for the side-by-side quad benchmark (benchmarks/quads_vs_peers.sh):
#   blender -b --factory-startup --python benchmarks/quadriflow.py -- \
#     --input=IN.obj --output=OUT.obj --target_faces=N [--seed=0] [--preserve_sharp] \
#     [--preserve_boundary]
# Imports IN.obj (Blender reads no OFF; quads_vs_peers.sh converts), runs
# bpy.ops.object.quadriflow_remesh(mode='FACES', target_faces=N), exports the result as OUT.obj
# (v and f lines only: no normals, UVs or materials) and prints one line
#   quadriflow: SECONDS s, F faces (target N, seed S) -> OUT.obj
# with the seconds of the remesh operator alone (not Blender's start, the import or the export).
# Exit code 1, with a line saying why, when anything fails (Blender itself exits 0 after an
# uncaught exception in a --python script, so every error is caught here).
#
# What was checked with Blender 3.4.1 (the operator is in editors/object/object_remesh.cc):
# - Called from Python the operator runs exec, not invoke, and exec without invoke runs the
#   QuadriFlow job inline (blocking); only the GUI's invoke starts a background wmJob. Checked
#   here too: when the call returns the object's mesh is already the quad mesh, and on fandisk
#   (target 3000) the operator's 2.5 s plus Blender's ~1.5 s start, import and export made the
#   process's 4.1 s wall time. QuadriFlow ran on one core (user time below wall time).
# - Failures do not raise: the operator returns FINISHED and only prints a report ("QuadriFlow:
#   The mesh needs to be manifold ...", "QuadriFlow: Remeshing failed"), leaving the mesh as it
#   was. A result without a single quad is therefore taken as a failure.
# - use_mesh_symmetry defaults to True (bisect and mirror by the mesh's X/Y/Z symmetry flags, and
#   halve target_faces per axis); it is switched off here. use_preserve_sharp and
#   use_preserve_boundary default to False, as here; the flags above turn them on.
# - The OBJ importer and exporter convert axes by default (file -Z forward / Y up to Blender's
#   Z up): the import keeps the file's positions and puts a 90-degree turn about X into the
#   object's matrix, the export applies the inverse. Both are called here with forward Y / up Z,
#   the identity, and the script checks the identity matrix, so OUT.obj overlays IN.obj
#   (quad_quality's Hausdorff column; an identity import with the default export gave the torus
#   turned, 0.38 of the diagonal off). Blender keeps positions in single precision and writes 6
#   decimals.
import argparse
import os
import sys
import time

import bpy


def parse(argv):
    p = argparse.ArgumentParser(prog="quadriflow.py")
    p.add_argument("--input", required=True, help="triangle mesh (OBJ)")
    p.add_argument("--output", required=True, help="quad mesh to write (OBJ)")
    p.add_argument("--target_faces", type=int, required=True)
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--preserve_sharp", action="store_true")
    p.add_argument("--preserve_boundary", action="store_true")
    return p.parse_args(argv[argv.index("--") + 1:] if "--" in argv else [])


def main():
    args = parse(sys.argv)
    if args.target_faces < 1:
        raise RuntimeError("--target_faces must be at least 1")
    if not os.path.isfile(args.input):
        raise RuntimeError(f"{args.input}: no such file")
    bpy.ops.wm.read_factory_settings(use_empty=True)  # no default cube, camera, light
    bpy.ops.wm.obj_import(filepath=args.input, forward_axis="Y", up_axis="Z")
    meshes = [o for o in bpy.context.scene.objects if o.type == "MESH"]
    if len(meshes) != 1:
        raise RuntimeError(f"{args.input}: expected one mesh object, the import gave {len(meshes)}")
    ob = meshes[0]
    if len(ob.data.polygons) == 0:
        raise RuntimeError(f"{args.input}: no faces")
    if any(abs(ob.matrix_world[i][j] - (i == j)) > 1e-12 for i in range(4) for j in range(4)):
        raise RuntimeError(f"{args.input}: the import did not give an identity object transform")
    bpy.context.view_layer.objects.active = ob
    ob.select_set(True)
    input_polygons = len(ob.data.polygons)

    start = time.perf_counter()
    result = bpy.ops.object.quadriflow_remesh(
        mode="FACES", target_faces=args.target_faces, seed=args.seed,
        use_mesh_symmetry=False, use_preserve_sharp=args.preserve_sharp,
        use_preserve_boundary=args.preserve_boundary, preserve_paint_mask=False,
        smooth_normals=False)
    seconds = time.perf_counter() - start

    polygons = ob.data.polygons
    quads = sum(1 for f in polygons if f.loop_total == 4)
    if result != {"FINISHED"} or quads == 0:
        raise RuntimeError(f"{args.input}: QuadriFlow failed ({result}, {len(polygons)} faces, "
                           f"{quads} quads; the input had {input_polygons} faces)")
    bpy.ops.wm.obj_export(
        filepath=args.output, check_existing=False, forward_axis="Y", up_axis="Z",
        export_selected_objects=True, apply_modifiers=False, export_uv=False,
        export_normals=False, export_colors=False, export_materials=False,
        export_triangulated_mesh=False, export_object_groups=False,
        export_material_groups=False, export_vertex_groups=False, export_smooth_groups=False)
    print(f"quadriflow: {seconds:.3f} s, {len(polygons)} faces (target {args.target_faces}, "
          f"seed {args.seed}) -> {args.output}", flush=True)


try:
    main()
except SystemExit:
    raise
except Exception as e:  # noqa: BLE001 -- Blender would swallow it and exit 0
    print(f"quadriflow: {e}", file=sys.stderr, flush=True)
    sys.exit(1)
