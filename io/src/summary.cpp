#include <cerrno>
#include <cstdio>
#include <cstring>

#include "demfem/io/output.hpp"

namespace demfem::io {
namespace {

std::string json_string(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      out += buf;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

}  // namespace

void write_summary(const std::string& path, const Summary& s) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) throw Error(Status::IoError, path + ": cannot write: " + std::strerror(errno));
  std::fprintf(f,
               "{\n  \"status\": %s,\n  \"message\": %s,\n  \"end_time\": %.9e,\n  \"steps\": %lld,\n"
               "  \"dt\": %.9e,\n  \"particles\": %lld,\n  \"contacts\": %lld,\n  \"removed\": %lld,\n"
               "  \"neighbour_builds\": %lld,\n  \"neighbour_insertions\": %lld,\n"
               "  \"wall_seconds\": %.6f,\n  \"particle_steps_per_second\": %.6e,\n  \"seconds_dem\": %.6f,\n"
               "  \"seconds_fe\": %.6f,\n  \"seconds_coupling\": %.6f,\n  \"fe_nodes\": %lld,\n"
               "  \"fe_elements\": %lld,\n  \"rigid_bodies\": %lld,\n  \"fe_folded_points\": %lld,\n"
               "  \"fe_membrane_substeps\": %lld,\n"
               "  \"couplings\": %lld,\n"
               "  \"injected\": %lld,\n  \"injected_mass\": %.9e,\n  \"removed_mass\": %.9e\n}\n",
               json_string(s.status).c_str(), json_string(s.message).c_str(), s.end_time,
               static_cast<long long>(s.steps), s.dt, static_cast<long long>(s.particles),
               static_cast<long long>(s.contacts), static_cast<long long>(s.removed),
               static_cast<long long>(s.neighbour_builds), static_cast<long long>(s.neighbour_insertions),
               s.wall_seconds, s.particle_steps_per_second, s.seconds_dem, s.seconds_fe, s.seconds_coupling,
               static_cast<long long>(s.fe_nodes), static_cast<long long>(s.fe_elements),
               static_cast<long long>(s.rigid_bodies), static_cast<long long>(s.fe_folded_points),
               static_cast<long long>(s.fe_membrane_substeps), static_cast<long long>(s.couplings),
               static_cast<long long>(s.injected), s.injected_mass, s.removed_mass);
  if (std::fclose(f) != 0) throw Error(Status::IoError, path + ": write failed");
}

}  // namespace demfem::io
