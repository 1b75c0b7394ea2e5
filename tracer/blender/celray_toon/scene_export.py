"""A Blender depsgraph as plain data (arrays, matrices, uniforms), then as a celray.Scene.

The two steps are apart so that what Blender gives can be checked without celray, and so that the
celray side is a small "scene from arrays" builder over the module's public API.
"""

import numpy as np

from . import camera_export, mesh_export
from . import properties, toon_schema
from .properties import material_uniforms

GEOMETRY_TYPES = {'MESH', 'CURVE', 'SURFACE', 'FONT', 'META'}
# The seed light direction in view space that celray's bare-mesh framing uses (up, right, behind).
HEADLIGHT_DIRECTION = (0.4, 0.5, 0.77)


class ExportedObject:
    __slots__ = ("name", "arrays", "matrix", "materials")

    def __init__(self, name, arrays, matrix, materials):
        self.name, self.arrays, self.matrix, self.materials = name, arrays, matrix, materials


class SceneDescription:
    """Everything celray needs, in Blender's world space (Z up; celray takes any up)."""

    def __init__(self):
        self.width = self.height = 0
        self.view = self.projection = None
        self.light = None          # dict: position (3), directional, color
        self.background = (0.05, 0.05, 0.05)
        self.transparent = False
        self.objects = []          # ExportedObject
        self.warnings = []

    @property
    def triangle_count(self):
        return sum(o.arrays.triangle_count for o in self.objects)


def _object_materials(obj):
    slots = obj.material_slots
    if len(slots) == 0:
        return [material_uniforms(None)]
    return [material_uniforms(slot.material) for slot in slots]


def _evaluated_arrays(obj, with_uvs):
    mesh = obj.to_mesh()
    try:
        return mesh_export.mesh_arrays(mesh, with_uvs)
    finally:
        obj.to_mesh_clear()


def export_geometry(depsgraph, description, with_uvs=True):
    """Every visible mesh object and instance of the evaluated depsgraph, modifiers applied."""
    cache = {}
    for instance in depsgraph.object_instances:
        obj = instance.object
        if obj.type not in GEOMETRY_TYPES:
            continue
        if not instance.is_instance and not instance.show_self:
            continue  # an instancer that hides itself in renders
        data = obj.data
        key = (obj.name, data.as_pointer() if data is not None else 0)
        arrays = cache.get(key)
        if arrays is None:
            arrays = _evaluated_arrays(obj, with_uvs)
            cache[key] = arrays
        if arrays.triangle_count == 0:
            continue
        name = obj.name if not instance.is_instance else f"{instance.parent.name}/{obj.name}"
        description.objects.append(ExportedObject(
            name, arrays, np.array(instance.matrix_world, dtype=np.float64), _object_materials(obj)))


def export_light(depsgraph, description, camera_view):
    """celray has one light: the first point or sun light (a spot only when there is neither)."""
    lights = [i.object for i in depsgraph.object_instances if i.object.type == 'LIGHT']
    lights.sort(key=lambda o: o.name)  # a stable choice whatever the depsgraph's order
    usable = [o for o in lights if o.data.type in {'POINT', 'SUN'}]
    spots = [o for o in lights if o.data.type == 'SPOT']
    chosen = usable[0] if usable else (spots[0] if spots else None)
    for o in lights:
        if o is chosen:
            continue
        description.warnings.append(
            f"light '{o.name}' ({o.data.type.lower()}) is ignored: celray renders one light, '{chosen.name}'"
            if chosen is not None else f"light '{o.name}' ({o.data.type.lower()}) is ignored")
    if chosen is None:
        # A light behind the camera, up and to the right, so that every band shows.
        camera_world = np.linalg.inv(camera_view)
        point = camera_world @ np.array([*HEADLIGHT_DIRECTION, 1.0])
        description.light = {"position": tuple(point[:3]), "directional": False, "color": (1.0, 1.0, 1.0)}
        description.warnings.append("the scene has no point or sun light: a light behind the camera is used")
        return
    if chosen.data.type == 'SPOT':
        description.warnings.append(f"spot light '{chosen.name}' is rendered as a point light (no cone)")
    matrix = chosen.matrix_world
    color = tuple(chosen.data.color)
    if chosen.data.type == 'SUN':
        # A sun shines down its local -Z: the direction towards it is +Z.
        towards = matrix.to_3x3().normalized() @ _z_axis()
        description.light = {"position": tuple(towards.normalized()), "directional": True, "color": color}
    else:
        description.light = {"position": tuple(matrix.translation), "directional": False, "color": color}


def _z_axis():
    from mathutils import Vector
    return Vector((0.0, 0.0, 1.0))


def export_scene(depsgraph, width=None, height=None):
    """The depsgraph's scene as a SceneDescription at width x height (default: the render size);
    camera problems raise CameraExportError."""
    scene = depsgraph.scene
    description = SceneDescription()
    if width is None or height is None:
        width, height = camera_export.render_size(scene.render)
    description.width, description.height = width, height
    camera = scene.camera.evaluated_get(depsgraph) if scene.camera is not None else None
    description.view, description.projection = camera_export.camera_matrices(
        depsgraph, camera, description.width, description.height)
    description.transparent = bool(scene.render.film_transparent)
    if scene.world is not None:
        description.background = tuple(scene.world.color)
    if description.transparent:
        description.background = (0.0, 0.0, 0.0)
    export_geometry(depsgraph, description, scene.celray.export_uvs)
    export_light(depsgraph, description, description.view)
    return description


def _celray_material(celray, uniforms):
    return celray.Material(diffuse=uniforms["diffuse"], ambient=uniforms["ambient"],
                           specular=uniforms["specular"], emission=uniforms["emission"],
                           shininess=uniforms["shininess"], opacity=uniforms["opacity"])


def build_celray_scene(celray, description, settings):
    """A celray.Scene from a SceneDescription and the scene's celray settings (CelraySceneSettings)."""
    scene = celray.Scene(width=description.width, height=description.height)
    scene.samples = settings.samples
    scene.shadows = bool(settings.shadows)
    # The toon keywords from the properties celray.schema() declared (toon_schema.py).
    scene.toon = celray.Toon(**toon_schema.toon_keywords(properties.TOON_PROPERTIES, settings))
    scene.background = tuple(float(c) for c in description.background)
    scene.camera = celray.Camera.from_matrices(description.view, description.projection)
    light = description.light
    scene.light = celray.Light(position=light["position"], directional=light["directional"],
                               color=light["color"])
    if settings.lines:
        scene.lines = celray.LineStyle(width=settings.line_width, color=tuple(settings.line_color),
                                       kinds=[k for k in ("outline", "crease", "depth", "material")
                                              if k in settings.line_kinds],
                                       crease_angle=settings.crease_angle)
    else:
        scene.lines = None
    materials_cache = {}
    first_use = {}  # id of a mesh's arrays -> the object that holds them in celray
    for obj in description.objects:
        arrays = obj.arrays
        materials = []
        for uniforms in obj.materials:
            key = tuple(sorted((k, tuple(v) if isinstance(v, tuple) else v) for k, v in uniforms.items()))
            if key not in materials_cache:
                materials_cache[key] = _celray_material(celray, uniforms)
            materials.append(materials_cache[key])
        # One entry per slot the mesh uses: Blender gives a face whose index is past the object's
        # last material that last material, and ignores materials past the mesh's slots.
        slot_count = int(arrays.slots.max()) + 1 if arrays.slots.shape[0] else 1
        materials = (materials + [materials[-1]] * slot_count)[:slot_count]
        chosen = {"material": materials[0]} if slot_count == 1 else {"materials": materials}
        shared = first_use.get(id(arrays))
        if shared is not None:
            # Linked duplicates and instances share one mesh in celray too.
            scene.add_instance(shared, matrix=obj.matrix, name=obj.name, **chosen)
            continue
        if slot_count > 1:
            chosen["material_slots"] = arrays.slots
        first_use[id(arrays)] = scene.add_object(arrays.positions, arrays.triangles, normals=arrays.normals,
                                                 uvs=arrays.uvs, matrix=obj.matrix, name=obj.name, **chosen)
    return scene

