// Data access: copies of the sphere and FE node arrays (with stride), writes
// of the sphere state between steps, and borrowed zero-copy views.
#include <vector>

#include "handle.hpp"

namespace demfem::capi {
namespace {

int components(int32_t field) {
  switch (field) {
    case DEMFEM_FIELD_ID:
    case DEMFEM_FIELD_RADIUS:
    case DEMFEM_FIELD_MASS:
      return 1;
    case DEMFEM_FIELD_POSITION:
    case DEMFEM_FIELD_VELOCITY:
    case DEMFEM_FIELD_ANGULAR_VELOCITY:
    case DEMFEM_FIELD_FORCE:
      return 3;
    default:
      fail(DEMFEM_STATUS_INVALID_ARGUMENT, "field " + std::to_string(field) + " is not a DEMFEM_FIELD_*");
  }
}

// Rows [first, first + count) of n, and a stride that holds the field.
void need_rows(int64_t first, int64_t count, size_t n, int64_t stride, int comps) {
  if (first < 0 || count < 0 || first > static_cast<int64_t>(n) || count > static_cast<int64_t>(n) - first)
    fail(DEMFEM_STATUS_INVALID_ARGUMENT, std::to_string(count) + " rows from row " + std::to_string(first) +
                                             " do not lie inside [0, " + std::to_string(n) + ")");
  if (stride < comps)
    fail(DEMFEM_STATUS_INVALID_ARGUMENT, "stride " + std::to_string(stride) +
                                             " is smaller than the field's " + std::to_string(comps) +
                                             " components");
}

void put(double* out, int64_t k, int64_t stride, const Vec3& v) {
  double* row = out + k * stride;
  row[0] = v.x;
  row[1] = v.y;
  row[2] = v.z;
}

demfem_view view_of(const std::vector<Vec3>& a) {
  return {a.data(), static_cast<int64_t>(a.size()), static_cast<int64_t>(sizeof(Vec3)), 3,
          DEMFEM_TYPE_DOUBLE};
}

demfem_view view_of(const std::vector<double>& a) {
  return {a.data(), static_cast<int64_t>(a.size()), static_cast<int64_t>(sizeof(double)), 1,
          DEMFEM_TYPE_DOUBLE};
}

demfem_view view_of(const std::vector<int64_t>& a) {
  return {a.data(), static_cast<int64_t>(a.size()), static_cast<int64_t>(sizeof(int64_t)), 1,
          DEMFEM_TYPE_INT64};
}

// A view's row stride must be that of a packed array of Vec3.
static_assert(sizeof(Vec3) == 3 * sizeof(double), "Vec3 must be three packed doubles for zero-copy views");

}  // namespace
}  // namespace demfem::capi

using namespace demfem;
using namespace demfem::capi;

extern "C" {

demfem_status demfem_particle_count(const demfem_world* c_world, int64_t* count) {
  auto* world = handle(c_world);
  return guard(world, "demfem_particle_count", [&] {
    need_world(world);
    need(count, "count");
    *count = static_cast<int64_t>(world->world ? world->world->dem().size() : world->model.spheres.size());
  });
}

demfem_status demfem_particles_get(const demfem_world* c_world, int32_t field, int64_t first, int64_t count,
                                   double* out, int64_t stride) {
  auto* world = handle(c_world);
  return guard(world, "demfem_particles_get", [&] {
    const world::World& w = need_running(world);
    const int comps = components(field);
    if (field == DEMFEM_FIELD_ID)
      fail(DEMFEM_STATUS_INVALID_ARGUMENT, "ids are integers: read them with demfem_particles_get_ids");
    const Simulation& dem = w.dem();
    const Particles& p = dem.particles();
    need_rows(first, count, p.size(), stride, comps);
    if (count == 0) return;
    need(out, "out");
    const size_t f0 = static_cast<size_t>(first), n = static_cast<size_t>(count);
    if (field == DEMFEM_FIELD_VELOCITY || field == DEMFEM_FIELD_ANGULAR_VELOCITY) {
      std::vector<Vec3> v(n), om(n);
      dem.synchronous_velocities(f0, n, v.data(), om.data());
      const std::vector<Vec3>& src = field == DEMFEM_FIELD_VELOCITY ? v : om;
      for (size_t k = 0; k < n; ++k) put(out, static_cast<int64_t>(k), stride, src[k]);
      return;
    }
    for (size_t k = 0; k < n; ++k) {
      const size_t i = f0 + k;
      const int64_t row = static_cast<int64_t>(k);
      switch (field) {
        case DEMFEM_FIELD_POSITION:
          put(out, row, stride, p.x[i]);
          break;
        case DEMFEM_FIELD_FORCE:
          put(out, row, stride, p.f[i]);
          break;
        case DEMFEM_FIELD_RADIUS:
          out[row * stride] = p.radius[i];
          break;
        default:  // DEMFEM_FIELD_MASS
          out[row * stride] = p.mass(i);
      }
    }
  });
}

demfem_status demfem_particles_get_ids(const demfem_world* c_world, int64_t first, int64_t count,
                                       int64_t* out) {
  auto* world = handle(c_world);
  return guard(world, "demfem_particles_get_ids", [&] {
    const world::World& w = need_running(world);
    const Particles& p = w.dem().particles();
    need_rows(first, count, p.size(), 1, 1);
    if (count == 0) return;
    need(out, "out");
    for (int64_t k = 0; k < count; ++k) out[k] = p.id[static_cast<size_t>(first + k)];
  });
}

demfem_status demfem_particles_set(demfem_world* c_world, int32_t field, int64_t first, int64_t count,
                                   const double* in, int64_t stride) {
  auto* world = handle(c_world);
  return guard(world, "demfem_particles_set", [&] {
    world::World& w = need_running_unlocked(world);
    if (field != DEMFEM_FIELD_POSITION && field != DEMFEM_FIELD_VELOCITY &&
        field != DEMFEM_FIELD_ANGULAR_VELOCITY)
      fail(DEMFEM_STATUS_INVALID_ARGUMENT,
           "only DEMFEM_FIELD_POSITION, _VELOCITY and _ANGULAR_VELOCITY can be written");
    Simulation& dem = w.dem();
    need_rows(first, count, dem.size(), stride, 3);
    if (count == 0) return;
    need(in, "in");
    // All rows are checked before any is written: a bad row loses nothing.
    for (int64_t k = 0; k < count; ++k)
      for (int c = 0; c < 3; ++c)
        need_finite(in[k * stride + c], "in[" + std::to_string(k * stride + c) + "]");
    for (int64_t k = 0; k < count; ++k) {
      const size_t i = static_cast<size_t>(first + k);
      const Vec3 v{in[k * stride], in[k * stride + 1], in[k * stride + 2]};
      if (field == DEMFEM_FIELD_POSITION)
        dem.set_position(i, v);
      else if (field == DEMFEM_FIELD_VELOCITY)
        dem.set_velocity(i, v);
      else
        dem.set_angular_velocity(i, v);
    }
    // New positions need new contact lists and forces.
    if (field == DEMFEM_FIELD_POSITION) {
      const Status s = w.particles_changed();
      if (s != Status::Ok) fail(to_c(s), w.last_error());
    }
  });
}

demfem_status demfem_particles_view(const demfem_world* c_world, int32_t field, demfem_view* view) {
  auto* world = handle(c_world);
  return guard(world, "demfem_particles_view", [&] {
    const world::World& w = need_running(world);
    need(view, "view");
    components(field);
    const Particles& p = w.dem().particles();
    switch (field) {
      case DEMFEM_FIELD_ID:
        *view = view_of(p.id);
        break;
      case DEMFEM_FIELD_POSITION:
        *view = view_of(p.x);
        break;
      case DEMFEM_FIELD_VELOCITY:
        *view = view_of(p.v);
        break;
      case DEMFEM_FIELD_ANGULAR_VELOCITY:
        *view = view_of(p.w);
        break;
      case DEMFEM_FIELD_FORCE:
        *view = view_of(p.f);
        break;
      case DEMFEM_FIELD_RADIUS:
        *view = view_of(p.radius);
        break;
      default:
        fail(DEMFEM_STATUS_INVALID_ARGUMENT,
             "the mass is stored as its inverse: copy it with demfem_particles_get");
    }
  });
}

demfem_status demfem_fe_node_count(const demfem_world* c_world, int64_t* count) {
  auto* world = handle(c_world);
  return guard(world, "demfem_fe_node_count", [&] {
    need_world(world);
    need(count, "count");
    const fem::Structure* fe = world->world ? world->world->fem() : nullptr;
    *count = static_cast<int64_t>(world->world ? (fe ? fe->nodes() : 0) : world->model.fem.nodes());
  });
}

demfem_status demfem_fe_nodes_get(const demfem_world* c_world, int32_t field, int64_t first, int64_t count,
                                  double* out, int64_t stride) {
  auto* world = handle(c_world);
  return guard(world, "demfem_fe_nodes_get", [&] {
    const world::World& w = need_running(world);
    const int comps = components(field);
    if (field == DEMFEM_FIELD_ID)
      fail(DEMFEM_STATUS_INVALID_ARGUMENT, "ids are integers: read them with demfem_fe_nodes_get_ids");
    const fem::Structure* fe = w.fem();
    const size_t n = fe ? fe->nodes() : 0;
    need_rows(first, count, n, stride, comps);
    if (count == 0) return;
    need(out, "out");
    for (int64_t k = 0; k < count; ++k) {
      const size_t i = static_cast<size_t>(first + k);
      switch (field) {
        case DEMFEM_FIELD_POSITION:
          put(out, k, stride, fe->positions()[i]);
          break;
        case DEMFEM_FIELD_VELOCITY:
          put(out, k, stride, fe->synchronous_velocity(i));
          break;
        case DEMFEM_FIELD_FORCE:
          put(out, k, stride, fe->external_force()[i]);
          break;
        case DEMFEM_FIELD_MASS:
          out[k * stride] = fe->nodal_mass()[i];
          break;
        default:
          fail(DEMFEM_STATUS_INVALID_ARGUMENT, "FE nodes have no angular velocity copy or radius");
      }
    }
  });
}

demfem_status demfem_fe_nodes_get_ids(const demfem_world* c_world, int64_t first, int64_t count,
                                      int64_t* out) {
  auto* world = handle(c_world);
  return guard(world, "demfem_fe_nodes_get_ids", [&] {
    const world::World& w = need_running(world);
    const fem::Structure* fe = w.fem();
    need_rows(first, count, fe ? fe->nodes() : 0, 1, 1);
    if (count == 0) return;
    need(out, "out");
    for (int64_t k = 0; k < count; ++k) out[k] = fe->model().node_id[static_cast<size_t>(first + k)];
  });
}

demfem_status demfem_fe_nodes_view(const demfem_world* c_world, int32_t field, demfem_view* view) {
  auto* world = handle(c_world);
  return guard(world, "demfem_fe_nodes_view", [&] {
    const world::World& w = need_running(world);
    need(view, "view");
    components(field);
    // The fields FE nodes have, whether or not the world has FE nodes.
    if (field != DEMFEM_FIELD_ID && field != DEMFEM_FIELD_POSITION && field != DEMFEM_FIELD_VELOCITY &&
        field != DEMFEM_FIELD_FORCE && field != DEMFEM_FIELD_MASS)
      fail(DEMFEM_STATUS_INVALID_ARGUMENT, "FE nodes have no such field to view");
    const fem::Structure* fe = w.fem();
    if (!fe) {
      *view = {nullptr, 0, 0, field == DEMFEM_FIELD_ID || field == DEMFEM_FIELD_MASS ? 1 : 3,
               field == DEMFEM_FIELD_ID ? DEMFEM_TYPE_INT64 : DEMFEM_TYPE_DOUBLE};
      return;
    }
    switch (field) {
      case DEMFEM_FIELD_ID:
        *view = view_of(fe->model().node_id);
        break;
      case DEMFEM_FIELD_POSITION:
        *view = view_of(fe->positions());
        break;
      case DEMFEM_FIELD_VELOCITY:
        *view = view_of(fe->velocities());
        break;
      case DEMFEM_FIELD_FORCE:
        *view = view_of(fe->external_force());
        break;
      case DEMFEM_FIELD_MASS:
        *view = view_of(fe->nodal_mass());
        break;
      default:
        fail(DEMFEM_STATUS_INVALID_ARGUMENT, "FE nodes have no such field to view");
    }
  });
}

}  // extern "C"
