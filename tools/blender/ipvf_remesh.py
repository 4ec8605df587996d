# ipvf Remesh: a Blender add-on that quad-remeshes the active mesh object with the ipvf executable.
#
# Install: Edit > Preferences > Add-ons > Install..., pick this file, tick "Mesh: ipvf Remesh".
# The ipvf executable's path is in the add-on's preferences (empty: the `ipvf` found on PATH).
# The operator is bpy.ops.object.ipvf_remesh ("Remesh with ipvf"): a button under QuadriFlow's in
# Properties > Object Data > Remesh, and an entry at the end of the 3D Viewport's Object menu.
#
# What one run does (IpvfRun below):
#   1. writes the object's mesh (the base mesh, or with its modifiers applied) to a temporary OBJ
#      in object space: every vertex exactly as Blender holds it (single precision, written with
#      Python's repr of the float, which reads back to the same number), the faces triangulated
#      by Blender's own loop triangles; no axis conversion, no scale;
#   2. runs `ipvf --mesh=input.obj --output_dir=out --target_quads=N ...` and reads its progress
#      lines ("ipvf: [12.3s] stage 4 ...") as they come;
#   3. reads out/quads.obj (v and f lines) into a new mesh datablock, vertex for vertex and face
#      for face, and either gives it to the object (transform, name and materials stay) or to a
#      new object beside it; out/report.json gives the operator's report (quads, irregular
#      vertices, time).
# The temporary folder is removed after every run, whatever its outcome.
#
# Two ways the operator runs, with the same run, parsing and import code:
#   - invoke (a button, a menu entry, F3, or a script passing 'INVOKE_DEFAULT'): a dialog with
#     the options, then a modal run: ipvf works in a child process, a window-manager timer polls
#     it, the status bar shows its latest stage line, Esc or right-click ends the process and
#     leaves everything as it was;
#   - execute (a script's plain call, e.g. bpy.ops.object.ipvf_remesh(target_quads=3000), redo
#     from the Adjust Last Operation panel, and everything in `blender -b`, which has no event
#     loop for modal operators): the same steps run synchronously, waiting on the process while
#     still reading its lines; set_cancel_hook() below can end such a run (the headless check
#     uses it to test cancelling), as can Ctrl-C in Blender's terminal.
#
# Exit codes are ipvf's (README.md, "exit codes"; src/pipeline/run_pipeline.h): 1 and 2 leave
# nothing usable and become an error report; 3 (not converged), 4 (quad-stage time cap) and
# 5 (quad defects) still write quads.obj, which is kept with a warning report unless "Keep
# Imperfect Quads" is off (then they are errors too). Every error leaves the object unchanged.
#
# Undo: bl_options has UNDO, so the finished operator is one undo step; the replaced mesh
# datablock is left as it was (it has no users after the replacement, so Blender drops it when
# the file is saved and reloaded, or on Purge).

import array
import atexit
import json
import math
import os
import queue
import re
import shutil
import subprocess
import tempfile
import threading
import time

import bpy
from bpy.props import BoolProperty, EnumProperty, FloatProperty, IntProperty, StringProperty
from mathutils.bvhtree import BVHTree

bl_info = {
    "name": "ipvf Remesh",
    "author": "ipvf",
    "version": (0, 1, 0),
    "blender": (3, 4, 0),
    "location": "Properties > Object Data > Remesh; 3D Viewport > Object menu",
    "description": "Quad remeshing with ipvf (Integrable PolyVector Fields), beside QuadriFlow",
    "category": "Mesh",
}

# ipvf's exit codes and the words ipvf_batch uses for them (README.md's table).
EXIT_NAMES = {
    0: "ok",
    1: "bad input",
    2: "solver fault",
    3: "not converged",
    4: "time limit",
    5: "quad defects",
}
# The codes after which quads.obj exists and may be kept (README.md: "what is written").
EXIT_CODES_WITH_QUADS = (3, 4, 5)

# A progress line: "ipvf: [12.3s] MESSAGE" (tools/ipvf.cc prefixes "ipvf: ", the pipeline adds
# the elapsed seconds). Other lines (the summary after "done", warnings, errors) have no "[".
_PROGRESS_LINE = re.compile(r"^ipvf: \[(\d+(?:\.\d*)?)s\] (.*)$")
_STAGE = re.compile(r"^(?:proxy )?stage\s+(\d+)\b")
_ROUNDING = re.compile(r"^quads: rounding (\d+)\b")


def parse_progress_line(line):
    """(seconds, message) of an ipvf progress line, or None for any other line."""
    m = _PROGRESS_LINE.match(line.rstrip("\n"))
    if not m:
        return None
    return float(m.group(1)), m.group(2)


def progress_fraction(message, previous):
    """A rough fraction done, 0..1, after this progress message (never less than previous).

    ipvf does not know its stage count in advance (the stopping test ends the solve), so the
    solve's stages approach 0.8 geometrically (about 10 to 20 stages are usual); the quad
    stage's roundings and relaxation fill the rest.
    """
    fraction = previous
    stage = _STAGE.match(message)
    rounding = _ROUNDING.match(message)
    if message.startswith("read "):
        fraction = 0.02
    elif "initial field" in message:
        fraction = 0.06
    elif message.startswith("field designed") or message.startswith("no proxy"):
        fraction = 0.08
    elif message.startswith("proxy") and not stage:
        fraction = 0.10
    elif stage:
        fraction = 0.10 + 0.70 * (1.0 - math.exp(-(int(stage.group(1)) + 1) / 8.0))
    elif rounding:
        fraction = 0.80 + 0.025 * int(rounding.group(1))
    elif "relaxation" in message:
        fraction = 0.97
    return max(previous, min(fraction, 0.99))


def without_prefix(line):
    """An ipvf output line without its "ipvf: " prefix."""
    line = line.rstrip("\n")
    return line[len("ipvf: "):] if line.startswith("ipvf: ") else line


def read_quads_obj(path):
    """(vertices, faces) of the OBJ ipvf writes: 'v x y z' and 'f a b c d' (1-based) lines.

    Accepts the general forms too ('f a/t/n ...', negative indices); everything else is ignored.
    """
    vertices, faces = [], []
    with open(path, encoding="utf-8") as f:
        for line in f:
            fields = line.split()
            if not fields:
                continue
            if fields[0] == "v":
                vertices.append((float(fields[1]), float(fields[2]), float(fields[3])))
            elif fields[0] == "f":
                face = []
                for corner in fields[1:]:
                    i = int(corner.split("/")[0])
                    face.append(i - 1 if i > 0 else len(vertices) + i)
                faces.append(face)
    return vertices, faces


def write_triangles_obj(mesh, path):
    """Writes `mesh` (object space) as a triangle OBJ; returns (vertices, triangles) written.

    Vertices in Blender's order, each coordinate as repr() of the single-precision value (the
    shortest text that reads back to exactly that number); triangles from Blender's own
    triangulation of each polygon (mesh.loop_triangles), in polygon order.
    """
    mesh.calc_loop_triangles()
    coords = array.array("f", [0.0]) * (3 * len(mesh.vertices))
    mesh.vertices.foreach_get("co", coords)
    tris = array.array("i", [0]) * (3 * len(mesh.loop_triangles))
    mesh.loop_triangles.foreach_get("vertices", tris)
    c, t = coords.tolist(), tris.tolist()
    with open(path, "w", encoding="utf-8") as f:
        f.write("# written by the ipvf Remesh add-on: object space, triangulated\n")
        f.writelines(f"v {c[i]!r} {c[i + 1]!r} {c[i + 2]!r}\n" for i in range(0, len(c), 3))
        f.writelines(f"f {t[i] + 1} {t[i + 1] + 1} {t[i + 2] + 1}\n" for i in range(0, len(t), 3))
    return len(mesh.vertices), len(mesh.loop_triangles)


def ipvf_flags(options):
    """The ipvf flags for the operator's options (besides --mesh and --output_dir).

    Only what differs from ipvf's own defaults is passed, so the command reads like one a user
    types (and the run is the same as that command's: ipvf is deterministic).
    """
    flags = []
    if options.quad_size > 0.0:
        flags.append(f"--quad_size={options.quad_size:g}")
    else:
        flags.append(f"--target_quads={options.target_quads}")
    if options.sharp_angle > 0.0:
        flags.append(f"--align_sharp_edges={math.degrees(options.sharp_angle):.6g}")
    if options.align_boundary:
        flags.append("--align_boundary")
    if options.stopping == 'LOOSE':
        flags.append("--stop_poisson_error=0.005")
    elif options.stopping == 'STRICT':
        flags.append("--stop_curl=0.001")
    if options.num_threads > 0:
        flags.append(f"--num_threads={options.num_threads}")
    return flags


# set_cancel_hook(fn): fn(run) is called after each batch of progress lines of a synchronous
# run (execute: scripts, redo, `blender -b`), which has no Esc; a true result ends the ipvf
# process as Esc does in a modal run. None removes it. The headless check uses it.
_cancel_hook = None
# The last run's facts, for scripts and the checks (the operator's report says the same in
# words): command, pid, temp dir, the latest progress line ("status", during the run too), and
# once it ended: exit code, timings, report.json, the output lines.
last_run = {}


def set_cancel_hook(fn):
    global _cancel_hook
    _cancel_hook = fn


def find_executable(context):
    """The ipvf executable: the preferences' path, else `ipvf` on PATH; None if neither."""
    addon = context.preferences.addons.get(__name__)
    path = addon.preferences.executable.strip() if addon else ""
    if path:
        path = bpy.path.abspath(path)
        return path if os.path.isfile(path) and os.access(path, os.X_OK) else None
    return shutil.which("ipvf")


# The runs whose ipvf process may still be going: if Blender quits during one (its Python ends
# without the operator's cancel), the process is ended and its temporary folder removed.
_active_runs = set()


@atexit.register
def _end_active_runs():
    for run in list(_active_runs):
        run.cancel()


class IpvfError(Exception):
    """A failure the operator reports as an error, with nothing changed."""


class IpvfRun:
    """One ipvf process on one mesh: the temporary folder, the process, its lines, the result.

    The process's stdout (progress, summary) and stderr (warnings, errors) are read by two
    threads into one queue, so neither pipe can fill up and block ipvf, and the caller (a
    timer or a waiting loop) drains them without blocking.
    """

    def __init__(self, executable, flags, mesh, object_name):
        self.object_name = object_name
        self.temp_dir = tempfile.mkdtemp(prefix="ipvf_remesh_")
        self.input_path = os.path.join(self.temp_dir, "input.obj")
        self.output_dir = os.path.join(self.temp_dir, "out")
        self.command = [executable, f"--mesh={self.input_path}",
                        f"--output_dir={self.output_dir}"] + flags
        self.lines = []          # (stream, text) in arrival order
        self.stderr_lines = []
        self.fraction = 0.0
        self.status = "starting"
        self.process = None
        self.start_time = time.perf_counter()
        self.seconds = {}
        self._queue = queue.Queue()
        self._open_streams = 0
        try:
            t0 = time.perf_counter()
            self.input_vertices, self.input_triangles = write_triangles_obj(mesh, self.input_path)
            self.seconds["write"] = time.perf_counter() - t0
        except BaseException:
            self.cleanup()
            raise

    def start(self):
        try:
            self.process = subprocess.Popen(
                self.command, stdin=subprocess.DEVNULL, stdout=subprocess.PIPE,
                stderr=subprocess.PIPE, text=True, encoding="utf-8", errors="replace",
                bufsize=1)
        except OSError as e:
            self.cleanup()
            raise IpvfError(f"cannot run {self.command[0]}: {e.strerror or e}") from e
        self.ipvf_start = time.perf_counter()
        _active_runs.add(self)
        for name, stream in (("stdout", self.process.stdout), ("stderr", self.process.stderr)):
            self._open_streams += 1
            threading.Thread(target=self._read, args=(name, stream), daemon=True).start()

    def _read(self, name, stream):
        for line in iter(stream.readline, ""):
            self._queue.put((name, line.rstrip("\n")))
        stream.close()
        self._queue.put((name, None))  # end of this stream

    def pump(self, timeout=0.0):
        """Takes the lines that have arrived (waiting up to `timeout` s for the first);
        returns the new progress messages."""
        messages = []
        wait = timeout
        while True:
            try:
                name, text = self._queue.get(timeout=wait) if wait > 0 else self._queue.get_nowait()
            except queue.Empty:
                break
            wait = 0.0
            if text is None:
                self._open_streams -= 1
                continue
            self.lines.append((name, text))
            if name == "stderr":
                self.stderr_lines.append(text)
            parsed = parse_progress_line(text)
            if parsed:
                seconds, message = parsed
                self.fraction = progress_fraction(message, self.fraction)
                self.status = f"[{seconds:.1f}s] " + " ".join(self.describe(message).split())
                messages.append(message)
        return messages

    def done(self):
        """True once ipvf has exited and both pipes are read to the end."""
        return self._open_streams == 0 and self.process.poll() is not None

    def cancel(self):
        """Ends the ipvf process (SIGTERM, then SIGKILL after 5 s) and removes the temp dir."""
        if self.process and self.process.poll() is None:
            self.process.terminate()
            try:
                self.process.wait(timeout=5)
            except subprocess.TimeoutExpired:
                self.process.kill()
                self.process.wait()
        self.cleanup()

    def cleanup(self):
        _active_runs.discard(self)
        shutil.rmtree(self.temp_dir, ignore_errors=True)

    def describe(self, line):
        """An ipvf output line for the user: no "ipvf: " prefix, the object's name for the
        temporary input file's path."""
        return without_prefix(line).replace(self.input_path, f"'{self.object_name}'")

    def result(self):
        """After done(): (vertices, faces, report, exit code, message); raises IpvfError when
        there is nothing to use. `message` is the line naming the problem ('' when none)."""
        code = self.process.returncode
        self.seconds["ipvf"] = time.perf_counter() - self.ipvf_start
        message = ""
        if self.stderr_lines:
            message = re.sub(r" \(exit code \d+\)$", "", self.describe(self.stderr_lines[-1]))
            # "... (report.json quads.defects)" points into the temp dir, which goes: the line
            # before it names the defects and their first places.
            if "report.json" in message and len(self.stderr_lines) > 1:
                message = self.describe(self.stderr_lines[-2])[:240]
        if code < 0:
            raise IpvfError(f"ipvf was ended by signal {-code}")
        if code != 0 and code not in EXIT_CODES_WITH_QUADS:
            name = EXIT_NAMES.get(code, "unknown exit code")
            raise IpvfError(f"ipvf: {message or 'failed'} ({name}, exit code {code})")
        report = {}
        report_path = os.path.join(self.output_dir, "report.json")
        if os.path.isfile(report_path):
            with open(report_path, encoding="utf-8") as f:
                report = json.load(f)
        quads_path = os.path.join(self.output_dir, "quads.obj")
        if not os.path.isfile(quads_path):
            raise IpvfError(f"ipvf wrote no quads.obj ({EXIT_NAMES.get(code, code)}, exit code "
                            f"{code}){': ' + message if message else ''}")
        t0 = time.perf_counter()
        vertices, faces = read_quads_obj(quads_path)
        self.seconds["read"] = time.perf_counter() - t0
        if not faces:
            raise IpvfError(f"ipvf's quads.obj has no faces (exit code {code})")
        return vertices, faces, report, code, message


def transfer_material_indices(source_mesh, target_mesh):
    """Gives each face of target_mesh the material index of the nearest face of source_mesh
    (at the face's centre; both in object space). Only needed with several materials."""
    source_mesh.calc_loop_triangles()
    verts = [v.co.copy() for v in source_mesh.vertices]
    tris = [tuple(t.vertices) for t in source_mesh.loop_triangles]
    tri_material = [source_mesh.polygons[t.polygon_index].material_index
                    for t in source_mesh.loop_triangles]
    tree = BVHTree.FromPolygons(verts, tris)
    indices = []
    for p in target_mesh.polygons:
        _, _, tri, _ = tree.find_nearest(p.center)
        indices.append(tri_material[tri] if tri is not None else 0)
    target_mesh.polygons.foreach_set("material_index", indices)


def build_mesh(name, vertices, faces, like):
    """A new mesh datablock from ipvf's quads, with the materials and shading of mesh `like`."""
    mesh = bpy.data.meshes.new(name)
    mesh.from_pydata(vertices, [], faces)
    for material in like.materials:
        mesh.materials.append(material)
    if len(like.materials) > 1:
        transfer_material_indices(like, mesh)
    mesh.remesh_mode = like.remesh_mode  # the Remesh panel stays on the same tab
    smooth = sum(1 for p in like.polygons if p.use_smooth) * 2 > len(like.polygons)
    mesh.polygons.foreach_set("use_smooth", [smooth] * len(mesh.polygons))
    mesh.update()
    return mesh


class IpvfRemeshPreferences(bpy.types.AddonPreferences):
    bl_idname = __name__

    executable: StringProperty(
        name="ipvf Executable", subtype='FILE_PATH', default="",
        description="Path of the ipvf program; empty: the ipvf found on PATH")

    def draw(self, context):
        layout = self.layout
        layout.prop(self, "executable")
        found = find_executable(context)
        if found:
            layout.label(text=f"Runs: {found}", icon='CHECKMARK')
        else:
            layout.label(text="ipvf not found: set its path here or put it on PATH", icon='ERROR')


class OBJECT_OT_ipvf_remesh(bpy.types.Operator):
    """Quad-remesh the active mesh with ipvf (integrable frame fields); Esc cancels"""
    bl_idname = "object.ipvf_remesh"
    bl_label = "Remesh with ipvf"
    bl_options = {'REGISTER', 'UNDO'}

    target_quads: IntProperty(
        name="Target Quads", default=1000, min=1, soft_max=100000,
        description="About this many quads (ipvf --target_quads)")
    quad_size: FloatProperty(
        name="Quad Size", default=0.0, min=0.0, soft_max=20.0,
        description="Quad edge length in mean edge lengths of the input, instead of Target "
                    "Quads (ipvf --quad_size); 0: use Target Quads")
    sharp_angle: FloatProperty(
        name="Sharp Edges", subtype='ANGLE', default=0.0, min=0.0, max=math.pi,
        description="Quad edges follow edges whose dihedral angle is above this "
                    "(ipvf --align_sharp_edges); 0: off")
    align_boundary: BoolProperty(
        name="Align Boundary", default=False,
        description="Quad edges follow the mesh's boundary (ipvf --align_boundary)")
    stopping: EnumProperty(
        name="Stopping Test",
        items=[('PAPER', "Paper", "No flipped face and mean Poisson error below 1e-3 "
                "(ipvf's default with quads)"),
               ('LOOSE', "Loose", "Mean Poisson error below 5e-3: no visible misalignment, "
                "sooner (--stop_poisson_error=0.005)"),
               ('STRICT', "Strict", "Also the largest curl below 1e-3: slower "
                "(--stop_curl=0.001)")],
        default='PAPER', description="When the field solve stops")
    num_threads: IntProperty(
        name="Threads", default=0, min=0, soft_max=64,
        description="Threads of ipvf's solve (0: all cores); the result is the same for any")
    apply_modifiers: BoolProperty(
        name="Apply Modifiers", default=False,
        description="Remesh the mesh as the modifiers make it (they are then removed from the "
                    "object, as Apply does); off: the base mesh, and the modifiers stay")
    new_object: BoolProperty(
        name="New Object", default=False,
        description="Put the quads into a new object beside this one (same transform, "
                    "collections and materials, no modifiers) instead of replacing its mesh")
    keep_imperfect: BoolProperty(
        name="Keep Imperfect Quads", default=True,
        description="Keep the quads when ipvf reports quad defects, its time cap or no "
                    "convergence (exit codes 3-5), with a warning; off: an error, nothing changed")
    show_dialog: BoolProperty(
        name="Show Dialog", default=True, options={'HIDDEN', 'SKIP_SAVE'},
        description="invoke: ask for the options first (off: start the modal run at once)")

    @classmethod
    def poll(cls, context):
        obj = context.active_object
        if obj is None or obj.type != 'MESH':
            cls.poll_message_set("The active object is not a mesh")
            return False
        if obj.mode != 'OBJECT':
            cls.poll_message_set("ipvf remeshes in Object Mode")
            return False
        if obj.library or obj.data.library:
            cls.poll_message_set("The object or its mesh is linked from a library")
            return False
        return True

    def draw(self, context):
        layout = self.layout
        layout.use_property_split = True
        col = layout.column()
        col.prop(self, "target_quads")
        col.prop(self, "quad_size")
        col.prop(self, "sharp_angle")
        col.prop(self, "align_boundary")
        col.prop(self, "stopping")
        col.prop(self, "num_threads")
        col.prop(self, "apply_modifiers")
        col.prop(self, "new_object")
        col.prop(self, "keep_imperfect")

    # -- the two entry points ------------------------------------------------------------------

    def invoke(self, context, event):
        if bpy.app.background:
            return self.execute(context)
        if self.show_dialog:
            self._modal_after_dialog = True  # the dialog's OK calls execute(): run modal there
            return context.window_manager.invoke_props_dialog(self, width=320)
        return self._start_modal(context)

    def execute(self, context):
        if getattr(self, "_modal_after_dialog", False) and not bpy.app.background:
            self._modal_after_dialog = False
            return self._start_modal(context)
        # The synchronous path: scripts, redo and `blender -b` (see the top of this file).
        try:
            run = self._prepare(context)
        except IpvfError as e:
            self.report({'ERROR'}, str(e))
            return {'CANCELLED'}
        wm = context.window_manager
        wm.progress_begin(0, 100)
        try:
            while not run.done():
                if run.pump(timeout=0.1):
                    wm.progress_update(int(100 * run.fraction))
                    last_run["status"] = run.status
                    if _cancel_hook is not None and _cancel_hook(run):
                        return self._cancelled(run)
        except BaseException:  # Ctrl-C in the terminal, or a failing hook: end ipvf too
            run.cancel()
            raise
        finally:
            wm.progress_end()
        run.pump()
        return self._finish(context, run)

    # -- the modal run -------------------------------------------------------------------------

    def _start_modal(self, context):
        try:
            self._run = self._prepare(context)
        except IpvfError as e:
            self.report({'ERROR'}, str(e))
            return {'CANCELLED'}
        wm = context.window_manager
        self._timer = wm.event_timer_add(0.1, window=context.window)
        wm.modal_handler_add(self)
        wm.progress_begin(0, 100)
        self._show_status(context)
        return {'RUNNING_MODAL'}

    def modal(self, context, event):
        run = self._run
        if event.type in {'ESC', 'RIGHTMOUSE'} and event.value == 'PRESS':
            self._end_modal(context)
            return self._cancelled(run)
        if event.type == 'TIMER':
            if run.pump():
                context.window_manager.progress_update(int(100 * run.fraction))
                last_run["status"] = run.status
                self._show_status(context)
            if run.done():
                run.pump()
                self._end_modal(context)
                return self._finish(context, run)
            return {'RUNNING_MODAL'}
        # The view can still be turned and zoomed; anything else waits for the run.
        if event.type in {'MIDDLEMOUSE', 'WHEELUPMOUSE', 'WHEELDOWNMOUSE', 'TRACKPADPAN',
                          'TRACKPADZOOM', 'MOUSEMOVE', 'INBETWEEN_MOUSEMOVE'}:
            return {'PASS_THROUGH'}
        return {'RUNNING_MODAL'}

    def cancel(self, context):
        # Blender calls this when it ends the modal operator itself (e.g. the file is closed).
        if getattr(self, "_run", None) is not None:
            self._end_modal(context)
            self._run.cancel()

    def _show_status(self, context):
        text = f"ipvf {int(100 * self._run.fraction)}%  {self._run.status}"
        context.workspace.status_text_set(text[:160] + "   (Esc: cancel)")

    def _end_modal(self, context):
        wm = context.window_manager
        wm.event_timer_remove(self._timer)
        wm.progress_end()
        context.workspace.status_text_set(None)

    # -- shared steps --------------------------------------------------------------------------

    def _prepare(self, context):
        """Writes the input, starts ipvf; returns the IpvfRun. Raises IpvfError."""
        executable = find_executable(context)
        if executable is None:
            addon = context.preferences.addons.get(__name__)
            given = addon.preferences.executable.strip() if addon else ""
            raise IpvfError(
                f"ipvf executable not found: {given!r} is not an executable file" if given else
                "ipvf executable not found on PATH: set its path in the add-on's preferences")
        obj = context.active_object
        evaluated = None
        if self.apply_modifiers:
            evaluated = obj.evaluated_get(context.evaluated_depsgraph_get())
            mesh = evaluated.to_mesh()
        else:
            mesh = obj.data
        try:
            if len(mesh.polygons) == 0:
                raise IpvfError(f"{obj.name}: the mesh has no faces")
            run = IpvfRun(executable, ipvf_flags(self), mesh, obj.name)
        finally:
            if evaluated is not None:
                evaluated.to_mesh_clear()
        run.start()
        last_run.clear()
        last_run.update(command=run.command, pid=run.process.pid, temp_dir=run.temp_dir,
                        object=obj.name, exit_code=None, cancelled=False, status="")
        return run

    def _cancelled(self, run):
        run.cancel()
        last_run.update(cancelled=True, exit_code=run.process.returncode, lines=run.lines)
        self.report({'INFO'}, "ipvf remesh cancelled; nothing changed")
        return {'CANCELLED'}

    def _finish(self, context, run):
        """Reads ipvf's result and puts it into the scene; reports; removes the temp dir."""
        try:
            try:
                vertices, faces, report, code, message = run.result()
            finally:
                last_run.update(exit_code=run.process.returncode, lines=run.lines)
            if code != 0 and not self.keep_imperfect:
                raise IpvfError(f"ipvf: {message} ({EXIT_NAMES[code]}, exit code {code}); "
                                "Keep Imperfect Quads is off")
            obj = bpy.data.objects.get(run.object_name)
            if obj is None or obj.type != 'MESH':
                raise IpvfError(f"{run.object_name}: the object is gone")
            t0 = time.perf_counter()
            self._put_into_scene(context, obj, vertices, faces)
            run.seconds["import"] = time.perf_counter() - t0
        except IpvfError as e:
            self.report({'ERROR'}, str(e))
            return {'CANCELLED'}
        finally:
            run.cleanup()
        run.seconds["operator"] = time.perf_counter() - run.start_time
        # Counted on the mesh made (report.json's quads.quads leaves out the quads that fill
        # holes and split polygons); the irregular vertices and ipvf's time from report.json.
        quads = sum(1 for f in faces if len(f) == 4)
        irregular = report.get("quads", {}).get("irregular_vertices", "?")
        total = report.get("result", {}).get("total_seconds", run.seconds["ipvf"])
        summary = (f"ipvf: {quads} quads, {len(faces) - quads} other polygons, {irregular} "
                   f"irregular vertices; ipvf {total:.1f} s, the whole operator "
                   f"{run.seconds['operator']:.1f} s")
        last_run.update(report=report, seconds=dict(run.seconds), summary=summary,
                        short=(f"ipvf: {quads} quads, {irregular} irregular",
                               f"last run, {run.seconds['operator']:.1f} s"))
        for _, text in run.lines:
            if text.startswith("ipvf: warning: "):
                self.report({'WARNING'}, run.describe(text))
        if code != 0:
            self.report({'WARNING'}, f"ipvf: {message} ({EXIT_NAMES[code]}, exit code {code}); "
                                     "the quads were kept (Ctrl+Z restores the mesh)")
        self.report({'INFO'}, summary)
        return {'FINISHED'}

    def _put_into_scene(self, context, obj, vertices, faces):
        mesh = build_mesh(obj.data.name, vertices, faces, obj.data)
        if self.new_object:
            new = bpy.data.objects.new(obj.name + "_ipvf", mesh)
            for collection in obj.users_collection:
                collection.objects.link(new)
            new.parent = obj.parent
            new.matrix_parent_inverse = obj.matrix_parent_inverse.copy()
            new.matrix_world = obj.matrix_world.copy()
            for slot, new_slot in zip(obj.material_slots, new.material_slots):
                new_slot.link = slot.link
                if slot.link == 'OBJECT':
                    new_slot.material = slot.material
            obj.select_set(False)
            new.select_set(True)
            context.view_layer.objects.active = new
        else:
            obj.data = mesh  # the old mesh stays in bpy.data for undo
            if self.apply_modifiers:
                obj.modifiers.clear()  # their effect is in the quads now


def draw_remesh_panel(self, context):
    """Appended to Properties > Object Data > Remesh, under QuadriFlow's button."""
    layout = self.layout
    layout.separator()
    layout.operator(OBJECT_OT_ipvf_remesh.bl_idname, icon='MOD_REMESH')
    if last_run.get("short"):
        col = layout.column(align=True)
        for line in last_run["short"]:
            col.label(text=line)


def draw_object_menu(self, context):
    self.layout.separator()
    self.layout.operator(OBJECT_OT_ipvf_remesh.bl_idname, icon='MOD_REMESH')


_classes = (IpvfRemeshPreferences, OBJECT_OT_ipvf_remesh)


def register():
    for cls in _classes:
        bpy.utils.register_class(cls)
    bpy.types.DATA_PT_remesh.append(draw_remesh_panel)
    bpy.types.VIEW3D_MT_object.append(draw_object_menu)


def unregister():
    bpy.types.VIEW3D_MT_object.remove(draw_object_menu)
    bpy.types.DATA_PT_remesh.remove(draw_remesh_panel)
    for cls in reversed(_classes):
        bpy.utils.unregister_class(cls)
