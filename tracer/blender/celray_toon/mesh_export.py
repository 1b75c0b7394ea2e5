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
    bits = np.ascontiguousarray(corner_data).view(np.int32)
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


def mesh_arrays(mesh):
    """The loop triangles of an evaluated mesh with split normals and the active UV map."""
    mesh.calc_normals_split()
    mesh.calc_loop_triangles()
    vertex_count = len(mesh.vertices)
    loop_count = len(mesh.loops)
    triangle_count = len(mesh.loop_triangles)

    coordinates = _get(mesh.vertices, "co", vertex_count, np.float32, 3)
    loop_vertex = _get(mesh.loops, "vertex_index", loop_count, np.int32)
    loop_normals = _get(mesh.loops, "normal", loop_count, np.float32, 3)
    triangle_loops = _get(mesh.loop_triangles, "loops", triangle_count, np.int32, 3)
    slots = _get(mesh.loop_triangles, "material_index", triangle_count, np.int32)

    uv_layer = mesh.uv_layers.active
    uvs = None
    corner_data = loop_normals
    if uv_layer is not None and loop_count:
        uvs = _get(uv_layer.data, "uv", loop_count, np.float32, 2)
        corner_data = np.concatenate([loop_normals, uvs], axis=1)

    if loop_count == 0:
        empty3 = np.zeros((0, 3), dtype=np.float32)
        return MeshArrays(empty3, np.zeros((0, 3), dtype=np.int32), empty3,
                          None if uvs is None else np.zeros((0, 2), np.float32), slots)

    loop_output, source_loops = _corner_indices(loop_vertex, corner_data)
    positions = coordinates[loop_vertex[source_loops]]
    normals = loop_normals[source_loops]
    out_uvs = uvs[source_loops] if uvs is not None else None
    triangles = loop_output[triangle_loops].astype(np.int32)
    return MeshArrays(positions, triangles, normals, out_uvs, slots)
