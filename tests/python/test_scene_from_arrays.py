"""A scene built from NumPy arrays renders exactly as the same scene written as a scene file:
through the module's load_scene, and through the celray program (byte-identical PNGs)."""
import json
import os
import unittest

import numpy as np

import celray
from celray_test_support import SOURCE_DIR, ScratchTestCase, column_major, run_celray, uv_sphere, write_ply

WIDTH, HEIGHT = 320, 240
EYE, TARGET, FOVY = (0.6, 1.6, 5.0), (0.0, 0.3, 0.0), 40.0
LIGHT = (2.5, 5.0, 6.0)


def rotation_y(degrees):
    a = np.radians(degrees)
    return np.array([[np.cos(a), 0, np.sin(a), 0], [0, 1, 0, 0], [-np.sin(a), 0, np.cos(a), 0], [0, 0, 0, 1]])


def translation(x, y, z):
    m = np.eye(4)
    m[:3, 3] = (x, y, z)
    return m


SPHERE_MATRIX = translation(-0.9, 0.4, 0.0) @ rotation_y(30.0) @ np.diag([0.8, 0.8, 0.8, 1.0])
TWO_TONE_MATRIX = translation(1.0, 0.3, 0.3) @ rotation_y(-20.0)
GROUND = (np.array([[-3, 0, -3], [3, 0, -3], [3, 0, 3], [-3, 0, 3]], dtype=np.float32) + np.float32([0, -0.6, 0]),
          np.array([[0, 2, 1], [0, 3, 2]], dtype=np.int32))
MATERIALS = [dict(diffuse=(0.8, 0.3, 0.2), ambient=(0.1, 0.05, 0.05), shininess=2.5),
             dict(diffuse=(0.25, 0.45, 0.85), ambient=(0.05, 0.06, 0.12), shininess=3.0),
             dict(diffuse=(0.55, 0.75, 0.2), ambient=(0.08, 0.1, 0.04), shininess=3.0),
             dict(diffuse=(0.75, 0.78, 0.66), ambient=(0.2, 0.2, 0.17), shininess=1.2)]


def material_json(m):
    return {"diffuseColor": list(m["diffuse"]), "ambientColor": list(m["ambient"]), "shininess": m["shininess"]}


class SceneFromArrays(ScratchTestCase):
    def setUp(self):
        super().setUp()
        self.sphere = uv_sphere(48, 24)
        positions, normals, _, triangles = uv_sphere(24, 12)
        # A second sphere whose upper half is slot 1: material slots from arrays and from PLY.
        self.slots = (positions[triangles].mean(axis=1)[:, 1] > 0).astype(np.int32)
        self.two_tone = (positions, triangles)

    def build_in_code(self):
        scene = celray.Scene(WIDTH, HEIGHT)
        scene.background = (0.82, 0.86, 0.92)
        scene.camera = celray.Camera(eye=EYE, target=TARGET, up=(0, 1, 0), fovy=FOVY, near=0.1, far=100)
        scene.light = celray.Light(position=LIGHT)
        positions, normals, uvs, triangles = self.sphere
        scene.add_object(positions, triangles, normals=normals, uvs=uvs, matrix=SPHERE_MATRIX,
                         material=celray.Material(**MATERIALS[0]), name="sphere")
        # float64 positions and int64 indices: converted as a scene file's numbers are.
        scene.add_object(self.two_tone[0].astype(np.float64), self.two_tone[1].astype(np.int64), matrix=TWO_TONE_MATRIX,
                         materials=[celray.Material(**MATERIALS[1]), celray.Material(**MATERIALS[2])],
                         material_slots=self.slots, name="two tone")
        scene.add_object(*GROUND, material=celray.Material(**MATERIALS[3]), name="ground")
        return scene

    def write_scene_file(self, shadows=False):
        positions, normals, _, triangles = self.sphere
        write_ply(self.path("sphere.ply"), positions, triangles, normals=normals)
        write_ply(self.path("two_tone.ply"), *self.two_tone, slots=self.slots)
        write_ply(self.path("ground.ply"), *GROUND)
        scene = {
            "image": {"width": WIDTH, "height": HEIGHT, "background": [0.82, 0.86, 0.92]},
            "camera": {"eye": list(EYE), "target": list(TARGET), "up": [0, 1, 0], "fovy": FOVY, "near": 0.1, "far": 100},
            "light": {"position": list(LIGHT) + [1]},
            "shadows": shadows,
            "objects": [
                {"mesh": "sphere.ply", "matrix": column_major(SPHERE_MATRIX), "material": material_json(MATERIALS[0])},
                {"mesh": "two_tone.ply", "matrix": column_major(TWO_TONE_MATRIX),
                 "materials": [material_json(MATERIALS[1]), material_json(MATERIALS[2])]},
                {"mesh": "ground.ply", "material": material_json(MATERIALS[3])},
            ],
        }
        with open(self.path("scene.json"), "w") as f:
            json.dump(scene, f)
        return self.path("scene.json")

    def test_arrays_equal_the_scene_file_in_the_module(self):
        ours = celray.render(self.build_in_code())
        theirs = celray.render(celray.load_scene(self.write_scene_file()))
        self.assertTrue(np.array_equal(ours, theirs), f"{int((ours != theirs).any(axis=-1).sum())} pixels differ")
        # Every object shows: both slot colours of the two-tone sphere are in the picture.
        self.assertGreater((ours[..., 3] == 1).mean(), 0.3)

    def test_arrays_equal_the_command_line_byte_for_byte(self):
        for shadows in (False, True):
            with self.subTest(shadows=shadows):
                scene = self.build_in_code()
                scene.shadows = shadows
                celray.write_image(celray.render(scene), self.path("ours.png"))
                cli = run_celray("render", self.write_scene_file(shadows), "-o", self.path("cli.png"))
                self.assertEqual(cli.returncode, 0, cli.stderr)
                a, b = celray.read_image(self.path("ours.png")), celray.read_image(self.path("cli.png"))
                self.assertTrue(np.array_equal(a, b), f"{int((a != b).any(axis=-1).sum())} pixels differ")
                with open(self.path("ours.png"), "rb") as f1, open(self.path("cli.png"), "rb") as f2:
                    self.assertEqual(f1.read(), f2.read())

    def test_objects_view(self):
        scene = self.build_in_code()
        self.assertEqual(len(scene.objects), 3)
        self.assertEqual([o.name for o in scene.objects], ["sphere", "two tone", "ground"])
        self.assertEqual(scene.objects[0].triangle_count, len(self.sphere[3]))
        self.assertEqual(scene.objects[0].vertex_count, len(self.sphere[0]))
        np.testing.assert_allclose(scene.objects[0].matrix, SPHERE_MATRIX, rtol=1e-6, atol=1e-7)
        self.assertEqual(len(scene.objects[1].materials), 2)
        self.assertAlmostEqual(scene.objects[1].materials[1].diffuse[1], 0.75, places=6)
        with self.assertRaises(AttributeError):
            scene.objects[0].name = "renamed"  # read-only
        with self.assertRaises(TypeError):
            scene.objects[0] = None  # a tuple

    def test_instances_render_as_copies(self):
        positions, normals, uvs, triangles = self.sphere
        copies, instances = self.build_in_code(), self.build_in_code()
        for k in range(3):
            m = translation(-1.5 + 1.5 * k, 1.6, -1.5)
            copies.add_object(positions, triangles, normals=normals, matrix=m, material=celray.Material(diffuse=(0.9, 0.8, 0.1)))
            instances.add_instance(0, matrix=m, material=celray.Material(diffuse=(0.9, 0.8, 0.1)))
        a, b = celray.render(copies), celray.render(instances)
        self.assertTrue(np.array_equal(a, b))
        # Without materials, an instance takes its mesh object's.
        instances.add_instance(1, matrix=translation(0, -2, 0))
        self.assertEqual(len(instances.objects[-1].materials), 2)

    def test_camera_from_matrices_equals_the_look_at_camera(self):
        scene = self.build_in_code()
        looked = celray.render(scene)
        camera = scene.camera
        scene.camera = celray.Camera.from_matrices(camera.view(), camera.projection(WIDTH, HEIGHT))
        self.assertTrue(scene.camera.from_host_matrices)
        self.assertTrue(np.array_equal(celray.render(scene), looked))

    def test_orthographic_camera(self):
        # type="orthographic": glm.ortho over `size` units high; its matrices render the same picture.
        scene = self.build_in_code()
        scene.camera = celray.Camera(eye=(0, 1, 4), target=(0, 0, 0), type="orthographic", size=3.0)
        self.assertEqual((scene.camera.type, scene.camera.size), ("orthographic", 3.0))
        self.assertIn("type='orthographic', size=3.0", repr(scene.camera))
        p = scene.camera.projection(WIDTH, HEIGHT)
        self.assertAlmostEqual(p[1, 1], 2.0 / 3.0, places=6)
        self.assertEqual(p[3, 3], 1.0)
        ortho = celray.render(scene)
        scene.camera = celray.Camera.from_matrices(scene.camera.view(), p)
        self.assertEqual(scene.camera.type, "orthographic")
        differing = np.mean(np.any(np.abs(celray.render(scene) - ortho) > 1.0 / 255.0, axis=-1))
        self.assertLess(differing, 0.01)  # the same picture up to the rays' rounding (unprojected there)
        with self.assertRaises(ValueError):
            celray.Camera(type="fisheye")

    def test_camera_matrices_in_the_column_vector_convention(self):
        # A point projected with numpy's P @ V @ [x, y, z, 1] lands where the sphere's centre is drawn.
        scene = celray.Scene(WIDTH, HEIGHT)
        camera = celray.Camera(eye=(0.3, 0.2, 5.0), target=(0.3, 0.2, 0.0), fovy=30)
        centre = np.array([1.0, 0.8, 0.0, 1.0])
        clip = camera.projection(WIDTH, HEIGHT) @ camera.view() @ centre
        x, y = (clip[0] / clip[3] + 1) / 2 * WIDTH, (1 - clip[1] / clip[3]) / 2 * HEIGHT
        positions, normals, _, triangles = uv_sphere(32, 16, radius=0.1, center=centre[:3])
        scene.add_object(positions, triangles, normals=normals)
        scene.camera = celray.Camera.from_matrices(camera.view(), camera.projection(WIDTH, HEIGHT))
        image = celray.render(scene)
        ys, xs = np.nonzero(image[..., 3] == 1)
        self.assertAlmostEqual(xs.mean() + 0.5, x, delta=0.5)
        self.assertAlmostEqual(ys.mean() + 0.5, y, delta=0.5)
        # The model matrix is column-vector too: moving the object by matrix moves it on screen.
        moved = celray.Scene(WIDTH, HEIGHT)
        moved.camera = scene.camera
        moved.add_object(positions, triangles, normals=normals, matrix=translation(-1.0, 0.0, 0.0))
        ys2, xs2 = np.nonzero(celray.render(moved)[..., 3] == 1)
        self.assertLess(xs2.mean(), xs.mean() - 10)

    def test_settings_round_trip(self):
        scene = self.build_in_code()
        scene.samples = 2
        scene.toon_preset = "point"
        self.assertEqual(scene.toon.lighting, "point")
        toon = scene.toon
        toon.band_threshold = 0.3
        scene.toon = toon
        self.assertAlmostEqual(scene.toon.band_threshold, 0.3, places=6)
        scene.lines = celray.LineStyle(width=3.0, kinds=["outline", "crease"])
        self.assertEqual(scene.lines.kinds, ["outline", "crease"])
        lined = celray.render(scene)
        # The styled strokes' keys: the width by depth and the taper change the drawn lines.
        styled = celray.LineStyle(width=3.0, kinds=["outline", "crease"])
        styled.far_width, styled.near_distance, styled.far_distance, styled.taper = 1.0, 4.0, 7.0, 20.0
        scene.lines = styled
        self.assertEqual((scene.lines.far_width, scene.lines.taper), (1.0, 20.0))
        self.assertFalse(np.array_equal(lined, celray.render(scene)))
        scene.lines = None
        self.assertIsNone(scene.lines)
        self.assertFalse(np.array_equal(lined, celray.render(scene)))
        self.assertIn("seed", celray.presets())


class MeshFiles(ScratchTestCase):
    BUNNY = os.path.join(SOURCE_DIR, "scenes", "meshes", "bunny.ply")

    def test_a_bare_mesh_file_renders_as_the_command_line_does(self):
        celray.write_image(celray.render(celray.load_scene(self.BUNNY, width=320, height=240)), self.path("ours.png"))
        cli = run_celray("render", self.BUNNY, "--size", "320x240", "-o", self.path("cli.png"))
        self.assertEqual(cli.returncode, 0, cli.stderr)
        self.assertTrue(np.array_equal(celray.read_image(self.path("ours.png")), celray.read_image(self.path("cli.png"))))

    def test_add_mesh_and_frame_follow_the_bare_mesh_rule(self):
        scene = celray.Scene(320, 240)
        index = scene.add_mesh(self.BUNNY, material=celray.Material(diffuse=(0.2, 0.6, 0.9)))
        self.assertEqual(scene.objects[index].name, self.BUNNY)
        scene.frame()
        framed = celray.load_scene(self.BUNNY, width=320, height=240).camera
        np.testing.assert_array_equal(scene.camera.eye, framed.eye)
        np.testing.assert_array_equal(scene.camera.target, framed.target)
        scene.frame("top")
        self.assertFalse(np.array_equal(scene.camera.eye, framed.eye))

    def test_texture_references(self):
        material = celray.Material(texture=self.path("wood.png"))
        self.assertEqual(material.texture.path, self.path("wood.png"))
        material.texture = celray.Texture("tiles.png", wrap_s="clamp", wrap_t="mirror")
        self.assertEqual((material.texture.wrap_s, material.texture.wrap_t), ("clamp", "mirror"))
        material.texture = None
        self.assertIsNone(material.texture)


if __name__ == "__main__":
    unittest.main()
