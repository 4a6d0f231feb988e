// specimen.k: the prepared specimen as keywords a test deck *INCLUDEs.
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <vector>

#include "demfem/io/output.hpp"

namespace demfem::io {

void write_specimen(const world::World& world, const std::string& path) {
  const Simulation& sim = world.dem();
  const Particles& p = sim.particles();
  std::vector<Vec3> v, w;
  sim.synchronous_velocities(v, w);
  // Written beside, then renamed: a killed run never leaves half a specimen.
  const std::string tmp = path + ".tmp";
  std::FILE* f = std::fopen(tmp.c_str(), "w");
  if (!f) throw Error(Status::IoError, tmp + ": cannot write: " + std::strerror(errno));
  std::fprintf(f, "*KEYWORD\n$ demfem specimen: %zu spheres at t = %.9e", p.size(), sim.time());
  if (world.has_expansion())
    std::fprintf(f, "; radius expansion reached %s %.9e at t = %.9e",
                 world.expansion().mode == world::RadiusExpansion::Target::SolidFraction ? "solid fraction"
                                                                                         : "mean stress",
                 world.expansion_value(), world.expansion_reached_time());
  std::fprintf(f,
               "\n$ *INCLUDE it from a deck that defines the parts and their materials; masses follow\n"
               "$ the including deck's densities (the _VOLUME form with MASS = INERTIA = 0).\n*NODE\n");
  // 17 significant digits: the including deck reads the same bits back.
  for (size_t i = 0; i < p.size(); ++i)
    std::fprintf(f, "%lld,%.17g,%.17g,%.17g\n", static_cast<long long>(p.id[i]), p.x[i].x, p.x[i].y,
                 p.x[i].z);
  std::fputs("*ELEMENT_DISCRETE_SPHERE_VOLUME\n", f);
  const std::vector<Part>& parts = sim.model().parts;
  for (size_t i = 0; i < p.size(); ++i)
    std::fprintf(f, "%lld,%lld,0,0,%.17g\n", static_cast<long long>(p.id[i]),
                 static_cast<long long>(parts[static_cast<size_t>(p.part[i])].id), p.radius[i]);
  std::fputs("*INITIAL_VELOCITY_NODE\n", f);
  for (size_t i = 0; i < p.size(); ++i)
    std::fprintf(f, "%lld,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", static_cast<long long>(p.id[i]), v[i].x,
                 v[i].y, v[i].z, w[i].x, w[i].y, w[i].z);
  std::fputs("*END\n", f);
  const bool ok = std::fflush(f) == 0 && std::ferror(f) == 0;
  if (std::fclose(f) != 0 || !ok) throw Error(Status::IoError, tmp + ": write failed");
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) throw Error(Status::IoError, path + ": cannot rename the written specimen: " + ec.message());
}

}  // namespace demfem::io
