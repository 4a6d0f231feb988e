#!/usr/bin/python3
"""The C API from Python (ctypes): borrowed views and errors.

- A NumPy array made from demfem_particles_view aliases the library's memory:
  its address is the view's data pointer, and it equals, bit for bit, a copy
  from demfem_particles_get / _get_ids (fetched again after each step, since
  a view is valid only until the next call that changes the world).
- A failing call raises with the library's own message (demfem_world_last_error,
  or demfem_last_error before a world exists).

Run: /usr/bin/python3 views_test.py --lib build/capi/libdemfem.so
Uses the ctypes declarations of examples/python/host_coupling.py.
"""
import argparse
import ctypes
import os
import sys
import unittest

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.normpath(os.path.join(HERE, "..", "..", "examples", "python")))
import host_coupling as dm  # noqa: E402

LIB_PATH = dm.DEFAULT_LIB


def small_world(lib):
    """27 spheres of two sizes falling onto a floor, initialized (running)."""
    w = dm.World(lib)
    mat = dm.init(lib, dm.MaterialDef)
    mat.density, mat.youngs, mat.poisson = 2500.0, 1.0e7, 0.3
    part = dm.init(lib, dm.PartDef)
    part.material = w.add("demfem_material_add", mat)
    spheres = w.add("demfem_part_add", part)
    g = np.arange(3) * 0.025
    x = np.array([(a, b, 0.011 + c) for c in g for b in g for a in g])
    r = np.where(np.arange(len(x)) % 2 == 0, 0.01, 0.007)
    ids = np.arange(101, 101 + len(x), dtype=np.int64)[::-1].copy()  # not in row order
    w.call("demfem_particles_add", spheres, len(x), dm.dptr(x), dm.dptr(r), None, dm.iptr(ids))
    control = dm.init(lib, dm.ControlDef)
    control.gravity[:] = (0.0, 0.0, -9.81)
    w.call("demfem_control_set", ctypes.byref(control))
    wall = dm.init(lib, dm.WallDef)
    w.add("demfem_wall_add", wall)  # the default: the plane z = 0, normal +z
    w.call("demfem_world_initialize")
    return w, spheres


def raw_view(w, field, fe=False):
    v = dm.View()
    w.call("demfem_fe_nodes_view" if fe else "demfem_particles_view", field, ctypes.byref(v))
    return v


class Views(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.lib = dm.load(LIB_PATH)

    def setUp(self):
        self.w, self.part = small_world(self.lib)

    def tearDown(self):
        self.w.destroy()

    def check_field(self, field, components):
        v = raw_view(self.w, field)
        a = dm.as_numpy(v)
        n = self.w.particle_count()
        self.assertEqual(v.count, n)
        self.assertEqual(v.components, components)
        self.assertEqual(v.type, dm.TYPE_DOUBLE)
        self.assertEqual(a.shape, (n, components))
        # The array is the library's memory, not a copy.
        self.assertEqual(a.ctypes.data, v.data)
        self.assertEqual(a.strides, (v.stride_bytes, 8))
        self.assertFalse(a.flags.writeable)
        self.assertFalse(a.flags.owndata)
        # ... and holds what a copy holds, bit for bit.
        copy = self.w.particles_get(field, components)
        self.assertEqual(copy.shape, a.shape)
        self.assertTrue(np.array_equal(copy.view(np.uint64), np.ascontiguousarray(a).view(np.uint64)),
                        f"field {field}: the view and the copy differ")
        return a

    def test_position_and_radius_views_alias_the_library(self):
        before = self.check_field(dm.FIELD_POSITION, 3).copy()
        self.check_field(dm.FIELD_RADIUS, 1)
        # A step changes the world: the view is fetched again and still agrees.
        self.w.call("demfem_world_step", 50)
        after = self.check_field(dm.FIELD_POSITION, 3)
        self.check_field(dm.FIELD_RADIUS, 1)
        self.assertFalse(np.array_equal(np.sort(before[:, 2]), np.sort(after[:, 2])), "the spheres did not fall")

    def test_id_view_matches_get_ids(self):
        self.w.call("demfem_world_step", 10)
        v = raw_view(self.w, dm.FIELD_ID)
        self.assertEqual(v.type, dm.TYPE_INT64)
        self.assertEqual(v.components, 1)
        a = dm.as_numpy(v)
        self.assertEqual(a.dtype, np.int64)
        self.assertEqual(a.ctypes.data, v.data)
        n = self.w.particle_count()
        ids = np.empty(n, dtype=np.int64)
        self.w.call("demfem_particles_get_ids", 0, n, dm.iptr(ids))
        self.assertTrue(np.array_equal(a[:, 0], ids))
        self.assertEqual(sorted(ids.tolist()), list(range(101, 101 + n)))

    def test_strided_copy(self):
        n = self.w.particle_count()
        wide = np.full((n, 4), -1.0)
        self.w.call("demfem_particles_get", dm.FIELD_POSITION, 0, n, dm.dptr(wide), 4)
        a = self.w.particles_view(dm.FIELD_POSITION)
        self.assertTrue(np.array_equal(wide[:, :3], a))
        self.assertTrue(np.all(wide[:, 3] == -1.0), "a stride-4 copy wrote past the 3 components")


class Errors(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.lib = dm.load(LIB_PATH)

    def assert_raises_with_library_message(self, w, status, fn, *args):
        with self.assertRaises(dm.DemfemError) as cm:
            w.call(fn, *args)
        e = cm.exception
        self.assertEqual(e.status, status, str(e))
        self.assertTrue(e.message, "an empty error message")
        self.assertEqual(e.message, w.last_error())
        self.assertIn(e.message, str(e))
        return e.message

    def test_bad_calls_raise_with_the_message(self):
        w, part = small_world(self.lib)
        with w:
            n = w.particle_count()
            out = np.empty((n, 3))
            msg = self.assert_raises_with_library_message(w, dm.STATUS_INVALID_ARGUMENT, "demfem_particles_get",
                                                          dm.FIELD_POSITION, 0, n, dm.dptr(out), 2)
            self.assertIn("stride", msg)
            # A building call on a running world.
            mat = dm.init(self.lib, dm.MaterialDef)
            mat.density, mat.youngs = 1000.0, 1e6
            out_id = dm.c_id()
            self.assert_raises_with_library_message(w, dm.STATUS_WRONG_PHASE, "demfem_material_add",
                                                    ctypes.byref(mat), ctypes.byref(out_id))
            # A part id where a host surface id is expected.
            f = np.empty((4, 3))
            self.assert_raises_with_library_message(w, dm.STATUS_STALE_ID, "demfem_host_surface_forces",
                                                    part, 4, dm.dptr(f), None)
            # The thread's last error carries the same message.
            self.assertEqual(self.lib.demfem_last_error().decode(), w.last_error())

    def test_running_call_while_building(self):
        with dm.World(self.lib) as w:
            self.assert_raises_with_library_message(w, dm.STATUS_WRONG_PHASE, "demfem_world_step", 1)

    def test_errors_before_a_world(self):
        # A definition larger than the library's (a newer header) is refused.
        d = dm.MaterialDef()
        s = self.lib.demfem_material_def_init(ctypes.byref(d), ctypes.sizeof(d) + 8)
        self.assertEqual(s, dm.STATUS_INVALID_ARGUMENT)
        self.assertTrue(self.lib.demfem_last_error().decode())
        # A prefix (an older header) is accepted.
        self.assertEqual(self.lib.demfem_material_def_init(ctypes.byref(d), 16), dm.STATUS_OK)
        self.assertEqual(d.size, 16)
        s = self.lib.demfem_check_version(dm.ABI_VERSION + 1)
        self.assertEqual(s, dm.STATUS_VERSION_MISMATCH)
        self.assertIn(str(dm.ABI_VERSION + 1), self.lib.demfem_last_error().decode())
        self.assertEqual(self.lib.demfem_world_last_error(None), self.lib.demfem_last_error())
        self.assertEqual(self.lib.demfem_status_message(dm.STATUS_STALE_ID),
                         self.lib.demfem_status_message(10))
        self.assertEqual(self.lib.demfem_status_message(999), b"unknown status")


def main():
    global LIB_PATH
    ap = argparse.ArgumentParser()
    ap.add_argument("--lib", default=dm.DEFAULT_LIB)
    args, rest = ap.parse_known_args()
    LIB_PATH = args.lib
    unittest.main(argv=[sys.argv[0]] + rest, verbosity=2)


if __name__ == "__main__":
    main()
