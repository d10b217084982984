"""Headless test of the Blender add-on, run by ctest (blender_addon):
  blender -b --factory-startup --python-exit-code 1 --python blender/tests/test_addon.py
with CAGEKIT_PYTHON (build/python), CAGEKIT_ADDON_ZIP (build/blender/cagekit_blender.zip),
CAGEKIT_DATA_DIR, and BLENDER_USER_SCRIPTS/BLENDER_USER_CONFIG in the build tree (the add-on is
installed there, not in the user's own Blender). Installs the zip, enables it, imports cow as OBJ
with a transform of its own, runs the operator, checks the cage and the bound modifier, moves
the cage and checks that the mesh follows; then the errors, as reports."""
import os
import shutil
import sys
import tempfile
import time

import bpy
import numpy as np

sys.path.insert(0, os.environ["CAGEKIT_PYTHON"])
import cagekit  # noqa: E402  (the same module the add-on finds through CAGEKIT_PYTHON)

DATA = os.environ["CAGEKIT_DATA_DIR"]
work = tempfile.mkdtemp(prefix="cagekit-blender-")


def evaluated_world_vertices(obj):
    depsgraph = bpy.context.evaluated_depsgraph_get()
    ev = obj.evaluated_get(depsgraph)
    m = ev.to_mesh()
    co = np.empty(3 * len(m.vertices), dtype=np.float32)
    m.vertices.foreach_get("co", co)
    ev.to_mesh_clear()
    M = np.array(obj.matrix_world)
    return co.reshape(-1, 3).astype(np.float64) @ M[:3, :3].T + M[:3, 3]


def expect_error(fragment, **kwargs):
    try:
        bpy.ops.object.cagekit_generate(**kwargs)
    except RuntimeError as e:  # an operator's ERROR report reaches a Python caller as RuntimeError
        assert fragment in str(e), f"expected '{fragment}' in the report, got: {e}"
        print(f"error report as expected: {str(e).strip()}")
        return
    raise AssertionError(f"the operator did not report an error ('{fragment}')")


# The add-on, installed from the zip as a user would.
bpy.ops.preferences.addon_install(filepath=os.environ["CAGEKIT_ADDON_ZIP"], overwrite=True)
bpy.ops.preferences.addon_enable(module="cagekit_blender")
assert hasattr(bpy.ops.object, "cagekit_generate")
assert "cagekit_blender" in bpy.context.preferences.addons
assert hasattr(bpy.types, "VIEW3D_PT_cagekit")  # the sidebar panel
addon = sys.modules["cagekit_blender"]
assert addon.operators.menu_entry in bpy.types.VIEW3D_MT_object._dyn_ui_initialize()  # the Object menu

for o in list(bpy.data.objects):  # the factory scene's cube, camera and light
    bpy.data.objects.remove(o)

# cow as OBJ (Blender 3.4 reads no OFF), with a transform of its own: the cage is in world space.
V, F = cagekit.load_mesh(os.path.join(DATA, "cow.off"))
obj_path = os.path.join(work, "cow.obj")
cagekit.save_mesh(obj_path, V, F)
if hasattr(bpy.ops.wm, "obj_import"):
    bpy.ops.wm.obj_import(filepath=obj_path)
else:
    bpy.ops.import_scene.obj(filepath=obj_path)
cow = bpy.context.selected_objects[0]
bpy.context.view_layer.objects.active = cow
cow.location = (1.0, -2.0, 0.5)
cow.rotation_euler = (0.3, 0.0, 0.7)
cow.scale = (2.0, 2.0, 2.0)
bpy.context.view_layer.update()
rest = evaluated_world_vertices(cow)
diag = np.linalg.norm(rest.max(0) - rest.min(0))

t0 = time.perf_counter()
result = bpy.ops.object.cagekit_generate(max_vertices=100)
seconds = time.perf_counter() - t0
assert result == {'FINISHED'}, result
print(f"operator: cage and bind in {seconds * 1000:.0f} ms")

cage = bpy.data.objects[cow.name + "_cage"]
assert cage.type == 'MESH' and cage.display_type == 'WIRE'
cV = np.array([v.co[:] for v in cage.data.vertices])
cF = np.array([p.vertices[:] for p in cage.data.polygons])
assert 4 <= len(cV) <= 100, len(cV)
# The cage encloses the mesh where it is in the world (cagekit's own checks, on Blender's data).
cow.data.calc_loop_triangles()
tris = np.array([t.vertices[:] for t in cow.data.loop_triangles])
e = cagekit.evaluate(rest, tris, cV, cF)
assert e["checks"]["encloses"] and e["checks"]["closed"], e["checks"]

mod = cow.modifiers["cagekit"]
assert mod.type == 'MESH_DEFORM' and mod.object == cage and mod.is_bound
at_rest = evaluated_world_vertices(cow)
rest_error = np.abs(at_rest - rest).max() / diag
print(f"bound: the mesh at rest moved by {rest_error:.2e} of its diagonal")
assert rest_error < 1e-3

# Every cage vertex moved by t: the mesh moves by t.
t = np.array([0.2, -0.1, 0.3]) * diag
for v in cage.data.vertices:
    v.co = (np.array(v.co) + t).tolist()
cage.data.update()
bpy.context.view_layer.update()
moved = evaluated_world_vertices(cow)
error = np.abs(moved - rest - t).max() / diag
print(f"cage moved by {np.linalg.norm(t) / diag:.3f} of the diagonal: the mesh followed to {error:.2e}")
assert error < 2e-3, error
assert np.abs(moved - rest).max() > 0.1 * diag

# A second run, the cage still moved: the mesh is caged without its cage's deformation (where
# it rests), the cage object's mesh is replaced, the modifier rebound.
assert bpy.ops.object.cagekit_generate(max_vertices=60) == {'FINISHED'}
assert len([o for o in bpy.data.objects if o.name.startswith(cow.name + "_cage")]) == 1
assert len(cow.modifiers) == 1 and cow.modifiers["cagekit"].is_bound and cow.modifiers["cagekit"].object == cage
cV = np.array([v.co[:] for v in cage.data.vertices])
cF = np.array([p.vertices[:] for p in cage.data.polygons])
assert len(cV) <= 60
assert cagekit.evaluate(rest, tris, cV, cF)["checks"]["encloses"]
assert np.abs(evaluated_world_vertices(cow) - rest).max() < 1e-6 * diag

# The sidebar panel draws (with a recording stand-in for the layout: headless Blender has no UI).
class Layout:
    def __init__(self):
        self.labels, self.operators = [], []

    def prop(self, *args, **kwargs):
        pass

    def operator(self, idname, **kwargs):
        self.operators.append(idname)
        return type("Props", (), {})()

    def box(self):
        return self

    def label(self, text="", **kwargs):
        self.labels.append(text)


panel = type("Panel", (), {"layout": Layout()})()
bpy.context.view_layer.objects.active = cow
bpy.types.VIEW3D_PT_cagekit.draw(panel, bpy.context)
print(f"panel: {panel.layout.labels}")
assert panel.layout.operators == ["object.cagekit_generate"]
assert panel.layout.labels[0] == f"Cage: {cage.name}, bound" and "all checks pass" in panel.layout.labels

# Errors are reports, not tracebacks.
expect_error("at least 4", max_vertices=2)
prefs = bpy.context.preferences.addons["cagekit_blender"].preferences
prefs.module_folder = os.path.join(work, "no-such-folder")
expect_error("does not exist")
prefs.module_folder = work  # a folder without the module
expect_error("no cagekit module")
prefs.module_folder = ""
camera = bpy.data.objects.new("Camera", bpy.data.cameras.new("Camera"))
bpy.context.scene.collection.objects.link(camera)
bpy.context.view_layer.objects.active = camera
expect_error("not a mesh")
flat = bpy.data.objects.new("flat", bpy.data.meshes.new("flat"))
flat.data.from_pydata([(0, 0, 0), (1, 0, 0), (0, 1, 0)], [], [(0, 1, 2)])
bpy.context.scene.collection.objects.link(flat)
bpy.context.view_layer.objects.active = flat
expect_error("cagekit:")  # core's message for a flat model
bpy.ops.preferences.addon_disable(module="cagekit_blender")
assert not hasattr(bpy.types, "VIEW3D_PT_cagekit")
assert addon.operators.menu_entry not in bpy.types.VIEW3D_MT_object._dyn_ui_initialize()
shutil.rmtree(work)
print("blender add-on test: all passed")
