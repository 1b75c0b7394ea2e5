"""One celray scene and its BVH kept between renders: the viewport's redraws and the frames of one
`blender -a`.

Each sync walks the evaluated depsgraph again (cheap: matrices, materials, lights, settings) but
exports a mesh's arrays only when its geometry changed, which is where a 1M-triangle export's
seconds go. Then:

- the same objects with the same arrays, materials and line settings: the matrices are set on the
  kept celray.Scene and the TraceScene refits ("refit"; "kept" when nothing moved);
- anything else (a mesh edited, an object added, a material changed): a new celray.Scene from the
  kept arrays of the unchanged meshes and the new arrays of the changed ones, and the TraceScene
  rebuilds ("rebuilt"; "built" for the first sync).

Whether a mesh changed comes from a fingerprint of the evaluated mesh (its counts and a hash of
its vertex positions, face corners, polygon sizes, smooth flags and material indices: raw
foreach_get copies: 65 CPU-milliseconds for a million-triangle smooth sphere, against its export's
140 with the smooth shortcut and 540 or more through the per-corner arrays). It is
taken for every mesh when the depsgraph is new (a `blender -a` without Persistent Data gets one
every frame, and it may come back at the old one's address), else only for the meshes the
depsgraph's updates name (the viewport's depsgraph, a render's with Persistent Data).
"""

import hashlib
import time

import bpy
import numpy as np

from . import camera_export, light_export, scene_export, scene_settings


def _raw(collection, attribute, count, dtype):
    values = np.empty(count, dtype=dtype)
    if count:
        collection.foreach_get(attribute, values)
    return values


def mesh_fingerprint(obj):
    """A digest of an evaluated mesh object's geometry, or None where it cannot be read cheaply
    (curves, text, metaballs: those are exported every sync)."""
    mesh = obj.data
    if obj.type != 'MESH' or not isinstance(mesh, bpy.types.Mesh):
        return None
    digest = hashlib.blake2b(digest_size=16)
    counts = (len(mesh.vertices), len(mesh.loops), len(mesh.polygons))
    digest.update(np.array(counts, dtype=np.int64).tobytes())
    for collection, attribute, count, dtype in (
            (mesh.vertices, "co", counts[0] * 3, np.float32),
            (mesh.loops, "vertex_index", counts[1], np.uint32),
            (mesh.polygons, "loop_total", counts[2], np.uint32),
            (mesh.polygons, "use_smooth", counts[2], bool),
            (mesh.polygons, "material_index", counts[2], np.int16)):
        digest.update(memoryview(_raw(collection, attribute, count, dtype)))
    digest.update(repr((mesh.use_auto_smooth, mesh.auto_smooth_angle, mesh.has_custom_normals,
                        [layer.name for layer in mesh.uv_layers])).encode())
    return digest.digest()


def geometry_updates(depsgraph):
    """The names of objects and meshes whose geometry the depsgraph's last evaluation changed."""
    changed = set()
    for update in depsgraph.updates:
        if update.is_updated_geometry and isinstance(update.id, (bpy.types.Object, bpy.types.Mesh)):
            changed.add((type(update.id).__name__, update.id.name))
    return changed


_OWED = {None: 0, "kept": 0, "refit": 1, "rebuilt": 2, "built": 3}


class KeptScene:
    """The celray.Scene, its TraceScene and every exported mesh's arrays, kept between syncs."""

    def __init__(self, celray, textures):
        self.celray, self.textures = celray, textures
        self.scene = self.traced = self.description = None
        self._meshes = {}          # (object name, uv map, with uvs) -> (fingerprint, MeshArrays)
        self._structure = None     # what a refit may not change (see _structure_of)
        self._depsgraph = None     # the depsgraph the last sync read, as a pointer
        self.last_update = None    # "built", "rebuilt", "refit" or "kept"
        self.exported_meshes = 0   # meshes the last sync exported (the others were kept)
        self.warnings = []
        self.seconds = {}          # the last sync's parts (see the end of sync)
        self._pending = None       # what the BVH owes the scene: None, "kept", "refit", "rebuilt", "built"

    # -- geometry ---------------------------------------------------------------------------
    def _mesh_source(self, changed, fingerprints):
        """fingerprints: compare every mesh's; else only those the depsgraph's updates name (an
        update may be conservative: an animated shape key tags its mesh every frame, whether or
        not its value moved)."""
        def source(obj, uv_map, with_uvs):
            key = (obj.name, uv_map, bool(with_uvs))
            kept = self._meshes.get(key)
            data = obj.original.data if obj.original is not None else None
            named = ("Object", obj.name) in changed or (data is not None and ("Mesh", data.name) in changed)
            if kept is not None and not fingerprints and not named:
                return kept[1]
            fingerprint = mesh_fingerprint(obj)
            if kept is not None and fingerprint is not None and kept[0] == fingerprint:
                return kept[1]
            arrays = scene_export._evaluated_arrays(obj, uv_map, with_uvs)
            self._meshes[key] = (fingerprint, arrays)
            self.exported_meshes += 1
            return arrays
        return source

    @staticmethod
    def _structure_of(description):
        # The arrays themselves, compared by identity (MeshArrays has no __eq__), held so that
        # a freed array's id cannot come back as a new mesh's.
        return tuple((o.name, o.arrays, tuple(m.key() for m in o.materials), repr(o.lines),
                      repr(sorted(o.overrides.items())), o.pass_index) for o in description.objects)

    def sync(self, depsgraph, settings, width, height, view, projection, transparent=None, persistent=False,
             defer_bvh=False):
        """Brings the kept scene to the depsgraph at width x height seen through (view, projection)
        (numpy 4x4, column vectors); returns the update kind. celray.Error / ValueError propagate.
        defer_bvh: leave the BVH's build or refit to bring_bvh (the viewport's worker thread does
        it, so Blender's thread does not wait for it); the kind returned is then what the scene's
        change calls for, and last_update says what the BVH did once brought.
        persistent: the depsgraph lives on between syncs (the viewport's; a render's with
        Persistent Data), so its updates say which meshes changed; otherwise each mesh's
        fingerprint does (a new depsgraph may even come back at the old one's address)."""
        celray = self.celray
        started, cpu_started = time.perf_counter(), time.process_time()
        same_depsgraph = persistent and self._depsgraph == depsgraph.as_pointer()
        self._depsgraph = depsgraph.as_pointer()
        self.exported_meshes = 0
        description = scene_export.SceneDescription()
        description.width, description.height = width, height
        description.view, description.projection = view, projection
        scene = depsgraph.scene
        description.transparent = bool(scene.render.film_transparent if transparent is None else transparent)
        if scene.world is not None:
            description.background = tuple(scene.world.color)
        if description.transparent:
            description.background = (0.0, 0.0, 0.0)
        changed = geometry_updates(depsgraph) if same_depsgraph else set()
        scene_export.export_geometry(depsgraph, description, scene.celray.export_uvs, self.textures,
                                     self._mesh_source(changed, fingerprints=not same_depsgraph))
        used = {id(o.arrays) for o in description.objects}
        self._meshes = {k: v for k, v in self._meshes.items() if id(v[1]) in used}
        description.centre = scene_export.scene_centre(description.objects)
        description.lights = light_export.export_lights(depsgraph, description.centre, view, description.warnings)
        structure = self._structure_of(description)
        exported, export_cpu = time.perf_counter(), time.process_time() - cpu_started
        if self.scene is not None and structure == self._structure:
            moved = False
            for i, obj in enumerate(description.objects):
                moved = moved or not np.array_equal(obj.matrix, self.description.objects[i].matrix)
                self.scene.objects[i].matrix = obj.matrix
            kind = "refit" if moved else "kept"
            # The passes' index tables are the kept scene's (the same objects and materials).
            description.object_pass_index = self.description.object_pass_index
            description.material_pass_index = self.description.material_pass_index
        else:
            self.scene = scene_export.build_celray_scene(celray, description, settings)
            self._structure = structure
            kind = "built" if self.traced is None else "rebuilt"
        self.description = description
        self.apply_view(settings, width, height, view, projection)
        made = time.perf_counter()
        # Blender's side (the depsgraph walk and the meshes exported), the celray.Scene, the BVH.
        # (export_cpu: the process's CPU seconds for the export, a figure load disturbs less.)
        self.seconds = {"export": exported - started, "export_cpu": export_cpu, "scene": made - exported, "bvh": 0.0}
        # What the BVH owes: the most any sync since it was brought called for (a rebuild still
        # owed stays owed through a later refit); "kept" owes nothing.
        if _OWED[kind] > _OWED[self._pending]:
            self._pending = kind
        if self._pending is None:
            self.last_update = "kept"
        if defer_bvh:
            return kind
        return self.bring_bvh()

    def bring_bvh(self, cancel=None):
        """The BVH brought to the kept scene (built, refit or rebuilt as the last syncs call for;
        nothing when it is there already); returns what it did. Any thread: the caller keeps
        syncs out meanwhile. A cancelled update raises celray.Error and leaves it owed."""
        if self._pending is None:
            return self.last_update
        started = time.perf_counter()
        if self.traced is None:
            self.traced = self.celray.TraceScene(self.scene, cancel=cancel)
            self.last_update = "built"
        else:
            self.last_update = self.traced.update(self.scene, cancel=cancel)
        self._pending = None
        self.seconds["bvh"] = time.perf_counter() - started
        return self.last_update

    # -- what changes without touching the BVH ---------------------------------------------------
    def apply_view(self, settings, width, height, view, projection):
        self.apply_look(settings)
        self.set_view(width, height, view, projection)

    def apply_look(self, settings):
        """The settings' look, lines, shadows and samples, the background and the lights (reads
        bpy: Blender's thread only)."""
        d = self.description
        scene_settings.apply(self.celray, self.scene, settings, d.warnings)
        self.scene.background = tuple(float(c) for c in d.background)
        self.scene.lights = [self.celray.Light(**entry) for entry in d.lights]

    def set_view(self, width, height, view, projection):
        """The image size and the camera (plain data: any thread)."""
        self.scene.width, self.scene.height = int(width), int(height)
        self.scene.camera = self.celray.Camera.from_matrices(view, projection)


def camera_view(depsgraph, width, height):
    """(view, projection) of the scene's active camera at width x height (CameraExportError)."""
    scene = depsgraph.scene
    camera = scene.camera.evaluated_get(depsgraph) if scene.camera is not None else None
    return camera_export.camera_matrices(depsgraph, camera, width, height)
