"""The sidebar (N) panel "cagekit" in the 3D viewport: the settings and the Generate button, and
what the last cage of the active object reported."""
import json

import bpy

from .operators import MODIFIER, OBJECT_OT_cagekit_generate


class CagekitSettings(bpy.types.PropertyGroup):
    """The panel's settings (per scene), passed to the operator."""
    max_vertices: bpy.props.IntProperty(name="Max Vertices", default=0, min=0,
                                        description="At most this many cage vertices (0: no budget)")
    voxel_size: bpy.props.FloatProperty(name="Voxel Size", default=0.0, min=0.0, precision=4,
                                        description="Voxel edge in world units (0: automatic)")
    tighten: bpy.props.BoolProperty(name="Tighten", default=True)


class VIEW3D_PT_cagekit(bpy.types.Panel):
    bl_space_type = 'VIEW_3D'
    bl_region_type = 'UI'
    bl_category = "cagekit"
    bl_label = "cagekit"

    def draw(self, context):
        layout = self.layout
        settings = context.scene.cagekit
        layout.prop(settings, "max_vertices")
        layout.prop(settings, "voxel_size")
        layout.prop(settings, "tighten")
        op = layout.operator(OBJECT_OT_cagekit_generate.bl_idname, icon='MOD_MESHDEFORM')
        op.max_vertices = settings.max_vertices
        op.voxel_size = settings.voxel_size
        op.tighten = settings.tighten
        obj = context.active_object
        mod = obj.modifiers.get(MODIFIER) if obj is not None and obj.type == 'MESH' else None
        if mod is None or mod.type != 'MESH_DEFORM':
            return
        box = layout.box()
        box.label(text=f"Cage: {mod.object.name if mod.object else 'none'}, {'bound' if mod.is_bound else 'not bound'}")
        text = mod.object.get("cagekit_report") if mod.object else None
        if text:
            r = json.loads(text)
            box.label(text=f"{r['cage']['vertices']} vertices, volume ratio {r['volume_ratio'] or 0:.3f}")
            box.label(text="all checks pass" if all(r["checks"][k] for k in ("closed", "manifold", "encloses"))
                      else "CHECK FAILED")


classes = (CagekitSettings, VIEW3D_PT_cagekit)
