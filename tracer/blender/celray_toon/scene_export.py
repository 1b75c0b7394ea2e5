"""A Blender depsgraph as plain data (arrays, matrices, uniforms), then as a celray.Scene.

The two steps are apart so that what Blender gives can be checked without celray, and so that the
celray side is a small "scene from arrays" builder over the module's public API.
"""

import numpy as np

from . import camera_export, light_export, material_export, mesh_export, object_settings
from . import scene_settings

GEOMETRY_TYPES = {'MESH', 'CURVE', 'SURFACE', 'FONT', 'META'}


class ExportedObject:
    __slots__ = ("name", "arrays", "matrix", "materials", "pass_index", "lines", "overrides")

    def __init__(self, name, arrays, matrix, materials, pass_index=0, lines=None, overrides=None):
        self.name, self.arrays, self.matrix, self.materials = name, arrays, matrix, materials
        self.overrides = overrides or {}  # the schema's per-object keys set in the panel
        self.pass_index = pass_index  # Blender's Object Index pass value
        self.lines = lines            # the object's own lines keywords, False (none) or None (the scene's)


class SceneDescription:
    """Everything celray needs, in Blender's world space (Z up; celray takes any up)."""

    def __init__(self):
        self.width = self.height = 0
        self.view = self.projection = None
        self.lights = []           # celray.Light keywords, the key light first (light_export.py)
        self.centre = (0.0, 0.0, 0.0)
        self.background = (0.05, 0.05, 0.05)
        self.transparent = False
        self.objects = []          # ExportedObject
        self.warnings = []

    @property
    def triangle_count(self):
        return sum(o.arrays.triangle_count for o in self.objects)


def _object_materials(obj, textures, warn, cache):
    """One MaterialExport per slot, each Blender material mapped once per export (instances share)."""
    def exported(material):
        key = material.as_pointer() if material is not None else 0
        if key not in cache:
            cache[key] = material_export.material_export(material, textures, warn)
        return cache[key]
    slots = obj.material_slots
    if len(slots) == 0:
        return [exported(None)]
    return [exported(slot.material) for slot in slots]


def _evaluated_arrays(obj, uv_map, with_uvs):
    if obj.type == 'MESH' and obj.data is not None and obj.is_evaluated:
        # An evaluated mesh object's data is its evaluated mesh (modifiers, shape keys applied):
        # read in place, without to_mesh's copy (0.4 s at a million triangles).
        return mesh_export.mesh_arrays(obj.data, with_uvs, uv_map)
    mesh = obj.to_mesh()
    try:
        return mesh_export.mesh_arrays(mesh, with_uvs, uv_map)
    finally:
        obj.to_mesh_clear()


def _uv_map_of(obj, materials, description):
    """The UV map the object's textures read (one per mesh in celray: the first textured slot's)."""
    wanted = [m.uv_map for m in materials if m.texture is not None]
    if len(set(wanted)) > 1:
        description.warnings.append(f"object '{obj.name}': its textures read different UV maps; "
                                    f"all use '{wanted[0] or 'the render one'}'")
    return wanted[0] if wanted else None


class _Warner:
    """Each distinct warning once (a material shared by many objects is named once)."""

    def __init__(self, warnings):
        self.warnings, self.seen = warnings, set()

    def __call__(self, message):
        if message not in self.seen:
            self.seen.add(message)
            self.warnings.append(message)


def export_geometry(depsgraph, description, with_uvs=True, textures=None, mesh_source=None):
    """Every visible mesh object and instance of the evaluated depsgraph, modifiers applied.
    mesh_source(obj, uv_map, with_uvs) gives an object's MeshArrays (default: exported now); a kept
    scene (kept_scene.py) passes its own, which reuses the arrays of meshes that did not change."""
    cache, material_cache = {}, {}
    mesh_source = mesh_source or _evaluated_arrays
    warn = _Warner(description.warnings)
    for instance in depsgraph.object_instances:
        obj = instance.object
        if obj.type not in GEOMETRY_TYPES:
            continue
        if not instance.is_instance and not instance.show_self:
            continue  # an instancer that hides itself in renders
        materials = _object_materials(obj, textures, warn, material_cache)
        uv_map = _uv_map_of(obj, materials, description)
        data = obj.data
        key = (obj.name, data.as_pointer() if data is not None else 0, uv_map)
        arrays = cache.get(key)
        if arrays is None:
            arrays = mesh_source(obj, uv_map, with_uvs or uv_map is not None
                                 or any(m.texture is not None for m in materials))
            cache[key] = arrays
        if arrays.triangle_count == 0:
            continue
        name = obj.name if not instance.is_instance else f"{instance.parent.name}/{obj.name}"
        original = obj.original if hasattr(obj, "original") else obj
        description.objects.append(ExportedObject(
            name, arrays, np.array(instance.matrix_world, dtype=np.float64), materials,
            int(obj.pass_index), object_settings.object_lines(original),
            object_settings.overrides(original, object_settings.OBJECT_OVERRIDES)))


def scene_centre(objects):
    """The centre of the objects' world bounding box (each mesh's box corners transformed)."""
    low, high = np.full(3, np.inf), np.full(3, -np.inf)
    for obj in objects:
        positions = obj.arrays.positions
        if positions.shape[0] == 0:
            continue
        box = np.array([[x, y, z, 1.0] for x in (positions[:, 0].min(), positions[:, 0].max())
                        for y in (positions[:, 1].min(), positions[:, 1].max())
                        for z in (positions[:, 2].min(), positions[:, 2].max())])
        world = (obj.matrix @ box.T).T[:, :3]
        low, high = np.minimum(low, world.min(axis=0)), np.maximum(high, world.max(axis=0))
    return tuple((low + high) / 2.0) if np.all(np.isfinite(low)) else (0.0, 0.0, 0.0)


def export_scene(depsgraph, width=None, height=None, textures=None, mesh_source=None):
    """The depsgraph's scene as a SceneDescription at width x height (default: the render size);
    camera problems raise CameraExportError. mesh_source: as for export_geometry."""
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
    export_geometry(depsgraph, description, scene.celray.export_uvs, textures, mesh_source)
    description.centre = scene_centre(description.objects)
    description.lights = light_export.export_lights(depsgraph, description.centre, description.view,
                                                    description.warnings)
    return description


# The LineStyle keywords a material's line overrides are merged over (its other keys: the scene's).
_LINE_KEYWORDS = ("width", "color", "kinds", "crease_angle", "depth_threshold", "quality", "priority", "enabled", "far_width",
                  "near_distance", "far_distance", "taper", "crease_on_smooth", "min_length")


def _material_styles(celray, scene, extra, warnings):
    """A material's override rows (nested dicts) as Material's lines= and toon= values: the line
    keys over the scene's style, the toon keys over the scene's preset (cel or soft)."""
    if isinstance(extra.get("lines"), dict):
        base = scene.lines if scene.lines is not None else celray.LineStyle()
        keywords = {name: getattr(base, name) for name in _LINE_KEYWORDS if hasattr(base, name)}
        keywords.update(extra["lines"])
        extra["lines"] = celray.LineStyle(**keywords)
    return _toon_override(celray, scene, extra, warnings)


def _toon_override(celray, scene, extra, warnings):
    """An object's or a material's toon rows (a nested dict) as a celray.Toon over the scene's preset."""
    if not isinstance(extra.get("toon"), dict):
        return extra
    keys = dict(extra.pop("toon"))
    for block, cls in (("rim", celray.Rim), ("highlight", celray.Highlight)):
        if isinstance(keys.get(block), dict):
            keys[block] = cls(**keys[block])
    if scene.toon.preset not in ("cel", "soft"):
        message = "toon overrides need the cel or soft preset: not applied"
        if message not in warnings:
            warnings.append(message)
    else:
        extra["toon"] = celray.Toon(scene.toon.preset, **keys)
    return extra


def _celray_material(celray, exported, warnings, scene=None):
    u = exported.uniforms
    texture = None
    if exported.texture is not None:
        path, wrap = exported.texture
        texture = celray.Texture(path, wrap_s=wrap, wrap_t=wrap)
    extra = scene_settings.supported(celray.Material.__init__, exported.overrides, "per-material", warnings)
    if scene is not None:
        extra = _material_styles(celray, scene, dict(extra), warnings)
    else:
        extra = {k: v for k, v in extra.items() if k not in ("lines", "toon")}
    return celray.Material(diffuse=u["diffuse"], ambient=u["ambient"], specular=u["specular"],
                           emission=u["emission"], shininess=u["shininess"], opacity=u["opacity"],
                           texture=texture, **extra)


def _slot_names(obj, slot_count):
    """The names celray gives the slots of an object's mesh (its Cryptomatte material names)."""
    names = [m.name or f"{obj.name}/material{i}" for i, m in enumerate(obj.materials)]
    return (names + [names[-1]] * slot_count)[:slot_count]


def build_celray_scene(celray, description, settings):
    """A celray.Scene from a SceneDescription and the scene's celray settings (CelraySceneSettings)."""
    scene = celray.Scene(width=description.width, height=description.height)
    scene_settings.apply(celray, scene, settings, description.warnings)
    scene.background = tuple(float(c) for c in description.background)
    scene.camera = celray.Camera.from_matrices(description.view, description.projection)
    scene.lights = [celray.Light(**entry) for entry in description.lights]
    materials_cache = {}
    first_use = {}  # id of a mesh's arrays -> the object that holds them in celray
    mesh_names, material_index = {}, {}
    description.object_pass_index, description.material_pass_index = [], []
    for obj in description.objects:
        arrays = obj.arrays
        materials = []
        for exported in obj.materials:
            key = exported.key()
            if key not in materials_cache:
                materials_cache[key] = _celray_material(celray, exported, description.warnings, scene)
            materials.append(materials_cache[key])
        # One entry per slot the mesh uses: Blender gives a face whose index is past the object's
        # last material that last material, and ignores materials past the mesh's slots.
        slot_count = int(arrays.slots.max()) + 1 if arrays.slots.shape[0] else 1
        materials = (materials + [materials[-1]] * slot_count)[:slot_count]
        chosen = {"material": materials[0]} if slot_count == 1 else {"materials": materials}
        if id(arrays) not in first_use:
            mesh_names[id(arrays)] = list(zip(_slot_names(obj, slot_count),
                                              [m.pass_index for m in obj.materials] + [0] * slot_count))
        lines = scene_settings.object_line_style(celray, scene, obj.lines)
        if lines is not None:
            chosen["lines"] = lines
        if obj.overrides:
            chosen.update(_toon_override(celray, scene, scene_settings.supported(scene.add_object, obj.overrides, "per-object",
                                                                                 description.warnings), description.warnings))
        description.object_pass_index.append(obj.pass_index)
        # celray names an instance's slots by its mesh's names: the passes' material table follows.
        for name, pass_index in mesh_names[id(arrays)]:
            if name not in material_index:
                material_index[name] = len(description.material_pass_index)
                description.material_pass_index.append(pass_index)
        shared = first_use.get(id(arrays))
        if shared is not None:
            # Linked duplicates and instances share one mesh in celray too.
            scene.add_instance(shared, matrix=obj.matrix, name=obj.name, **chosen)
            continue
        if slot_count > 1:
            chosen["material_slots"] = arrays.slots
        names = _slot_names(obj, slot_count)
        first_use[id(arrays)] = scene.add_object(arrays.positions, arrays.triangles, normals=arrays.normals,
                                                 uvs=arrays.uvs, matrix=obj.matrix, name=obj.name,
                                                 material_names=names, **chosen)
    return scene
