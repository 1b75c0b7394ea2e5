"""The live viewport's code path, headless: the session view_update/view_draw use (viewport.py),
driven from a depsgraph_update_post handler as Blender drives view_update, with the camera's own
matrices as the view. Checks: the full pass equals an F12 render of the same view (the coarse pass
is that view at a quarter of the size each way), a moved object is refit with no mesh exported, an
edited mesh is rebuilt with only that mesh exported, a toon setting edit changes the next redraw,
and a worker-thread request (what view_draw starts) publishes its coarse and then its full frame."""

import os
import sys
import time

import bpy
import numpy as np

sys.path.insert(0, os.path.dirname(__file__))
import blender_support as support  # noqa: E402

support.use_module_path()
import celray  # noqa: E402
from celray_toon import engine, kept_scene, material_export, viewport  # noqa: E402

scene = bpy.context.scene
scene.render.engine = 'CELRAY'
scene.render.resolution_x, scene.render.resolution_y, scene.render.resolution_percentage = 240, 136, 100
bpy.ops.mesh.primitive_plane_add(size=8.0, location=(0.0, 0.0, -1.0))
cube = bpy.data.objects["Cube"]
settings = scene.celray
width, height = 240, 136

session = viewport.ViewportSession(celray, material_export.TextureWriter(
    support.temporary_path(""), celray.write_image, settings.color_output == 'RAW'))
synced = []


def on_update(_scene, depsgraph):
    """What view_update does: sync the kept scene with the depsgraph Blender hands over (the
    viewport's, not an F12's render depsgraph)."""
    if depsgraph.mode == 'RENDER':
        return
    view, projection = kept_scene.camera_view(depsgraph, width, height)
    synced.append((session.sync(depsgraph, settings, width, height, view, projection),
                   session.kept.exported_meshes))


def update_and_sync():
    synced.clear()
    bpy.context.view_layer.update()
    support.check(len(synced) >= 1, "no depsgraph update reached the handler")
    return synced[-1]


def viewport_frames(expected_update=None):
    """The passes of the camera's view; the BVH work the last sync left them is expected_update."""
    depsgraph = bpy.context.evaluated_depsgraph_get()
    view, projection = kept_scene.camera_view(depsgraph, width, height)
    frames = session.render_now(width, height, view, projection)
    if expected_update is not None:
        support.check(session.kept.last_update == expected_update,
                      f"the BVH did '{session.kept.last_update}', not '{expected_update}'")
    return frames


def as_render_result(image):
    """The frame as F12 writes it (alpha, colour output): engine.result_pixels, top-down."""
    pixels = engine.result_pixels(image, scene.render.film_transparent, settings.color_output)
    return pixels.reshape(image.shape)[::-1]


def check_equals_f12(frame, what):
    f12 = support.render_image(scene)
    ours = as_render_result(frame.image)
    support.check(ours.shape == f12.shape, f"{what}: viewport {ours.shape} vs F12 {f12.shape}")
    different = np.count_nonzero(np.any(ours != f12, axis=-1))
    support.check(different == 0, f"{what}: {different} pixels of the viewport's full pass differ from F12's")
    return f12


# The first sync builds; its frames: the coarse pass then the full one.
depsgraph = bpy.context.evaluated_depsgraph_get()
view, projection = kept_scene.camera_view(depsgraph, width, height)
support.check(session.sync(depsgraph, settings, width, height, view, projection) == "built", "first sync")
support.check(session.kept.exported_meshes == 2, f"first sync exported {session.kept.exported_meshes} meshes")
bpy.app.handlers.depsgraph_update_post.append(on_update)
support.check(session.kept.traced is None, "the BVH was built on Blender's thread, not left to the passes")
coarse, full = viewport_frames("built")
support.check(coarse.coarse and coarse.image.shape == (height // 4, width // 4, 4), f"coarse pass {coarse.image.shape}")
support.check(not full.coarse and full.image.shape == (height, width, 4), f"full pass {full.image.shape}")
f12 = check_equals_f12(full, "first frame")
support.check(engine.last_render_stats["update"] == "built", "F12 builds its own scene")
# The coarse pass is the same view: its covered share matches the full pass's.
share = lambda image: float(np.mean(np.any(np.abs(image[..., :3] - image[0, 0, :3]) > 1e-3, axis=-1)))
support.check(abs(share(coarse.image) - share(full.image)) < 0.05, "the coarse pass shows another view")

# A moved object: refit, nothing exported, and still F12's image.
cube.location.x += 0.6
kind, exported = update_and_sync()
support.check(kind == "refit", f"moving the cube gave '{kind}', not 'refit'")
support.check(exported == 0, f"moving the cube exported {exported} meshes")
_, moved = viewport_frames("refit")
support.check(np.count_nonzero(np.any(moved.image != full.image, axis=-1)) > 100, "the moved cube did not move")
check_equals_f12(moved, "after the move")

# An edited mesh: rebuilt, only that mesh exported.
cube.data.vertices[0].co.z += 0.5
cube.data.update()
kind, exported = update_and_sync()
support.check(kind == "rebuilt", f"editing the cube's mesh gave '{kind}', not 'rebuilt'")
support.check(exported == 1, f"editing the cube's mesh exported {exported} meshes, not 1")
_, edited = viewport_frames("rebuilt")
check_equals_f12(edited, "after the mesh edit")

# A toon-panel edit: the BVH kept, the next redraw different.
settings.toon_preset = 'seed' if settings.toon_preset != 'seed' else 'cel'
kind, exported = update_and_sync()
support.check(kind == "kept" and exported == 0, f"a toon edit gave '{kind}' with {exported} meshes exported")
_, restyled = viewport_frames("kept")
changed = np.count_nonzero(np.any(np.abs(restyled.image - edited.image) > 1e-3, axis=-1))
support.check(changed > 500, f"the toon edit changed only {changed} pixels of the next redraw")
check_equals_f12(restyled, "after the toon edit")

# The worker thread (view_draw's path): a new view publishes a coarse frame, then the full one.
published = []
session.on_frame = lambda: published.append(session.newest_frame())
turned = view.copy()
turned[:3, 3] += (0.3, 0.0, 0.0)
session.ask(width, height, turned, projection)
deadline = time.monotonic() + 120.0
while (not published or published[-1].coarse) and time.monotonic() < deadline:
    time.sleep(0.01)
support.check([f.coarse for f in published] == [True, False], f"worker published {[f.coarse for f in published]}")
support.check(session.error is None, f"worker error: {session.error}")
session.ask(width, height, turned, projection)  # the same view again: no new render
time.sleep(0.2)
support.check(len(published) == 2, "asking for the view already shown rendered again")
deadline = time.monotonic() + 10.0
while session.busy() and time.monotonic() < deadline:
    time.sleep(0.01)
support.check(not session.busy(), "the worker thread did not end once its view was shown")

# A sync while the worker renders: the pass is cancelled and the worker ends (it does not spin on
# the stale request); the next ask renders the new state.
session.ask(width, height, view, projection)
cube.location.y += 0.3
kind, _ = update_and_sync()
support.check(kind == "refit", f"moving the cube while the worker runs gave '{kind}'")
deadline = time.monotonic() + 30.0
while session.busy() and time.monotonic() < deadline:
    time.sleep(0.01)
support.check(not session.busy(), "the worker kept running on a request the sync made stale")
published.clear()
session.ask(width, height, view, projection)
deadline = time.monotonic() + 120.0
while (not published or published[-1].coarse) and time.monotonic() < deadline:
    time.sleep(0.01)
support.check(published and not published[-1].coarse and session.kept.last_update == "refit",
              "the ask after the sync did not render the refit scene")
session.stop()
bpy.app.handlers.depsgraph_update_post.remove(on_update)
print(f"viewport: full pass = F12 after build, move (refit), mesh edit (rebuilt), toon edit; "
      f"{session.frames_rendered} passes rendered")
