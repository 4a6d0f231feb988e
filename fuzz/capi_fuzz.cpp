// Fuzz target: the C API as a host would drive it. An input whose first
// byte is even is a deck: demfem_world_load_deck_text, then initialize and
// a few steps. An odd first byte makes the rest a program of building and
// running calls (materials, parts, spheres, contact, control, walls,
// domain, curves, pairs, initialize, step, get, set) with values drawn
// from a table of sensible and hostile numbers or raw bytes. Every call
// must return a status; the library must never crash, hang, leak or report
// undefined behaviour.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "demfem/demfem.h"

namespace {

class Bytes {
 public:
  Bytes(const uint8_t* p, size_t n) : p_(p), n_(n) {}
  bool empty() const { return k_ >= n_; }
  uint8_t byte() { return k_ < n_ ? p_[k_++] : 0; }
  int64_t small(int64_t mod) { return static_cast<int64_t>(byte()) % mod; }
  double real() {
    static const double table[] = {0.0,    1e-3,   2e-3, 1.0,  -1.0, 0.3,    0.5,   2500.0,
                                   1e7,    1e9,    9.81, 1e-5, 1e-2, 0.499,  1e300, -1e300,
                                   1e-300, 5e-324, 1e20, -0.0, 2.0,  1e-103, 1e103, 0.25};
    const uint8_t b = byte();
    if (b == 255) return std::numeric_limits<double>::quiet_NaN();
    if (b == 254) return std::numeric_limits<double>::infinity();
    if (b < 200) return table[b % (sizeof table / sizeof table[0])];
    double v = 0.0;  // raw bytes: any double
    uint8_t raw[8] = {};
    for (uint8_t& r : raw) r = byte();
    std::memcpy(&v, raw, sizeof v);
    return v;
  }
  std::string rest() {
    std::string s(reinterpret_cast<const char*>(p_ + k_), n_ - k_);
    k_ = n_;
    return s;
  }

 private:
  const uint8_t* p_;
  size_t n_, k_ = 0;
};

// Ids handed out so far, and hostile ones: 0, a made-up one.
struct Ids {
  std::vector<demfem_id> materials, parts;
  demfem_id pick(Bytes& in, const std::vector<demfem_id>& from) {
    const int64_t k = in.small(static_cast<int64_t>(from.size()) + 2);
    if (k < static_cast<int64_t>(from.size())) return from[static_cast<size_t>(k)];
    return k == static_cast<int64_t>(from.size()) ? 0 : 0x123456789abcdefULL;
  }
};

void run_program(demfem_world* w, Bytes& in) {
  Ids ids;
  for (int op = 0; op < 64 && !in.empty(); ++op) {
    switch (in.small(13)) {
      case 0: {
        demfem_material_def d;
        demfem_material_def_default(&d);
        d.density = in.real();
        d.youngs = in.real();
        d.poisson = in.real();
        demfem_id id = 0;
        if (demfem_material_add(w, &d, &id) == DEMFEM_STATUS_OK) ids.materials.push_back(id);
        break;
      }
      case 1: {
        demfem_part_def d;
        demfem_part_def_default(&d);
        d.material = ids.pick(in, ids.materials);
        demfem_id id = 0;
        if (demfem_part_add(w, &d, &id) == DEMFEM_STATUS_OK) ids.parts.push_back(id);
        break;
      }
      case 2: {
        const int64_t n = in.small(9);
        std::vector<double> x(static_cast<size_t>(3 * n)), r(static_cast<size_t>(n)), v(x.size());
        for (double& a : x) a = in.real();
        for (double& a : r) a = in.real();
        for (double& a : v) a = in.real();
        const bool with_v = in.byte() & 1;
        demfem_particles_add(w, ids.pick(in, ids.parts), n, x.data(), r.data(), with_v ? v.data() : nullptr,
                             nullptr);
        break;
      }
      case 3: {
        demfem_contact_def d;
        demfem_contact_def_default(&d);
        d.normal_law = static_cast<int32_t>(in.small(3));
        d.ndamp = in.real();
        d.tdamp = in.real();
        d.fric = in.real();
        d.fricr = in.real();
        d.normk = in.byte() & 1 ? in.real() : d.normk;
        d.cor = in.byte() & 1 ? in.real() : d.cor;
        d.capillary = static_cast<int32_t>(in.small(2));
        d.gamma = in.real();
        d.capvol = in.real();
        d.capang = in.real();
        demfem_contact_set(w, &d);
        break;
      }
      case 4: {
        demfem_control_def d;
        demfem_control_def_default(&d);
        d.end_time = in.real();
        d.dtinit = in.real();
        d.tssfac = in.byte() & 1 ? in.real() : d.tssfac;
        d.glstat_dt = in.real();
        for (double& g : d.gravity) g = in.real();
        demfem_control_set(w, &d);
        break;
      }
      case 5: {
        demfem_wall_def d;
        demfem_wall_def_default(&d);
        for (double& a : d.point) a = in.real();
        for (double& a : d.normal) a = in.real();
        d.fric = in.real();
        demfem_id id = 0;
        demfem_wall_add(w, &d, &id);
        break;
      }
      case 6: {
        demfem_domain_def d;
        demfem_domain_def_default(&d);
        for (double& a : d.lo) a = in.real();
        for (double& a : d.hi) a = in.real();
        for (int32_t& p : d.periodic) p = static_cast<int32_t>(in.small(3));
        demfem_domain_set(w, &d);
        break;
      }
      case 7:
        demfem_world_initialize(w);
        break;
      case 8:
        demfem_world_step(w, in.small(4));
        break;
      case 9:
      case 10: {
        const int32_t field = static_cast<int32_t>(in.small(7));
        const int64_t first = in.small(4) - 1, count = in.small(5) - 1;
        std::vector<double> buf(64);
        for (double& a : buf) a = in.real();
        if (op % 2)
          demfem_particles_set(w, field, first, count, buf.data(), 3);
        else
          demfem_particles_get(w, field, first, count, buf.data(), 3);
        break;
      }
      case 11: {
        const int64_t n = in.small(5);
        std::vector<double> a(static_cast<size_t>(n)), o(a.size());
        for (double& x : a) x = in.real();
        for (double& x : o) x = in.real();
        demfem_id id = 0;
        demfem_curve_add(w, n, a.data(), o.data(), &id);
        break;
      }
      case 12: {
        demfem_contact_pair_def d;
        demfem_contact_pair_def_default(&d);
        d.part_i = ids.pick(in, ids.parts);
        d.part_j = ids.pick(in, ids.parts);
        d.given = static_cast<int32_t>(in.byte());
        d.fric = in.real();
        d.cor = in.real();
        d.ndamp = in.real();
        demfem_contact_pair_add(w, &d);
        break;
      }
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  demfem_world* w = nullptr;
  if (demfem_world_create(nullptr, &w) != DEMFEM_STATUS_OK) return 0;
  Bytes in(data, size);
  if (size > 0 && (data[0] & 1)) {
    in.byte();
    run_program(w, in);
  } else {
    const std::string text = in.rest();
    if (demfem_world_load_deck_text(w, text.c_str(), "fuzz.k") == DEMFEM_STATUS_OK &&
        demfem_world_initialize(w) == DEMFEM_STATUS_OK)
      demfem_world_step(w, 5);
  }
  demfem_world_destroy(w);
  return 0;
}
