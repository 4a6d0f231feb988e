// The surfaces a host code moves (the C API's host surfaces): *MAT_NULL FE
// parts whose nodes the World places over each host interval, and the
// forces the spheres put on them, averaged over the interval's sub-steps.
#include <algorithm>
#include <cmath>
#include <string>

#include "demfem/world/world.hpp"

namespace demfem::world {

// The host surfaces become parts of the FE model: *MAT_NULL segments on
// nodes fixed in every dof (the host places them), numbered above every id
// the deck uses.
void add_host_parts(fem::Model& fm, const Particles& spheres, size_t sphere_part_count,
                    std::vector<HostSurfaceSpec>& hosts, std::vector<uint32_t>& first_node) {
  int64_t node_id = 0, material_id = 0, part_id = 0, element_id = 0;
  for (int64_t id : fm.node_id) node_id = std::max(node_id, id);
  for (int64_t id : spheres.id) node_id = std::max(node_id, id);
  for (const fem::Material& m : fm.materials) material_id = std::max(material_id, m.id);
  for (const fem::Part& p : fm.parts) part_id = std::max(part_id, p.id);
  for (const fem::ElementBlock& b : fm.blocks)
    for (int64_t id : b.id) element_id = std::max(element_id, id);
  for (size_t s = 0; s < hosts.size(); ++s) {
    HostSurfaceSpec& h = hosts[s];
    fem::Material m;
    m.id = ++material_id;
    m.kind = fem::MaterialKind::Null;
    m.youngs = h.youngs;
    m.poisson = h.poisson;
    fem::Part part;
    part.id = ++part_id;
    part.title = "host surface " + std::to_string(s + 1);
    part.material = fm.add_material(m);
    part.formulation = fem::Formulation::Membrane;
    const int32_t pi = fm.add_part(part);
    first_node.push_back(static_cast<uint32_t>(fm.nodes()));
    const int32_t base = static_cast<int32_t>(fm.nodes());
    for (const Vec3& x : h.x0) {
      const int32_t i = fm.add_node(++node_id, x);
      fm.constraints.push_back({i, 63u});
    }
    for (const std::array<int32_t, 4>& seg : h.segments)
      fm.add_shell(++element_id, pi, {base + seg[0], base + seg[1], base + seg[2], base + seg[3]},
                   h.thickness);
    h.coupling.surface_parts = {pi};
    h.coupling.spheres = sphere_ids(spheres, h.sphere_part);
    h.coupling.sphere_parts = sphere_parts(sphere_part_count, h.sphere_part);  // injected spheres too
  }
}

void World::place_hosts() {
  const double t = fem_->time();
  for (Host& h : hosts_) {
    const double span = h.t1 - h.t0;
    const double a = span > 0.0 ? std::clamp((t - h.t0) / span, 0.0, 1.0) : 1.0;
    double moved2 = 0.0;
    for (uint32_t k = 0; k < h.nodes; ++k) {
      const size_t i = h.first + k;
      const Vec3 x = h.x0[k] + a * (h.x1[k] - h.x0[k]);
      // Without given velocities: the secant while the interval lasts, at rest after.
      const Vec3 v = !h.secant                               ? h.v0[k] + a * (h.v1[k] - h.v0[k])
                     : span > 0.0 && t <= h.t1 + 1e-9 * span ? (1.0 / span) * (h.x1[k] - h.x0[k])
                                                             : Vec3{};
      moved2 = std::max(moved2, norm2(x - fem_->positions()[i]));
      fem_->drive_node(i, x, v);
      // The first half of the step's work: the force before the move.
      h.moved[k] = x - h.placed[k];
      h.placed[k] = x;
      host_surface_work_ -= 0.5 * dot(h.f_last[k], h.moved[k]);
    }
    // The step drifted the nodes by dt v before they were placed: the
    // search bound counted that, and adds the placement's own jump.
    couplings_[h.coupling].note_surface_motion(std::sqrt(moved2));
  }
}

void World::add_host_forces() {
  if (!fem_) return;
  fem::Structure& fe = *fem_;
  for (Host& h : hosts_) {
    for (uint32_t k = 0; k < h.nodes; ++k) {
      const Vec3& f = fe.external_force()[h.first + k];
      h.f_sum[k] += f;
      h.m_sum[k] += fe.external_moment()[h.first + k];
      // The second half, with the force after it (once per move).
      host_surface_work_ -= 0.5 * dot(f, h.moved[k]);
      h.moved[k] = {};
      h.f_last[k] = f;
    }
    ++h.f_count;
  }
}

void World::host_state(size_t s, double* x, double* v) const {
  const Host& h = hosts_[s];
  for (uint32_t k = 0; k < h.nodes; ++k)
    for (int c = 0; c < 3; ++c) {
      x[3 * k + c] = fem_->positions()[h.first + k][c];
      v[3 * k + c] = fem_->velocities()[h.first + k][c];
    }
}

Status World::set_host_target(size_t s, const double* x, const double* v) {
  Host& h = hosts_[s];
  for (uint32_t k = 0; k < h.nodes; ++k) {
    const Vec3 xk{x[3 * k], x[3 * k + 1], x[3 * k + 2]};
    const Vec3 vk = v ? Vec3{v[3 * k], v[3 * k + 1], v[3 * k + 2]} : Vec3{};
    if (!finite(xk) || !finite(vk))
      return fail(Status::InvalidArgument, "host surface " + std::to_string(s + 1) + ", node " +
                                               std::to_string(k) +
                                               ": the position or velocity is not finite");
  }
  for (uint32_t k = 0; k < h.nodes; ++k) {
    h.x1[k] = {x[3 * k], x[3 * k + 1], x[3 * k + 2]};
    h.v1[k] = v ? Vec3{v[3 * k], v[3 * k + 1], v[3 * k + 2]} : Vec3{};
  }
  h.secant = v == nullptr;
  return Status::Ok;
}

void World::begin_host_interval(double h_len) {
  const double t = time();
  for (Host& h : hosts_) {
    for (uint32_t k = 0; k < h.nodes; ++k) {
      h.x0[k] = fem_->positions()[h.first + k];
      h.v0[k] = fem_->velocities()[h.first + k];
    }
    h.t0 = t;
    h.t1 = t + h_len;
  }
  reset_host_forces();
}

void World::reset_host_forces() {
  for (Host& h : hosts_) {
    std::fill(h.f_sum.begin(), h.f_sum.end(), Vec3{});
    std::fill(h.m_sum.begin(), h.m_sum.end(), Vec3{});
    h.f_count = 0;
  }
}

void World::host_forces(size_t s, double* f, double* m) const {
  const Host& h = hosts_[s];
  const double scale = h.f_count > 0 ? 1.0 / static_cast<double>(h.f_count) : 0.0;
  for (uint32_t k = 0; k < h.nodes; ++k)
    for (int c = 0; c < 3; ++c) {
      f[3 * k + c] = scale * h.f_sum[k][c];
      if (m) m[3 * k + c] = scale * h.m_sum[k][c];
    }
}

}  // namespace demfem::world
