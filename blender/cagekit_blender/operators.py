"""Object > cagekit: Generate Cage. Cages the active mesh object (its evaluated mesh, in world
space) with cagekit.generate, adds the cage as the object <name>_cage (drawn as wire), and binds
a Mesh Deform modifier named "cagekit" on the mesh to it. A rerun replaces the cage's mesh and
rebinds. Every failure is a Blender report (self.report ERROR), never a traceback."""
import json
import time
import warnings

import bpy
import numpy as np

from .module_path import import_cagekit

MODIFIER = "cagekit"


def addon_preferences(context):
    addon = context.preferences.addons.get(__package__)
    return addon.preferences if addon else None


def world_mesh(context, obj):
    """(V, F) of the object's evaluated mesh: V (n, 3) float64 in world space, F (m, 3) triangles."""
    depsgraph = context.evaluated_depsgraph_get()
    evaluated = obj.evaluated_get(depsgraph)
    mesh = evaluated.to_mesh()
    try:
        mesh.calc_loop_triangles()
        co = np.empty(3 * len(mesh.vertices), dtype=np.float32)
        mesh.vertices.foreach_get("co", co)
        tris = np.empty(3 * len(mesh.loop_triangles), dtype=np.int32)
        mesh.loop_triangles.foreach_get("vertices", tris)
    finally:
        evaluated.to_mesh_clear()
    M = np.array(evaluated.matrix_world, dtype=np.float64)
    V = co.reshape(-1, 3).astype(np.float64) @ M[:3, :3].T + M[:3, 3]
    return V, tris.reshape(-1, 3)


def put_cage(context, obj, vertices, faces):
    """The object <obj.name>_cage holding the cage (world space, identity transform, wire)."""
    name = obj.name + "_cage"
    data = bpy.data.meshes.new(name)
    data.from_pydata(vertices.tolist(), [], faces.tolist())
    data.validate()
    data.update()
    cage = bpy.data.objects.get(name)
    if cage is not None and cage.type == 'MESH':
        old = cage.data
        cage.data = data
        if old.users == 0:
            bpy.data.meshes.remove(old)
    else:
        cage = bpy.data.objects.new(name, data)
        collections = obj.users_collection or (context.scene.collection,)
        collections[0].objects.link(cage)
    cage.matrix_world = ((1, 0, 0, 0), (0, 1, 0, 0), (0, 0, 1, 0), (0, 0, 0, 1))
    cage.display_type = 'WIRE'
    cage.hide_render = True
    return cage


def unbind(context, obj):
    """Unbinds the "cagekit" modifier if bound (before its cage's mesh is replaced: a bound Mesh
    Deform whose cage changes vertex count reports an error on the next evaluation)."""
    mod = obj.modifiers.get(MODIFIER)
    if mod is not None and mod.type == 'MESH_DEFORM' and mod.is_bound:
        with context.temp_override(object=obj, active_object=obj):
            bpy.ops.object.meshdeform_bind(modifier=mod.name)  # the operator toggles


def bind(context, obj, cage, precision):
    """The Mesh Deform modifier "cagekit" on obj, bound to cage. Returns the bind time in seconds."""
    mod = obj.modifiers.get(MODIFIER)
    if mod is not None and mod.type != 'MESH_DEFORM':
        obj.modifiers.remove(mod)
        mod = None
    if mod is None:
        mod = obj.modifiers.new(MODIFIER, 'MESH_DEFORM')
    mod.show_viewport = True
    unbind(context, obj)
    with context.temp_override(object=obj, active_object=obj):
        mod.object = cage
        mod.precision = precision
        t0 = time.perf_counter()
        bpy.ops.object.meshdeform_bind(modifier=mod.name)
        seconds = time.perf_counter() - t0
    if not mod.is_bound:
        raise RuntimeError(f"Blender's Mesh Deform did not bind '{obj.name}' to '{cage.name}'")
    return seconds


class OBJECT_OT_cagekit_generate(bpy.types.Operator):
    """Build a verified cage around the active mesh with cagekit and bind a Mesh Deform modifier to it"""
    bl_idname = "object.cagekit_generate"
    bl_label = "Generate Cage (cagekit)"
    bl_options = {'REGISTER', 'UNDO'}

    max_vertices: bpy.props.IntProperty(
        name="Max Vertices", default=0, min=0,
        description="The tightest verified cage with at most this many vertices (0: no budget; else at least 4)")
    voxel_size: bpy.props.FloatProperty(
        name="Voxel Size", default=0.0, min=0.0, precision=4,
        description="Voxel edge in world units (0: automatic, the paper's Algorithm 1)")
    tighten: bpy.props.BoolProperty(
        name="Tighten", default=True, description="Tighten the cage (off: the method's own cage)")
    precision: bpy.props.IntProperty(
        name="Bind Precision", default=5, min=2, max=10,
        description="Mesh Deform's bind precision (its grid; higher is slower)")

    def execute(self, context):
        obj = context.active_object
        if obj is None:
            self.report({'ERROR'}, "cagekit: no active object; select a mesh object to cage")
            return {'CANCELLED'}
        if obj.type != 'MESH':
            self.report({'ERROR'}, f"cagekit: the active object '{obj.name}' is a {obj.type.lower()}, not a mesh; "
                                   f"select a mesh object to cage")
            return {'CANCELLED'}
        if self.max_vertices != 0 and self.max_vertices < 4:
            self.report({'ERROR'}, "cagekit: Max Vertices needs at least 4 (0: no budget)")
            return {'CANCELLED'}
        prefs = addon_preferences(context)
        try:
            cagekit = import_cagekit(prefs.module_folder if prefs else "")
        except ImportError as e:
            self.report({'ERROR'}, f"cagekit: {e}")
            return {'CANCELLED'}
        if obj.mode != 'OBJECT':
            bpy.ops.object.mode_set(mode='OBJECT')
        mod = obj.modifiers.get(MODIFIER)
        was_shown = mod.show_viewport if mod else None
        if mod is not None:  # cage the mesh as it is without its cage's deformation
            mod.show_viewport = False
        try:
            V, F = world_mesh(context, obj)
            if len(V) == 0:
                raise ValueError(f"'{obj.name}' has no vertices")
            t0 = time.perf_counter()
            with warnings.catch_warnings(record=True) as caught:
                warnings.simplefilter("always")
                cage = cagekit.generate(V, F, max_vertices=self.max_vertices, voxel_size=self.voxel_size,
                                        tighten=self.tighten)
            generate_s = time.perf_counter() - t0
            unbind(context, obj)
            cage_obj = put_cage(context, obj, cage.vertices, cage.faces)
            cage_obj["cagekit_report"] = json.dumps(cage.report)
            bind_s = bind(context, obj, cage_obj, self.precision)
        except (ValueError, RuntimeError) as e:
            if mod is not None and obj.modifiers.get(MODIFIER) == mod:
                mod.show_viewport = was_shown
            self.report({'ERROR'}, f"cagekit: {e}")
            return {'CANCELLED'}
        for w in caught:
            self.report({'WARNING'}, f"cagekit: {w.message}")
        r = cage.report
        ratio = r.get("volume_ratio")
        self.report({'INFO'}, f"cagekit: {obj.name}: cage {len(cage.vertices)} vertices"
                              f"{f', volume ratio {ratio:.3f}' if ratio is not None else ''}, "
                              f"{'all checks pass' if cage.checks_pass else 'CHECK FAILED'}; "
                              f"generated in {generate_s * 1000:.0f} ms, bound in {bind_s * 1000:.0f} ms")
        return {'FINISHED'}


def menu_entry(self, context):
    self.layout.separator()
    self.layout.operator(OBJECT_OT_cagekit_generate.bl_idname, icon='MOD_MESHDEFORM')


classes = (OBJECT_OT_cagekit_generate,)
