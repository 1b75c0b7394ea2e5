"""What a Python user gets wrong raises celray.Error (TypeError/ValueError where Python expects it)
with celray's one-line message, naming what it is about; nothing crashes."""
import json
import os
import unittest
import warnings

import numpy as np

import celray
from celray_test_support import SOURCE_DIR, ScratchTestCase

QUAD = (np.array([[-1, -1, 0], [1, -1, 0], [1, 1, 0], [-1, 1, 0]], dtype=np.float32), np.array([[0, 1, 2], [0, 2, 3]]))


class Errors(ScratchTestCase):
    def assertCelrayError(self, expected, call, *args, **kwargs):
        with self.assertRaises(celray.Error) as caught:
            call(*args, **kwargs)
        message = str(caught.exception)
        self.assertNotIn("\n", message)
        self.assertEqual(message, expected) if not expected.endswith("...") else self.assertTrue(
            message.startswith(expected[:-3]), message)
        return message

    def test_bad_shapes(self):
        scene = celray.Scene()
        positions, triangles = QUAD
        self.assertCelrayError("objects[0]: positions: expected an (N, 3) array, got shape (4, 2)", scene.add_object, positions[:, :2], triangles)
        self.assertCelrayError("objects[0]: positions: expected an (N, 3) array, got shape (12,)", scene.add_object, positions.ravel(), triangles)
        self.assertCelrayError("quad: triangles: expected an (M, 3) array, got shape (1, 6)", scene.add_object, positions, triangles.reshape(1, 6), name="quad")
        self.assertCelrayError("objects[0]: triangles: expected an (M, 3) array of integers, got dtype float64", scene.add_object, positions, triangles.astype(float))
        self.assertCelrayError("objects[0]: positions: expected an (N, 3) array of numbers, got dtype <U1", scene.add_object, [["a", "b", "c"]], triangles)
        self.assertCelrayError("objects[0]: normals: expected an (N, 3) array, got shape (4, 2)", scene.add_object, positions, triangles, normals=positions[:, :2])
        self.assertCelrayError("objects[0]: has 3 normals for 4 vertices...", scene.add_object, positions, triangles, normals=positions[:3])
        self.assertCelrayError("objects[0]: uvs: expected an (N, 2) array, got shape (4, 3)", scene.add_object, positions, triangles, uvs=positions)
        self.assertCelrayError("objects[0]: material_slots: expected an (M,) array, got shape (2, 1)", scene.add_object, positions, triangles, material_slots=[[0], [1]])
        self.assertCelrayError("objects[0]: matrix: expected a (4, 4) array, got shape (3, 3)", scene.add_object, positions, triangles, matrix=np.eye(3))
        self.assertCelrayError("objects[0]: triangles: value -1 at 1 is negative", scene.add_object, positions, [[0, 1, 2], [0, -1, 3]])
        self.assertCelrayError("objects[0]: triangle 1 references a vertex past the last (4 vertices)", scene.add_object, positions, [[0, 1, 2], [0, 2, 4]])
        self.assertCelrayError("Camera: eye: expected 3 numbers, got (1, 2)", celray.Camera, eye=(1, 2))
        self.assertEqual(len(scene.objects), 0)  # nothing half-added

    def test_light_intensity(self):
        self.assertEqual(celray.Light().intensity, 1.0)  # the seed's light
        light = celray.Light(type="point", position=(1, 2, 3), intensity=0.5)
        self.assertEqual(light.intensity, 0.5)
        light.intensity = 2.0
        self.assertEqual(light.intensity, 2.0)
        self.assertRaises(celray.Error, setattr, light, "intensity", -1.0)
        self.assertRaises(celray.Error, setattr, light, "intensity", float("nan"))
        self.assertEqual(light.intensity, 2.0)

    def test_nan_and_inf(self):
        scene = celray.Scene()
        positions, triangles = QUAD
        bad = positions.copy()
        bad[2, 1] = np.nan
        self.assertCelrayError("objects[0]: vertex 2 has a non-finite coordinate (NaN or inf)", scene.add_object, bad, triangles)
        self.assertCelrayError("objects[0]: matrix: values must be finite (row 0, column 3)", scene.add_object, positions, triangles,
                               matrix=[[1, 0, 0, np.inf], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]])
        self.assertCelrayError("Material: diffuse: values must be finite...", celray.Material, diffuse=(np.nan, 0, 0))
        self.assertCelrayError("scene: image: background: values must be finite...", setattr, scene, "background", (0, np.inf, 0))
        uvs = np.zeros((4, 2))
        uvs[1, 0] = np.nan
        self.assertCelrayError("objects[0]: vertex 1 has a non-finite texture coordinate (NaN or inf)", scene.add_object, positions, triangles, uvs=uvs)

    def test_missing_and_broken_files(self):
        missing = self.path("missing.json")
        self.assertCelrayError(missing + ": cannot open scene file (No such file or directory)", celray.load_scene, missing)
        with open(self.path("broken.json"), "w") as f:
            f.write('{"image": {"width": 64, "height": 48}, "objects": [{"mesh": "nope.ply"}], "colour": 1}')
        self.assertCelrayError(self.path("broken.json") + ": ...", celray.load_scene, self.path("broken.json"))
        with open(self.path("nomesh.json"), "w") as f:
            json.dump({"objects": [{"mesh": "nope.ply"}]}, f)
        message = self.assertCelrayError(self.path("nope.ply") + ": ...", celray.load_scene, self.path("nomesh.json"))
        self.assertIn("nope.ply", message)
        self.assertCelrayError(self.path("none.obj") + ": ...", celray.Scene().add_mesh, self.path("none.obj"))
        self.assertCelrayError(self.path("x.png") + ": ...", celray.read_image, self.path("x.png"))
        # Not regular files: refused at once rather than read for ever (/dev/zero) or blocking (a FIFO).
        os.mkfifo(self.path("fifo.exr"))
        for path in ("/dev/zero", self.path("fifo.exr")):
            for read in (celray.read_image, celray.read_passes):
                message = self.assertCelrayError(path + ": ...", read, path)
                self.assertIn("is not a regular file", message)

    def test_hostile_gltf(self):
        # An accessor whose byteOffset wraps the bounds check (2^64 - 36 + 36 = 0) once read memory
        # before the buffer, and took the host process (Blender) down with a segfault.
        import base64
        import struct
        data = struct.pack("<9f", 0, 0, 0, 1, 0, 0, 0, 1, 0)
        for offset, view_offset in ((2**64 - 36, 0), (2**64 - 4096, 0), (0, 2**64 - 36)):
            doc = {"asset": {"version": "2.0"},
                   "buffers": [{"byteLength": 36, "uri": "data:application/octet-stream;base64," + base64.b64encode(data).decode()}],
                   "bufferViews": [{"buffer": 0, "byteOffset": view_offset, "byteLength": 36}],
                   "accessors": [{"bufferView": 0, "byteOffset": offset, "componentType": 5126, "count": 3, "type": "VEC3"}],
                   "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
                   "nodes": [{"mesh": 0}], "scenes": [{"nodes": [0]}], "scene": 0}
            path = self.path("wrapped.gltf")
            with open(path, "w") as f:
                json.dump(doc, f)
            message = self.assertCelrayError(path + ": mesh 0 primitive 0: ...", celray.load_scene, path)
            self.assertTrue("accessor 0 needs 36 bytes" in message or "reaches past the end of buffer 0" in message, message)
            self.assertCelrayError(path + ": mesh 0 primitive 0: ...", celray.Scene().add_mesh, path)

    def test_writes(self):
        image = np.zeros((4, 5, 4), dtype=np.float32)
        self.assertCelrayError(self.path("no", "such", "folder.png") + ": ...", celray.write_image, image, self.path("no", "such", "folder.png"))
        self.assertCelrayError(self.path("a.unknownformat") + ": ...", celray.write_image, image, self.path("a.unknownformat"))
        self.assertCelrayError(self.path("a.png") + ": expected an image array of shape (height, width, 3 or 4), got shape (4, 5)",
                               celray.write_image, image[..., 0], self.path("a.png"))
        self.assertFalse(os.listdir(self.tmp))  # no temporary left behind
        celray.write_image(image[..., :3], self.path("rgb.png"))
        celray.write_image((image * 255).astype(np.uint8), self.path("bytes.png"))
        self.assertEqual(celray.read_image(self.path("rgb.png")).shape, (4, 5, 3))

    def test_invalid_scenes_at_render(self):
        self.assertCelrayError("scene: the scene has no objects", celray.render, celray.Scene())
        scene = celray.Scene(name="mine")
        scene.add_object(*QUAD)
        scene.add_object(*QUAD, materials=[celray.Material()], material_slots=[0, 3])
        self.assertCelrayError("mine: objects[1]...", celray.render, scene)
        scene = celray.Scene(name="mine")
        scene.add_object(*QUAD)
        scene.light = celray.Light(position=scene.camera.eye)
        self.assertCelrayError("mine: lights[0].position: is at the camera eye, which leaves the key light's direction undefined", celray.render, scene)
        self.assertCelrayError("Camera.from_matrices: camera: the view and projection matrices must be finite and invertible",
                               celray.Camera.from_matrices, np.zeros((4, 4)), np.eye(4))
        self.assertCelrayError("mine: image: ...", setattr, scene, "width", 0)
        self.assertCelrayError("mine: image: samples must be in 1..16, got 17", setattr, scene, "samples", 17)

    def test_argument_errors(self):
        scene = celray.Scene()
        scene.add_object(*QUAD)
        with self.assertRaises(ValueError):
            celray.render(scene, backend="cycles")
        with self.assertRaises(ValueError):
            celray.render(scene, threads=-1)
        with self.assertRaises(TypeError):
            celray.render(scene, cancel=42)
        with self.assertRaises(TypeError):
            celray.render(scene, progress="no")
        with self.assertRaises(TypeError):
            scene.add_object(*QUAD, material="red")
        self.assertCelrayError("objects[1]: give material or materials, not both", scene.add_object, *QUAD,
                               material=celray.Material(), materials=[celray.Material()])
        self.assertCelrayError("scene: toon: ...", setattr, scene, "toon_preset", "noir")
        self.assertCelrayError('LineStyle: lines.kinds: unknown line kind "edges" (known: outline, crease, depth, material, contour)', celray.LineStyle, kinds=["edges"])
        self.assertCelrayError("LineStyle: lines.width: ...", celray.LineStyle, width=1000)
        self.assertCelrayError("Camera: camera: ...", celray.Camera, eye=(0, 0, 0), target=(0, 0, 0))
        self.assertCelrayError("Camera: fovy: this camera was made from matrices...", setattr,
                               celray.Camera.from_matrices(np.eye(4), np.eye(4)), "fovy", 30)
        self.assertCelrayError("scene: add_instance: no object 5 (the scene has 1)", scene.add_instance, 5)
        self.assertTrue(issubclass(celray.Error, Exception))

    def test_setters_of_the_wrong_type_name_the_property(self):
        scene = celray.Scene()
        cases = [
            ("lines", "yes", "Scene.lines: expected a celray.LineStyle, True, False or None, got str 'yes'"),
            ("lines", 3.5, "Scene.lines: expected a celray.LineStyle, True, False or None, got float 3.5"),
            ("width", "640", "Scene.width: expected an int, got str '640'"),
            ("height", 2.5, "Scene.height: expected an int, got float 2.5"),
            ("samples", "4", "Scene.samples: expected an int, got str '4'"),
            ("shadows", "yes", "Scene.shadows: expected True or False, got str 'yes'"),
            ("toon_preset", 3, "Scene.toon_preset: expected a preset name (str), got int 3"),
            ("toon", "cel", "Scene.toon: expected a celray.Toon, got str 'cel'"),
            ("camera", (0, 0, 5), "Scene.camera: expected a celray.Camera, got tuple (0, 0, 5)"),
            ("light", [1, 2, 3], "Scene.light: expected a celray.Light, got list [1, 2, 3]"),
        ]
        for name, value, expected in cases:
            before = getattr(scene, name)
            with self.assertRaises(TypeError) as caught:
                setattr(scene, name, value)
            self.assertEqual(str(caught.exception), expected)
            self.assertNotIn("Unable to cast", str(caught.exception))
            self.assertEqual(repr(getattr(scene, name)), repr(before), name)  # unchanged
        long = "x" * 500
        with self.assertRaises(TypeError) as caught:
            scene.lines = long
        self.assertLess(len(str(caught.exception)), 140)
        # The right types still pass.
        scene.lines = True
        scene.width, scene.samples, scene.shadows = 320, 2, True
        self.assertEqual((scene.lines.width > 0, scene.width, scene.samples, scene.shadows), (True, 320, 2, True))

    def test_write_image_writes_the_formats_its_docstring_names(self):
        image = np.full((4, 5, 4), 0.5, dtype=np.float32)
        doc = celray.write_image.__doc__
        for ext in (".png", ".tif", ".jpg", ".exr", ".hdr"):
            self.assertIn(ext, doc)
            celray.write_image(image, self.path("a" + ext))
            self.assertTrue(os.path.getsize(self.path("a" + ext)) > 0, ext)
        self.assertNotIn(".pfm", doc)

    def test_an_empty_aovs_list(self):
        # In Python the empty selection is every pass (scene.aovs reads [] then), so it round-trips;
        # a scene file refuses "aovs": [] (tests/cli/hostile_values_test.cpp).
        scene = celray.Scene()
        scene.aovs = ["Z"]
        scene.aovs = []
        self.assertEqual(scene.aovs, [])
        scene.aovs = scene.aovs
        path = self.path("s.json")
        with open(path, "w") as f:
            cube = os.path.join(SOURCE_DIR, "scenes", "meshes", "cube.ply")
            json.dump({"image": {"aovs": []}, "objects": [{"mesh": cube}]}, f)
        self.assertCelrayError(path + ": image.aovs: empty list; leave the key out for every pass", celray.load_scene, path)

    def test_repairs_are_warnings(self):
        scene = celray.Scene()
        positions = np.array([[-1, -1, 0], [1, -1, 0], [1, 1, 0], [2, 2, 0]], dtype=np.float32)
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            scene.add_object(positions, [[0, 1, 2], [0, 2, 3]])  # the second is a line: zero area
        self.assertEqual(len(caught), 1)
        self.assertTrue(issubclass(caught[0].category, celray.Warning))
        self.assertTrue(str(caught[0].message).startswith("objects[0]: "), str(caught[0].message))
        self.assertEqual(scene.objects[0].triangle_count, 1)
        with warnings.catch_warnings():
            warnings.simplefilter("error")
            with self.assertRaises(celray.Warning):
                scene.add_object(positions, [[0, 1, 2], [0, 2, 3]])


if __name__ == "__main__":
    unittest.main()
