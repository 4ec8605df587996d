# The add-on's interactive path, in a real Blender window on a virtual X display (Xvfb), which
# the headless check (check_ipvf_remesh.py, blender -b) cannot reach: the dialog, the modal run
# with its status-bar progress, Esc, and undo; it also takes the screenshots for the README.
#
#   xvfb-run -s "-screen 0 1280x720x24" blender --factory-startup --enable-event-simulate \
#     --python tools/blender/gui_check_ipvf_remesh.py -- --ipvf=build/ipvf \
#     --mesh=../shared/meshes/fandisk.off [--screenshots=DIR]
#
# (apt-get install xvfb.) --enable-event-simulate makes Blender ignore the (virtual) keyboard
# and mouse and take events from Window.event_simulate instead: that is how this script presses
# Return in the dialog and Esc during a run. Steps, one per timer tick:
#   1. the mesh, read exactly (check_ipvf_remesh.read_mesh), is the active object; the Properties editor shows its Object Data
#      tab with the Remesh panel open (screenshot blender_panel.png);
#   2. the operator is invoked as a button does: its dialog opens (screenshot blender_dialog.png);
#      Return confirms it, and the modal run starts;
#   3. while ipvf runs, the status bar shows its stage lines (screenshot blender_running.png,
#      taken at the first solver stage line); the run ends by itself: FINISHED, the object's
#      mesh is the quad mesh (screenshot blender_result.png);
#   4. Ctrl+Z (ed.undo) gives the triangle mesh back;
#   5. a second modal run gets Esc after its first progress line: nothing changed, ipvf gone.
# Prints "PASS/FAIL name: details" per check and "N passed, N failed"; exit code 1 on a failure.
import argparse
import os
import sys
import time

import addon_utils
import bpy

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
from check_ipvf_remesh import activate, make_object, object_state, process_gone, read_mesh  # noqa: E402

results = []


def check(name, ok, details):
    results.append(bool(ok))
    print(f"{'PASS' if ok else 'FAIL'} {name}: {details}", flush=True)


def parse_args():
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    p = argparse.ArgumentParser(prog="gui_check_ipvf_remesh.py")
    p.add_argument("--ipvf", required=True)
    p.add_argument("--mesh", required=True)
    p.add_argument("--target_quads", type=int, default=1000)
    p.add_argument("--screenshots", help="folder for the screenshots (blender_*.png)")
    return p.parse_args(argv)


def area(kind):
    window = bpy.context.window_manager.windows[0]
    for a in window.screen.areas:
        if a.type == kind:
            return window, a, next(r for r in a.regions if r.type == 'WINDOW')
    raise RuntimeError(f"no {kind} area")


def screenshot(args, name, kind=None, width=None, bottom_rows=None):
    """Saves a screenshot of the window (or of the first area of `kind`) as DIR/name: scaled to
    `width` pixels wide, or cut to its lowest `bottom_rows` rows and left `width` columns (the
    status bar, a global area that screenshot_area cannot take). Blender's own image calls."""
    if not args.screenshots:
        return
    path = os.path.join(args.screenshots, name)
    window, a, region = area(kind or 'VIEW_3D')
    with bpy.context.temp_override(window=window, area=a, region=region):
        if kind:
            bpy.ops.screen.screenshot_area(filepath=path)
        else:
            bpy.ops.screen.screenshot(filepath=path)
    if not width:
        return
    image = bpy.data.images.load(path)
    w, h = image.size
    if bottom_rows:  # pixels run row by row from the bottom left, 4 floats each
        pixels = image.pixels[:]
        strip = [c for row in range(bottom_rows) for c in pixels[4 * w * row:4 * (w * row + width)]]
        out = bpy.data.images.new(name, width, bottom_rows)
        out.pixels[:] = strip
        bpy.data.images.remove(image)
        image = out
    else:
        image.scale(width, round(h * width / w))
    image.filepath_raw = path
    image.file_format = 'PNG'
    image.save()
    bpy.data.images.remove(image)


def steps(args):
    """The check as a generator: each yield is a pause in seconds, for the event loop to run."""
    addon = sys.modules["ipvf_remesh"]
    window, view3d, view3d_region = area('VIEW_3D')
    for obj in list(bpy.data.objects):
        bpy.data.objects.remove(obj)
    bpy.context.view_layer.update()
    obj = make_object("model", *read_mesh(args.mesh))
    obj.matrix_world.identity()
    obj.data.remesh_mode = 'QUAD'  # the Remesh panel's QuadriFlow tab, where the button sits
    window.event_simulate('ESC', 'PRESS')  # closes the splash screen
    window.event_simulate('ESC', 'RELEASE')
    # For the screenshot only: the Remesh panel is closed by default and sits below eight other
    # Object Data panels; here it is registered open and those eight are unregistered.
    for name in ("DATA_PT_vertex_groups", "DATA_PT_shape_keys", "DATA_PT_uv_texture",
                 "DATA_PT_vertex_colors", "DATA_PT_face_maps", "DATA_PT_mesh_attributes",
                 "DATA_PT_normals", "DATA_PT_texture_space"):
        if hasattr(bpy.types, name):
            bpy.utils.unregister_class(getattr(bpy.types, name))
    panel = bpy.types.DATA_PT_remesh
    bpy.utils.unregister_class(panel)
    panel.bl_options = set()
    bpy.utils.register_class(panel)
    _, props, _ = area('PROPERTIES')
    props.spaces.active.context = 'DATA'
    view3d.spaces.active.overlay.show_wireframes = True
    with bpy.context.temp_override(window=window, area=view3d, region=view3d_region):
        bpy.ops.view3d.view_selected()
        bpy.ops.ed.undo_push(message="the model")  # the state Ctrl+Z returns to
    yield 1.0
    screenshot(args, "blender_panel.png", kind='PROPERTIES')

    # 2. As a button does: INVOKE_DEFAULT opens the dialog where the mouse is.
    before = object_state(obj)
    x, y = view3d_region.x + view3d_region.width // 2, view3d_region.y + view3d_region.height // 2
    window.event_simulate('MOUSEMOVE', 'NOTHING', x=x, y=y)
    with bpy.context.temp_override(window=window, area=view3d, region=view3d_region):
        bpy.ops.object.ipvf_remesh('INVOKE_DEFAULT', target_quads=args.target_quads)
    yield 0.5
    screenshot(args, "blender_dialog.png", width=800)
    window.event_simulate('RET', 'PRESS')
    window.event_simulate('RET', 'RELEASE')
    yield 0.5
    running = "pid" in addon.last_run and not process_gone(addon.last_run["pid"])
    start = time.perf_counter()
    while "stage" not in addon.last_run.get("status", "") and time.perf_counter() - start < 20:
        yield 0.1
    status = addon.last_run.get("status")
    screenshot(args, "blender_running.png", width=900, bottom_rows=24)
    start = time.perf_counter()
    while addon.last_run.get("exit_code") is None and time.perf_counter() - start < 300:
        yield 0.2
    yield 0.3
    screenshot(args, "blender_result.png", width=800)
    obj = bpy.data.objects["model"]
    quads = sum(1 for p in obj.data.polygons if p.loop_total == 4)
    check("dialog and modal run", running and addon.last_run.get("summary") and quads > 0
          and object_state(obj)[4] == before[4],
          f"Return in the dialog started ipvf (pid {addon.last_run.get('pid')}) and Blender "
          f"went on; the status bar showed {status!r}; it finished: "
          f"{addon.last_run.get('summary')}")

    # 4. Undo.
    with bpy.context.temp_override(window=window, area=view3d, region=view3d_region):
        bpy.ops.ed.undo()
    yield 0.5
    obj = bpy.data.objects["model"]
    check("undo", object_state(obj)[2:4] == before[2:4],
          f"after Ctrl+Z (ed.undo) the object has {len(obj.data.vertices)} vertices and "
          f"{len(obj.data.polygons)} faces again (before: {before[2]} and {before[3]})")

    # 5. Esc during a modal run (no dialog this time).
    activate(obj)
    before = object_state(obj)
    meshes = len(bpy.data.meshes)
    with bpy.context.temp_override(window=window, area=view3d, region=view3d_region):
        bpy.ops.object.ipvf_remesh('INVOKE_DEFAULT', target_quads=args.target_quads,
                                   show_dialog=False)
    start = time.perf_counter()
    while not addon.last_run.get("status") and time.perf_counter() - start < 5:
        yield 0.1
    pid = addon.last_run["pid"]
    window.event_simulate('ESC', 'PRESS')
    window.event_simulate('ESC', 'RELEASE')
    yield 0.5
    obj = bpy.data.objects["model"]
    check("esc", addon.last_run.get("cancelled") and process_gone(pid)
          and object_state(obj) == before and len(bpy.data.meshes) == meshes
          and not os.path.exists(addon.last_run["temp_dir"]),
          f"Esc during the run: ipvf (pid {pid}) ended (exit {addon.last_run.get('exit_code')}), "
          f"object unchanged, no new mesh, temp dir removed")


def main():
    args = parse_args()
    addon_utils.enable("ipvf_remesh", default_set=True, handle_error=None)
    bpy.context.preferences.addons["ipvf_remesh"].preferences.executable = os.path.abspath(args.ipvf)
    if args.screenshots:
        os.makedirs(args.screenshots, exist_ok=True)
    sequence = steps(args)

    def tick():
        try:
            return next(sequence)
        except StopIteration:
            pass
        except Exception:  # noqa: BLE001 -- report it as a failure, then quit
            import traceback
            traceback.print_exc()
            results.append(False)
        failed = results.count(False)
        print(f"{results.count(True)} passed, {failed} failed", flush=True)
        sys.modules["ipvf_remesh"]._end_active_runs()  # os._exit skips atexit
        os._exit(1 if failed else 0)

    bpy.app.timers.register(tick, first_interval=1.0)


main()
