"""cagekit for Blender: a verified, tight cage around the active mesh, bound with Mesh Deform.

Object > Generate Cage (cagekit), or the sidebar's cagekit tab. It needs cagekit's Python module
(built by CMake into build/python/): give its folder in the add-on's preferences or in the
environment variable CAGEKIT_PYTHON. See docs/blender.md."""

bl_info = {
    "name": "cagekit",
    "author": "cagekit",
    "version": (0, 1, 0),
    "blender": (3, 4, 0),
    "location": "View3D > Object > Generate Cage (cagekit); View3D > Sidebar > cagekit",
    "description": "Generate a verified cage around a mesh and bind a Mesh Deform modifier to it",
    "category": "Object",
}

import bpy

from . import operators, panels


class CagekitPreferences(bpy.types.AddonPreferences):
    bl_idname = __package__

    module_folder: bpy.props.StringProperty(
        name="cagekit Python module folder", subtype='DIR_PATH', default="",
        description="The folder holding the built cagekit module (build/python); "
                    "empty: the environment variable CAGEKIT_PYTHON")

    def draw(self, context):
        self.layout.prop(self, "module_folder")
        self.layout.label(text="Empty: the folder in CAGEKIT_PYTHON, else Blender's own Python path.")


classes = (CagekitPreferences,) + operators.classes + panels.classes


def register():
    for c in classes:
        bpy.utils.register_class(c)
    bpy.types.Scene.cagekit = bpy.props.PointerProperty(type=panels.CagekitSettings)
    bpy.types.VIEW3D_MT_object.append(operators.menu_entry)


def unregister():
    bpy.types.VIEW3D_MT_object.remove(operators.menu_entry)
    del bpy.types.Scene.cagekit
    for c in reversed(classes):
        bpy.utils.unregister_class(c)
