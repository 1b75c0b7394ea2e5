"""Evaluated Blender meshes as flat NumPy arrays: the triangles Blender itself renders.

celray wants one normal and one texture coordinate per vertex, while Blender keeps them per face
corner (loop). A vertex is therefore split only where its corners disagree: smooth, unwrapped-free
meshes keep their vertex count, flat-shaded or seamed ones get one vertex per distinct corner.
Everything goes through foreach_get and vectorised NumPy, never a Python loop per element.
"""

import numpy as np


class MeshArrays:
    """What one evaluated mesh gives celray (object space)."""

    __slots__ = ("positions", "triangles", "normals", "uvs", "slots")

    def __init__(self, positions, triangles, normals, uvs, slots):
        self.positions = positions  # (N, 3) float32
        self.triangles = triangles  # (M, 3) int32
        self.normals = normals      # (N, 3) float32
        self.uvs = uvs              # (N, 2) float32 or None
        self.slots = slots          # (M,) int32: the material slot of each triangle

    @property
    def triangle_count(self):
        return int(self.triangles.shape[0])


def _get(collection, attribute, count, dtype, width=1):
    values = np.empty(count * width, dtype=dtype)
    if count:
        collection.foreach_get(attribute, values)
    return values.reshape(count, width) if width > 1 else values


def _corner_indices(loop_vertex, corner_data):
    """Per loop, the index of the output vertex, and for each output vertex the loop it copies.

    A loop keeps its Blender vertex when its data (normal, uv) equals that of the vertex's first
    loop; only the loops that differ are de-duplicated among themselves and appended as new
    vertices. Comparing bit patterns keeps the split exact and independent of float ordering.
    """
    loop_count = loop_vertex.shape[0]
    vertex_count = int(loop_vertex.max()) + 1 if loop_count else 0
    first_loop = np.full(vertex_count, -1, dtype=np.int64)
    # Writing in reverse order leaves each vertex's lowest loop index: deterministic.
    first_loop[loop_vertex[::-1]] = np.arange(loop_count - 1, -1, -1)
    bits = np.ascontiguousarray(corner_data, dtype=np.float32).view(np.int32)
    differs = np.any(bits != bits[first_loop[loop_vertex]], axis=1)

    used = np.zeros(vertex_count, dtype=bool)
    used[loop_vertex[~differs]] = True
    # Blender vertices referenced only through differing loops get no slot of their own.
    kept_vertices = np.nonzero(used)[0]
    renumber = np.full(vertex_count, -1, dtype=np.int64)
    renumber[kept_vertices] = np.arange(kept_vertices.shape[0])

    output = np.empty(loop_count, dtype=np.int64)
    output[~differs] = renumber[loop_vertex[~differs]]
    source_loops = [first_loop[kept_vertices]]

    split = np.nonzero(differs)[0]
    if split.shape[0]:
        keys = np.concatenate([loop_vertex[split, None].astype(np.int32), bits[split]], axis=1)
        keys = np.ascontiguousarray(keys)
        row = np.dtype((np.void, keys.dtype.itemsize * keys.shape[1]))
        _, first, inverse = np.unique(keys.view(row).ravel(), return_index=True, return_inverse=True)
        output[split] = kept_vertices.shape[0] + inverse.ravel()
        source_loops.append(split[first])
    return output, np.concatenate(source_loops)


def _loop_normals(mesh, loop_vertex, loop_polygon, polygon_count):
    """Each loop's split normal. Without auto smooth (so without custom normals, which need it in
    Blender 3.4) a loop's normal is its vertex's on a smooth face and its face's on a flat one, read
    from Mesh.vertex_normals / polygon_normals (raw arrays, about 100 times faster than reading
    MeshLoop.normal); otherwise Blender's calc_normals_split result."""
    loop_count = loop_vertex.shape[0]
    if mesh.use_auto_smooth:
        mesh.calc_normals_split()
        return _get(mesh.loops, "normal", loop_count, np.float32, 3)
    smooth = _get(mesh.polygons, "use_smooth", polygon_count, bool)
    if smooth.all():
        return _get(mesh.vertex_normals, "vector", len(mesh.vertices), np.float32, 3)[loop_vertex]
    face_normals = _get(mesh.polygon_normals, "vector", polygon_count, np.float32, 3)
    if not smooth.any():
        return face_normals[loop_polygon]
    vertex_normals = _get(mesh.vertex_normals, "vector", len(mesh.vertices), np.float32, 3)
    return np.where(smooth[loop_polygon, None], vertex_normals[loop_vertex], face_normals[loop_polygon])


def _smooth_without_corners(mesh, with_uvs, uv_map, vertex_count, triangle_count):
    """A mesh whose every corner of a vertex agrees by construction (all faces smooth, no auto
    smooth or custom normals, no UV map wanted), every vertex used: its vertices, vertex normals and
    loop triangles are the export as they are, read without the per-corner arrays (a third of the
    time at a million triangles). None for any other mesh. The result equals the general path's:
    with no corner differing, that path keeps each vertex, in order, and maps a triangle's loops
    to their vertices."""
    if mesh.use_auto_smooth or triangle_count == 0 or vertex_count == 0:
        return None
    if with_uvs and (mesh.uv_layers.active is not None or (uv_map and mesh.uv_layers.get(uv_map))):
        return None
    smooth = _get(mesh.loop_triangles, "use_smooth", triangle_count, bool)
    if not smooth.all():
        return None
    triangles = _get(mesh.loop_triangles, "vertices", triangle_count, np.uint32, 3)
    used = np.zeros(vertex_count, dtype=bool)
    used[triangles.ravel()] = True
    if not used.all():
        return None  # loose vertices: the general path drops them
    slots = _get(mesh.loop_triangles, "material_index", triangle_count, np.int32)
    positions = _get(mesh.vertices, "co", vertex_count, np.float32, 3)
    normals = _get(mesh.vertex_normals, "vector", vertex_count, np.float32, 3)
    return MeshArrays(positions, triangles.astype(np.int32), normals, None, slots)


def mesh_arrays(mesh, with_uvs=True, uv_map=None, shortcut=True):
    """The loop triangles of an evaluated mesh with split normals and (with_uvs) a UV map: uv_map
    by name, "" the one active for render, None the active one.

    Index arrays are read as uint32, the type Blender stores, which keeps foreach_get on its raw
    copy path instead of converting element by element."""
    mesh.calc_loop_triangles()
    vertex_count = len(mesh.vertices)
    loop_count = len(mesh.loops)
    polygon_count = len(mesh.polygons)
    triangle_count = len(mesh.loop_triangles)
    fast = _smooth_without_corners(mesh, with_uvs, uv_map, vertex_count, triangle_count) if shortcut else None
    if fast is not None:
        return fast

    coordinates = _get(mesh.vertices, "co", vertex_count, np.float32, 3)
    loop_vertex = _get(mesh.loops, "vertex_index", loop_count, np.uint32).astype(np.int64)
    triangle_loops = _get(mesh.loop_triangles, "loops", triangle_count, np.uint32, 3).astype(np.int64)
    loop_totals = _get(mesh.polygons, "loop_total", polygon_count, np.uint32).astype(np.int64)
    # Loop triangles come polygon by polygon, loop_total - 2 of them each.
    triangle_polygon = np.repeat(np.arange(polygon_count), np.maximum(loop_totals - 2, 0))
    loop_polygon = np.repeat(np.arange(polygon_count), loop_totals)
    polygon_slots = _get(mesh.polygons, "material_index", polygon_count, np.int16).astype(np.int32)
    slots = polygon_slots[triangle_polygon] if triangle_count else np.zeros(0, np.int32)

    if loop_count == 0 or triangle_count == 0:
        empty3 = np.zeros((0, 3), dtype=np.float32)
        return MeshArrays(empty3, np.zeros((0, 3), dtype=np.int32), empty3,
                          np.zeros((0, 2), np.float32) if with_uvs and mesh.uv_layers.active else None, slots)

    loop_normals = _loop_normals(mesh, loop_vertex, loop_polygon, polygon_count)
    # A texture's own UV map (an Image Texture fed by a UV Map node) when named, the one active for
    # render for a texture without one (as Blender renders it), else the active one.
    uv_layer = None
    if with_uvs:
        if uv_map:
            uv_layer = mesh.uv_layers.get(uv_map)
        elif uv_map is not None:
            uv_layer = next((layer for layer in mesh.uv_layers if layer.active_render), None)
        uv_layer = uv_layer or mesh.uv_layers.active
    uvs = None
    corner_data = loop_normals
    if uv_layer is not None:
        uvs = _get(uv_layer.data, "uv", loop_count, np.float32, 2)
        corner_data = np.concatenate([loop_normals, uvs], axis=1)

    loop_output, source_loops = _corner_indices(loop_vertex, corner_data)
    positions = coordinates[loop_vertex[source_loops]]
    normals = loop_normals[source_loops]
    out_uvs = uvs[source_loops] if uvs is not None else None
    triangles = loop_output[triangle_loops].astype(np.int32)
    return MeshArrays(positions, triangles, normals, out_uvs, slots)
