#!/usr/bin/python3
"""A host FE program in Python driving demfem through its C API (ctypes).

The same model as examples/c/host_coupling.c: a bed of spheres settles under
gravity in a box of rigid walls, then a rigid plate -- a host surface of
quads whose motion this program owns -- is pushed down into it at constant
speed through the push cycle of docs/capi.md:

    demfem_host_surface_set_state(x(t+H), v(t+H))
    demfem_world_advance(H)          (demfem sub-cycles its own steps)
    demfem_host_surface_forces(f)    (the mean force the spheres put on each node)

The plate is driven kinematically (a host would add f to its external force
vector); the program prints the plate's displacement against the total
contact force and saves the force-displacement curve as a PNG.

Run:  /usr/bin/python3 host_coupling.py [--lib PATH/libdemfem.so] [--out host_coupling.png]

The ctypes declarations below mirror capi/include/demfem/demfem.h field by
field; the module is also imported by tests/python/views_test.py.
"""
import argparse
import ctypes
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
DEFAULT_LIB = os.path.normpath(os.path.join(HERE, "..", "..", "build", "capi", "libdemfem.so"))

# The DEMFEM_ABI_VERSION of the header these declarations mirror.
ABI_VERSION = 1

# ---------------------------------------------------------------------------
# demfem.h, by hand
# ---------------------------------------------------------------------------

c_status = ctypes.c_int32
c_id = ctypes.c_uint64
c_double_p = ctypes.POINTER(ctypes.c_double)
c_int64_p = ctypes.POINTER(ctypes.c_int64)

STATUS_OK = 0
STATUS_NAMES = ["OK", "INVALID_INPUT", "NON_FINITE_STATE", "TOO_SMALL_PERIODIC_BOX", "IO_ERROR", "LOCKED",
                "OUT_OF_MEMORY", "INVERTED_ELEMENT", "INVALID_ARGUMENT", "WRONG_PHASE", "STALE_ID",
                "CALLBACK_FAILED", "VERSION_MISMATCH", "INTERNAL_ERROR"]
for _code, _name in enumerate(STATUS_NAMES):
    globals()["STATUS_" + _name] = _code

BROAD_PHASE_TREE, BROAD_PHASE_GRID = 0, 1
NORMAL_LINEAR, NORMAL_HERTZ = 0, 1
FE_ELASTIC, FE_RIGID = 1, 20
SHELL_BELYTSCHKO_TSAY, SHELL_MEMBRANE = 2, 5
MOTION_VELOCITY, MOTION_ACCELERATION, MOTION_DISPLACEMENT = 0, 1, 2

FIELD_ID, FIELD_POSITION, FIELD_VELOCITY, FIELD_ANGULAR_VELOCITY, FIELD_FORCE, FIELD_RADIUS, FIELD_MASS = range(7)
TYPE_DOUBLE, TYPE_INT64 = 0, 1


class WorldDef(ctypes.Structure):
    _fields_ = [("size", ctypes.c_int64),
                ("surface_broad_phase", ctypes.c_int32),
                ("reserved", ctypes.c_int32)]


class MaterialDef(ctypes.Structure):
    _fields_ = [("size", ctypes.c_int64),
                ("id", ctypes.c_int64),
                ("density", ctypes.c_double),
                ("youngs", ctypes.c_double),
                ("poisson", ctypes.c_double)]


class PartDef(ctypes.Structure):
    _fields_ = [("size", ctypes.c_int64),
                ("id", ctypes.c_int64),
                ("material", c_id)]


class ContactDef(ctypes.Structure):
    _fields_ = [("size", ctypes.c_int64),
                ("normal_law", ctypes.c_int32),
                ("reserved", ctypes.c_int32),
                ("ndamp", ctypes.c_double),
                ("tdamp", ctypes.c_double),
                ("fric", ctypes.c_double),
                ("fricr", ctypes.c_double),
                ("frict", ctypes.c_double),
                ("normk", ctypes.c_double),
                ("sheark", ctypes.c_double),
                ("cor", ctypes.c_double),
                ("capillary", ctypes.c_int32),
                ("reserved2", ctypes.c_int32),
                ("gamma", ctypes.c_double),
                ("capvol", ctypes.c_double),
                ("capang", ctypes.c_double)]


class ControlDef(ctypes.Structure):
    _fields_ = [("size", ctypes.c_int64),
                ("end_time", ctypes.c_double),
                ("dtinit", ctypes.c_double),
                ("tssfac", ctypes.c_double),
                ("glstat_dt", ctypes.c_double),
                ("d3plot_dt", ctypes.c_double),
                ("gravity", ctypes.c_double * 3)]


class DomainDef(ctypes.Structure):
    _fields_ = [("size", ctypes.c_int64),
                ("lo", ctypes.c_double * 3),
                ("hi", ctypes.c_double * 3),
                ("periodic", ctypes.c_int32 * 3),
                ("reserved", ctypes.c_int32)]


class WallDef(ctypes.Structure):
    _fields_ = [("size", ctypes.c_int64),
                ("point", ctypes.c_double * 3),
                ("normal", ctypes.c_double * 3),
                ("fric", ctypes.c_double)]


class FePartDef(ctypes.Structure):
    _fields_ = [("size", ctypes.c_int64),
                ("id", ctypes.c_int64),
                ("material", ctypes.c_int32),
                ("formulation", ctypes.c_int32),
                ("density", ctypes.c_double),
                ("youngs", ctypes.c_double),
                ("poisson", ctypes.c_double),
                ("thickness", ctypes.c_double),
                ("nip", ctypes.c_int32),
                ("reserved", ctypes.c_int32)]


class FeMotionDef(ctypes.Structure):
    _fields_ = [("size", ctypes.c_int64),
                ("node_id", ctypes.c_int64),
                ("part", c_id),
                ("dof", ctypes.c_int32),
                ("vad", ctypes.c_int32),
                ("curve", c_id),
                ("scale", ctypes.c_double),
                ("birth", ctypes.c_double),
                ("death", ctypes.c_double)]


class CouplingDef(ctypes.Structure):
    _fields_ = [("size", ctypes.c_int64),
                ("spheres", c_id),
                ("surface", c_id),
                ("frics", ctypes.c_double),
                ("fricd", ctypes.c_double),
                ("damp", ctypes.c_double),
                ("sfp", ctypes.c_double),
                ("sft", ctypes.c_double),
                ("birth", ctypes.c_double),
                ("death", ctypes.c_double),
                ("belt_velocity", c_id * 3),
                ("bsort", ctypes.c_int32),
                ("reserved", ctypes.c_int32)]


class HostSurfaceDef(ctypes.Structure):
    _fields_ = [("size", ctypes.c_int64),
                ("spheres", c_id),
                ("node_count", ctypes.c_int64),
                ("positions", c_double_p),
                ("element_count", ctypes.c_int64),
                ("nodes_per_element", ctypes.c_int32),
                ("bsort", ctypes.c_int32),
                ("connectivity", c_int64_p),
                ("thickness", ctypes.c_double),
                ("youngs", ctypes.c_double),
                ("poisson", ctypes.c_double),
                ("frics", ctypes.c_double),
                ("fricd", ctypes.c_double),
                ("damp", ctypes.c_double),
                ("sfp", ctypes.c_double),
                ("sft", ctypes.c_double),
                ("belt_velocity", c_id * 3)]


class Stats(ctypes.Structure):
    _fields_ = [("size", ctypes.c_int64),
                ("time", ctypes.c_double),
                ("steps", ctypes.c_int64),
                ("particles", ctypes.c_int64),
                ("contacts", ctypes.c_int64),
                ("wall_contacts", ctypes.c_int64),
                ("surface_contacts", ctypes.c_int64),
                ("removed", ctypes.c_int64),
                ("kinetic_energy", ctypes.c_double),
                ("rotational_energy", ctypes.c_double),
                ("elastic_energy", ctypes.c_double),
                ("fe_internal_energy", ctypes.c_double),
                ("fe_kinetic_energy", ctypes.c_double),
                ("fe_external_work", ctypes.c_double)]


class View(ctypes.Structure):
    _fields_ = [("data", ctypes.c_void_p),
                ("count", ctypes.c_int64),
                ("stride_bytes", ctypes.c_int64),
                ("components", ctypes.c_int32),
                ("type", ctypes.c_int32)]


HostCallback = ctypes.CFUNCTYPE(c_status, ctypes.c_void_p, c_id, ctypes.c_double, ctypes.c_double, ctypes.c_int64,
                                c_double_p, c_double_p, c_double_p)

W = ctypes.c_void_p  # demfem_world*
P = ctypes.POINTER

# name: (restype, argtypes)
PROTOTYPES = {
    "demfem_status_message": (ctypes.c_char_p, [c_status]),
    "demfem_last_error": (ctypes.c_char_p, []),
    "demfem_version": (ctypes.c_char_p, []),
    "demfem_abi_version": (ctypes.c_int32, []),
    "demfem_check_version": (c_status, [ctypes.c_int32]),
    "demfem_world_def_init": (c_status, [P(WorldDef), ctypes.c_int64]),
    "demfem_world_create": (c_status, [P(WorldDef), P(W)]),
    "demfem_world_destroy": (c_status, [W]),
    "demfem_world_last_error": (ctypes.c_char_p, [W]),
    "demfem_world_load_deck": (c_status, [W, ctypes.c_char_p]),
    "demfem_world_load_deck_text": (c_status, [W, ctypes.c_char_p, ctypes.c_char_p]),
    "demfem_material_def_init": (c_status, [P(MaterialDef), ctypes.c_int64]),
    "demfem_material_add": (c_status, [W, P(MaterialDef), P(c_id)]),
    "demfem_part_find": (c_status, [W, ctypes.c_int64, P(c_id)]),
    "demfem_part_def_init": (c_status, [P(PartDef), ctypes.c_int64]),
    "demfem_part_add": (c_status, [W, P(PartDef), P(c_id)]),
    "demfem_particles_add": (c_status, [W, c_id, ctypes.c_int64, c_double_p, c_double_p, c_double_p, c_int64_p]),
    "demfem_contact_def_init": (c_status, [P(ContactDef), ctypes.c_int64]),
    "demfem_contact_set": (c_status, [W, P(ContactDef)]),
    "demfem_control_def_init": (c_status, [P(ControlDef), ctypes.c_int64]),
    "demfem_control_set": (c_status, [W, P(ControlDef)]),
    "demfem_body_load_add": (c_status, [W, ctypes.c_int32, c_id, ctypes.c_double]),
    "demfem_domain_def_init": (c_status, [P(DomainDef), ctypes.c_int64]),
    "demfem_domain_set": (c_status, [W, P(DomainDef)]),
    "demfem_wall_def_init": (c_status, [P(WallDef), ctypes.c_int64]),
    "demfem_wall_add": (c_status, [W, P(WallDef), P(c_id)]),
    "demfem_curve_add": (c_status, [W, ctypes.c_int64, c_double_p, c_double_p, P(c_id)]),
    "demfem_fe_part_def_init": (c_status, [P(FePartDef), ctypes.c_int64]),
    "demfem_fe_part_add": (c_status, [W, P(FePartDef), P(c_id)]),
    "demfem_fe_nodes_add": (c_status, [W, ctypes.c_int64, c_int64_p, c_double_p, c_double_p]),
    "demfem_fe_shells_add": (c_status, [W, c_id, ctypes.c_int64, c_int64_p, c_int64_p]),
    "demfem_fe_spc_add": (c_status, [W, ctypes.c_int64, c_int64_p, ctypes.c_int32]),
    "demfem_fe_load_add": (c_status, [W, ctypes.c_int64, ctypes.c_int32, c_id, ctypes.c_double]),
    "demfem_fe_motion_def_init": (c_status, [P(FeMotionDef), ctypes.c_int64]),
    "demfem_fe_motion_add": (c_status, [W, P(FeMotionDef)]),
    "demfem_coupling_def_init": (c_status, [P(CouplingDef), ctypes.c_int64]),
    "demfem_coupling_add": (c_status, [W, P(CouplingDef), P(c_id)]),
    "demfem_host_surface_def_init": (c_status, [P(HostSurfaceDef), ctypes.c_int64]),
    "demfem_host_surface_add": (c_status, [W, P(HostSurfaceDef), P(c_id)]),
    "demfem_world_initialize": (c_status, [W]),
    "demfem_world_step": (c_status, [W, ctypes.c_int64]),
    "demfem_world_step_to": (c_status, [W, ctypes.c_double, P(ctypes.c_int64)]),
    "demfem_world_run": (c_status, [W, ctypes.c_char_p]),
    "demfem_world_time": (c_status, [W, P(ctypes.c_double)]),
    "demfem_world_time_step": (c_status, [W, P(ctypes.c_double)]),
    "demfem_world_steps": (c_status, [W, P(ctypes.c_int64)]),
    "demfem_world_stats": (c_status, [W, P(Stats)]),
    "demfem_host_surface_set_state": (c_status, [W, c_id, ctypes.c_int64, c_double_p, c_double_p]),
    "demfem_world_advance": (c_status, [W, ctypes.c_double, P(ctypes.c_int64)]),
    "demfem_host_surface_forces": (c_status, [W, c_id, ctypes.c_int64, c_double_p, c_double_p]),
    "demfem_world_set_host_callback": (c_status, [W, HostCallback, ctypes.c_void_p]),
    "demfem_particle_count": (c_status, [W, P(ctypes.c_int64)]),
    "demfem_particles_get": (c_status, [W, ctypes.c_int32, ctypes.c_int64, ctypes.c_int64, c_double_p,
                                        ctypes.c_int64]),
    "demfem_particles_get_ids": (c_status, [W, ctypes.c_int64, ctypes.c_int64, c_int64_p]),
    "demfem_particles_set": (c_status, [W, ctypes.c_int32, ctypes.c_int64, ctypes.c_int64, c_double_p,
                                        ctypes.c_int64]),
    "demfem_particles_view": (c_status, [W, ctypes.c_int32, P(View)]),
    "demfem_fe_node_count": (c_status, [W, P(ctypes.c_int64)]),
    "demfem_fe_nodes_get": (c_status, [W, ctypes.c_int32, ctypes.c_int64, ctypes.c_int64, c_double_p,
                                       ctypes.c_int64]),
    "demfem_fe_nodes_get_ids": (c_status, [W, ctypes.c_int64, ctypes.c_int64, c_int64_p]),
    "demfem_fe_nodes_view": (c_status, [W, ctypes.c_int32, P(View)]),
    "demfem_output_open": (c_status, [W, ctypes.c_char_p]),
    "demfem_output_write": (c_status, [W]),
    "demfem_output_close": (c_status, [W]),
}


class DemfemError(RuntimeError):
    """A call returned a status other than DEMFEM_STATUS_OK: function, status
    (the code) and message (the library's, which names the function)."""

    def __init__(self, function, status, message):
        name = STATUS_NAMES[status] if 0 <= status < len(STATUS_NAMES) else str(status)
        where = "" if message.startswith(function + ":") else function + ": "
        super().__init__(f"DEMFEM_STATUS_{name}: {where}{message}")
        self.function, self.status, self.message = function, status, message


def load(path=DEFAULT_LIB):
    """Loads libdemfem.so, declares every prototype and checks the ABI version."""
    if not os.path.exists(path):
        raise FileNotFoundError(f"{path}: no libdemfem.so there (build it, or give --lib)")
    lib = ctypes.CDLL(path)
    for name, (restype, argtypes) in PROTOTYPES.items():
        fn = getattr(lib, name)
        fn.restype, fn.argtypes = restype, argtypes
    status = lib.demfem_check_version(ABI_VERSION)
    if status != STATUS_OK:
        raise DemfemError("demfem_check_version", status, lib.demfem_last_error().decode())
    return lib


def init(lib, struct_type):
    """A definition struct filled by its *_init(def, sizeof def): the C *_default()."""
    init_name = {WorldDef: "demfem_world_def_init", MaterialDef: "demfem_material_def_init",
                 PartDef: "demfem_part_def_init", ContactDef: "demfem_contact_def_init",
                 ControlDef: "demfem_control_def_init", DomainDef: "demfem_domain_def_init",
                 WallDef: "demfem_wall_def_init", FeMotionDef: "demfem_fe_motion_def_init",
                 FePartDef: "demfem_fe_part_def_init", CouplingDef: "demfem_coupling_def_init",
                 HostSurfaceDef: "demfem_host_surface_def_init"}[struct_type]
    d = struct_type()
    status = getattr(lib, init_name)(ctypes.byref(d), ctypes.sizeof(d))
    if status != STATUS_OK:
        raise DemfemError(init_name, status, lib.demfem_last_error().decode())
    return d


def dptr(a):
    """The data pointer of a C-contiguous float64 array (None for None)."""
    if a is None:
        return None
    assert a.dtype == np.float64 and a.flags.c_contiguous
    return a.ctypes.data_as(c_double_p)


def iptr(a):
    if a is None:
        return None
    assert a.dtype == np.int64 and a.flags.c_contiguous
    return a.ctypes.data_as(c_int64_p)


class World:
    """A demfem_world*: every call through call(), which raises DemfemError with
    demfem_world_last_error() on a non-OK status."""

    def __init__(self, lib, world_def=None):
        self.lib = lib
        self.handle = W()
        status = lib.demfem_world_create(ctypes.byref(world_def) if world_def is not None else None,
                                         ctypes.byref(self.handle))
        if status != STATUS_OK:  # no world yet: the thread's last error
            raise DemfemError("demfem_world_create", status, lib.demfem_last_error().decode())

    def call(self, name, *args):
        status = getattr(self.lib, name)(self.handle, *args)
        if status != STATUS_OK:
            raise DemfemError(name, status, self.last_error())

    def last_error(self):
        return self.lib.demfem_world_last_error(self.handle).decode()

    def destroy(self):
        if self.handle:
            self.lib.demfem_world_destroy(self.handle)
            self.handle = W()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.destroy()

    # -- small conveniences over call() --
    def add(self, name, definition):
        """demfem_X_add(world, &def, &id) -> id."""
        out = c_id()
        self.call(name, ctypes.byref(definition), ctypes.byref(out))
        return out.value

    def time(self):
        t = ctypes.c_double()
        self.call("demfem_world_time", ctypes.byref(t))
        return t.value

    def time_step(self):
        dt = ctypes.c_double()
        self.call("demfem_world_time_step", ctypes.byref(dt))
        return dt.value

    def particle_count(self):
        n = ctypes.c_int64()
        self.call("demfem_particle_count", ctypes.byref(n))
        return n.value

    def stats(self):
        s = Stats()
        s.size = ctypes.sizeof(s)
        self.call("demfem_world_stats", ctypes.byref(s))
        return s

    def particles_get(self, field, components=3):
        """A copy of a double field, shape (count, components), in the local order."""
        n = self.particle_count()
        out = np.empty((n, components))
        self.call("demfem_particles_get", field, 0, n, dptr(out), components)
        return out

    def particles_view(self, field):
        """A borrowed, read-only numpy view of a field: no copy, the library's
        memory. Valid only until the next call that changes the world (a step,
        an advance, a set, a destroy): fetch it again after one."""
        v = View()
        self.call("demfem_particles_view", field, ctypes.byref(v))
        return as_numpy(v)


def as_numpy(v):
    """A demfem_view as a numpy array of shape (count, components) on the
    view's own memory, rows stride_bytes apart (numpy.ctypeslib.as_array on
    the data pointer, then the view's stride)."""
    ctype, size = (ctypes.c_double, 8) if v.type == TYPE_DOUBLE else (ctypes.c_int64, 8)
    if v.count == 0:
        return np.empty((0, v.components), dtype=np.float64 if v.type == TYPE_DOUBLE else np.int64)
    if v.stride_bytes % size != 0 or v.stride_bytes < v.components * size:
        raise ValueError(f"a view stride of {v.stride_bytes} bytes")
    # The elements the rows span, from the first row's first to the last row's last.
    span = ((v.count - 1) * v.stride_bytes + v.components * size) // size
    flat = np.ctypeslib.as_array(ctypes.cast(v.data, ctypes.POINTER(ctype)), shape=(span,))
    a = np.lib.stride_tricks.as_strided(flat, shape=(v.count, v.components), strides=(v.stride_bytes, size))
    a.flags.writeable = False  # the library's memory: write through demfem_particles_set
    return a


# ---------------------------------------------------------------------------
# The model: the numbers of examples/c/host_coupling.c
# ---------------------------------------------------------------------------

# SI units. 10 x 10 x 4 glass beads in a square box of five planar walls.
NX, NY, NZ = 10, 10, 4
SPHERES = NX * NY * NZ
RADIUS = 0.002         # m (each sphere within +-2.5 %)
BOX = 0.044            # the box's side, m
SETTLE_TIME = 0.15     # s: the bed comes to rest before the plate moves
# The host's plate: PLATE_N x PLATE_N nodes, (PLATE_N - 1)^2 quads.
PLATE_N = 5
PLATE_NODES = PLATE_N * PLATE_N
PLATE_SIDE = 0.036     # m, centred over the box
PLATE_SPEED = 0.05     # m/s, downward
PUSH_DEPTH = 0.003     # m below first contact
HOST_STEP_IN_DT = 5.5  # the host's step in demfem steps: demfem sub-cycles 6


def jitter(state):
    """The C example's reproducible jitter in [-0.5, 0.5]: (new state, value)."""
    state = (state * 1103515245 + 12345) & 0xFFFFFFFF
    return state, ((state >> 8) & 0xFFFF) / 65535.0 - 0.5


def build(lib):
    """The world, initialized: returns (world, plate id, plate node positions at the start)."""
    world = World(lib)
    try:
        mat = init(lib, MaterialDef)
        mat.density, mat.youngs, mat.poisson = 2500.0, 1.0e8, 0.25
        part = init(lib, PartDef)
        part.material = world.add("demfem_material_add", mat)
        spheres = world.add("demfem_part_add", part)

        x = np.empty((SPHERES, 3))
        r = np.empty(SPHERES)
        seed = 12345
        pitch = BOX / NX
        i = 0
        for k in range(NZ):
            for j in range(NY):
                for m in range(NX):
                    seed, a = jitter(seed)
                    x[i, 0] = (m + 0.5) * pitch + 0.1 * RADIUS * a
                    seed, a = jitter(seed)
                    x[i, 1] = (j + 0.5) * pitch + 0.1 * RADIUS * a
                    x[i, 2] = RADIUS + k * 2.2 * RADIUS
                    seed, a = jitter(seed)
                    r[i] = RADIUS * (1.0 + 0.05 * a)
                    i += 1
        world.call("demfem_particles_add", spheres, SPHERES, dptr(x), dptr(r), None, None)

        contact = init(lib, ContactDef)
        contact.ndamp, contact.tdamp, contact.fric = 0.3, 0.3, 0.4
        world.call("demfem_contact_set", ctypes.byref(contact))

        control = init(lib, ControlDef)
        control.gravity[:] = (0.0, 0.0, -9.81)
        world.call("demfem_control_set", ctypes.byref(control))

        # The floor and four sides; the spheres are on the normal's side.
        for point, normal in (((0, 0, 0), (0, 0, 1)), ((0, 0, 0), (1, 0, 0)), ((BOX, 0, 0), (-1, 0, 0)),
                              ((0, 0, 0), (0, 1, 0)), ((0, BOX, 0), (0, -1, 0))):
            wall = init(lib, WallDef)
            wall.point[:], wall.normal[:] = point, normal
            wall.fric = 0.4
            world.add("demfem_wall_add", wall)

        # The plate above the bed.
        nodes, quads = plate_mesh(2.0 * RADIUS + (NZ - 1) * 2.2 * RADIUS + 0.5 * RADIUS)
        host = init(lib, HostSurfaceDef)
        host.node_count = PLATE_NODES
        host.positions = dptr(nodes)
        host.element_count = len(quads)
        host.nodes_per_element = 4
        host.connectivity = iptr(quads)
        host.frics, host.damp = 0.4, 0.3
        plate = world.add("demfem_host_surface_add", host)  # copies nodes and quads

        world.call("demfem_world_initialize")
        return world, plate, nodes
    except BaseException:
        world.destroy()
        raise


def plate_mesh(z):
    """PLATE_N x PLATE_N nodes at height z, centred over the box; the quads
    counter-clockwise seen from above, as 0-based rows of the nodes."""
    nodes = np.empty((PLATE_NODES, 3))
    for j in range(PLATE_N):
        for i in range(PLATE_N):
            n = j * PLATE_N + i
            nodes[n] = (0.5 * (BOX - PLATE_SIDE) + PLATE_SIDE * i / (PLATE_N - 1),
                        0.5 * (BOX - PLATE_SIDE) + PLATE_SIDE * j / (PLATE_N - 1), z)
    quads = np.array([(n0, n0 + 1, n0 + 1 + PLATE_N, n0 + PLATE_N)
                      for n0 in (j * PLATE_N + i for j in range(PLATE_N - 1) for i in range(PLATE_N - 1))],
                     dtype=np.int64)
    return nodes, quads


def push(world, plate, nodes0, verbose=True):
    """Settles the bed with the plate held still, then pushes the plate down
    at PLATE_SPEED through the push cycle until PUSH_DEPTH past first contact.
    Returns (displacement [m], total contact force on the plate along +z [N])
    of every host step, and the displacement of first contact."""
    dt = world.time_step()  # the stable step, before any advance
    host_dt = HOST_STEP_IN_DT * dt
    world.call("demfem_world_step_to", SETTLE_TIME, None)

    # The settled bed's top, read through borrowed views (no copy). They are
    # valid until the next call that changes the world, so they are used now.
    x = world.particles_view(FIELD_POSITION)
    r = world.particles_view(FIELD_RADIUS)
    top = float((x[:, 2] + r[:, 0]).max())
    z_start = float(nodes0[0, 2])
    if verbose:
        print(f"# demfem {world.lib.demfem_version().decode()}, {world.particle_count()} spheres, "
              f"host step {host_dt:.3e} s (demfem step {dt:.3e} s)")
        print(f"# bed settled: top at z = {1e3 * top:.4f} mm, plate at {1e3 * z_start:.4f} mm")
        print("# displacement_mm force_N substeps")

    pos = nodes0.copy()
    vel = np.zeros_like(pos)
    vel[:, 2] = -PLATE_SPEED
    forces = np.zeros_like(pos)
    substeps = ctypes.c_int64()
    n = len(pos)
    disp, fz = [], []
    displacement, force, touch = 0.0, 0.0, -1.0
    step = 0
    while touch < 0.0 or displacement < touch + PUSH_DEPTH:
        displacement = PLATE_SPEED * host_dt * float(step + 1)
        if displacement > z_start:
            raise RuntimeError("the plate reached the floor without touching a sphere")
        pos[:, 2] = z_start - displacement                   # x(t + H); v(t + H) = -speed
        world.call("demfem_host_surface_set_state", plate, n, dptr(pos), dptr(vel))
        world.call("demfem_world_advance", host_dt, ctypes.byref(substeps))
        world.call("demfem_host_surface_forces", plate, n, dptr(forces), None)
        # The force the spheres put on each node, global axes, N: a host would
        # add it to its external force vector before its own step.
        force = 0.0
        for f in forces[:, 2].tolist():  # in node order, as the C example sums
            force += f
        if touch < 0.0 and force > 0.0:
            touch = displacement
        disp.append(displacement)
        fz.append(force)
        if verbose and step % 20 == 0:
            print(f"{1e3 * displacement:10.4f} {force:12.6f} {substeps.value:3d}")
        step += 1
    if verbose:
        print(f"# first contact at {1e3 * touch:.4f} mm, force {force:.6f} N at {1e3 * displacement:.4f} mm")
    return np.array(disp), np.array(fz), touch


def plot(disp, fz, touch, out):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6, 4), dpi=120)
    ax.plot(1e3 * disp, fz, lw=1.2, label="demfem_host_surface_forces, summed over the nodes")
    ax.axvline(1e3 * touch, color="0.5", ls="--", lw=0.8, label=f"first contact, {1e3 * touch:.2f} mm")
    ax.set_xlabel("plate displacement [mm]")
    ax.set_ylabel("contact force on the plate, $F_z$ [N]")
    ax.set_title(f"a plate pushed into {SPHERES} spheres at {PLATE_SPEED} m/s")
    ax.grid(alpha=0.3)
    ax.legend(loc="center left", fontsize=8)
    fig.tight_layout()
    fig.savefig(out)
    plt.close(fig)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--lib", default=DEFAULT_LIB, help=f"path to libdemfem.so (default {DEFAULT_LIB})")
    ap.add_argument("--out", default="host_coupling.png", help="the PNG to write (default host_coupling.png)")
    args = ap.parse_args(argv)

    lib = load(args.lib)
    world, plate, nodes = build(lib)
    with world:
        disp, fz, touch = push(world, plate, nodes)
    plot(disp, fz, touch, args.out)
    print(f"# peak force {fz.max():.6f} N; wrote {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
