#include <hdf5.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <vector>

#include "demfem/io/output.hpp"

namespace demfem::io {
namespace {

std::string state_name(size_t k) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%06zu", k);
  return buf;
}

void check(herr_t status, const std::string& what) {
  if (status < 0) throw Error(Status::IoError, "states.h5: cannot write " + what);
}

void write_dataset(hid_t group, const char* name, hid_t type, const void* data, hsize_t rows, hsize_t cols) {
  const hsize_t dims[2] = {rows, cols};
  const hid_t space = H5Screate_simple(cols > 1 ? 2 : 1, dims, nullptr);
  if (space < 0) throw Error(Status::IoError, std::string("states.h5: dataspace for ") + name);
  const hid_t set = H5Dcreate2(group, name, type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  if (set < 0) {
    H5Sclose(space);
    throw Error(Status::IoError, std::string("states.h5: cannot create ") + name);
  }
  const herr_t st = rows > 0 ? H5Dwrite(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) : 0;
  H5Dclose(set);
  H5Sclose(space);
  check(st, name);
}

// The synchronous velocities are computed and written a block at a time, so
// that output needs no N-sized scratch.
void write_velocities(hid_t group, const Simulation& sim) {
  constexpr size_t kBlock = 65536;
  const size_t n = sim.size();
  const hsize_t dims[2] = {n, 3};
  const hid_t space = H5Screate_simple(2, dims, nullptr);
  const hid_t v_set =
      H5Dcreate2(group, "velocity", H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  const hid_t w_set =
      H5Dcreate2(group, "angular_velocity", H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  herr_t st = (space < 0 || v_set < 0 || w_set < 0) ? -1 : 0;
  std::vector<Vec3> v(std::min(n, kBlock)), w(std::min(n, kBlock));
  for (size_t first = 0; first < n && st >= 0; first += kBlock) {
    const size_t count = std::min(kBlock, n - first);
    sim.synchronous_velocities(first, count, v.data(), w.data());
    const hsize_t start[2] = {first, 0}, block[2] = {count, 3};
    const hid_t mem = H5Screate_simple(2, block, nullptr);
    st = H5Sselect_hyperslab(space, H5S_SELECT_SET, start, nullptr, block, nullptr);
    if (st >= 0) st = H5Dwrite(v_set, H5T_NATIVE_DOUBLE, mem, space, H5P_DEFAULT, v.data());
    if (st >= 0) st = H5Dwrite(w_set, H5T_NATIVE_DOUBLE, mem, space, H5P_DEFAULT, w.data());
    H5Sclose(mem);
  }
  if (w_set >= 0) H5Dclose(w_set);
  if (v_set >= 0) H5Dclose(v_set);
  if (space >= 0) H5Sclose(space);
  check(st, "velocity");
}

hid_t create_group(hid_t parent, const char* name) {
  const hid_t g = H5Gcreate2(parent, name, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  if (g < 0) throw Error(Status::IoError, std::string("states.h5: cannot create group ") + name);
  return g;
}

// nodes/ and shells/ of the FE structures.
void write_structure(hid_t state, const fem::Structure& fem) {
  const fem::Model& m = fem.model();
  const size_t n = fem.nodes();
  const hid_t nodes = create_group(state, "nodes");
  try {
    std::vector<Vec3> v(n);
    for (size_t i = 0; i < n; ++i) v[i] = fem.synchronous_velocity(i);
    write_dataset(nodes, "id", H5T_NATIVE_INT64, m.node_id.data(), n, 1);
    write_dataset(nodes, "position", H5T_NATIVE_DOUBLE, fem.positions().data(), n, 3);
    write_dataset(nodes, "velocity", H5T_NATIVE_DOUBLE, v.data(), n, 3);
  } catch (...) {
    H5Gclose(nodes);
    throw;
  }
  H5Gclose(nodes);
  const size_t e = fem.elements();
  std::vector<int64_t> id, part, connectivity, topology;
  std::vector<double> stress, strain;
  id.reserve(e);
  part.reserve(e);
  connectivity.reserve(4 * e);
  topology.reserve(4 * e);
  stress.resize(6 * e);
  strain.resize(6 * e);
  size_t row = 0;
  for (size_t b = 0; b < m.blocks.size(); ++b) {
    const fem::ElementBlock& block = m.blocks[b];
    for (size_t k = 0; k < block.size(); ++k, ++row) {
      id.push_back(block.id[k]);
      part.push_back(m.parts[static_cast<size_t>(block.part)].id);
      for (int32_t a : block.node[k]) {
        connectivity.push_back(m.node_id[static_cast<size_t>(a)]);
        topology.push_back(a);
      }
      fem.element_output(b, k, &stress[6 * row], &strain[6 * row]);
    }
  }
  const hid_t shells = create_group(state, "shells");
  try {
    write_dataset(shells, "id", H5T_NATIVE_INT64, id.data(), e, 1);
    write_dataset(shells, "part", H5T_NATIVE_INT64, part.data(), e, 1);
    write_dataset(shells, "connectivity", H5T_NATIVE_INT64, connectivity.data(), e, 4);
    write_dataset(shells, "topology", H5T_NATIVE_INT64, topology.data(), e, 4);
    write_dataset(shells, "stress", H5T_NATIVE_DOUBLE, stress.data(), e, 6);
    write_dataset(shells, "strain", H5T_NATIVE_DOUBLE, strain.data(), e, 6);
  } catch (...) {
    H5Gclose(shells);
    throw;
  }
  H5Gclose(shells);
}

// bonds/: the bonds whose spheres are still there, as pairs of rows of
// this state's spheres (the XDMF draws them as lines).
size_t write_bonds(hid_t state, const Bonds& bonds) {
  std::vector<int64_t> topology, id, broken;
  std::vector<double> sigma, tau;
  for (size_t k = 0; k < bonds.size(); ++k) {
    if (bonds.broken()[k] == 2) continue;
    topology.push_back(bonds.a()[k]);
    topology.push_back(bonds.b()[k]);
    id.push_back(bonds.id_a()[k]);
    id.push_back(bonds.id_b()[k]);
    broken.push_back(bonds.broken()[k]);
    sigma.push_back(bonds.sigma()[k]);
    tau.push_back(bonds.tau()[k]);
  }
  const size_t m = broken.size();
  const hid_t g = create_group(state, "bonds");
  try {
    write_dataset(g, "topology", H5T_NATIVE_INT64, topology.data(), m, 2);
    write_dataset(g, "spheres", H5T_NATIVE_INT64, id.data(), m, 2);
    write_dataset(g, "broken", H5T_NATIVE_INT64, broken.data(), m, 1);
    write_dataset(g, "sigma", H5T_NATIVE_DOUBLE, sigma.data(), m, 1);
    write_dataset(g, "tau", H5T_NATIVE_DOUBLE, tau.data(), m, 1);
  } catch (...) {
    H5Gclose(g);
    throw;
  }
  H5Gclose(g);
  return m;
}

}  // namespace

StatesWriter::StatesWriter(const std::string& dir, Resume resume) : dir_(dir) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // errors are reported through return codes
  const std::string path = dir + "/states.h5";
  if (resume.on() && H5Fis_hdf5(path.c_str()) > 0) {
    file_ = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    if (file_ < 0) throw Error(Status::IoError, path + ": cannot open to go on writing");
    keep_states_up_to(resume);
    return;
  }
  file_ = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  if (file_ < 0) throw Error(Status::IoError, path + ": cannot create");
  const hid_t g = H5Gcreate2(file_, "states", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  if (g < 0) throw Error(Status::IoError, path + ": cannot create /states");
  H5Gclose(g);
}

// The rows of a dataset of state `g` ("" or absent: 0).
static size_t rows_of(hid_t g, const char* name) {
  if (H5Lexists(g, name, H5P_DEFAULT) <= 0) return 0;
  const hid_t d = H5Dopen2(g, name, H5P_DEFAULT);
  if (d < 0) return 0;
  const hid_t sp = H5Dget_space(d);
  hsize_t dims[2] = {0, 0};
  H5Sget_simple_extent_dims(sp, dims, nullptr);
  H5Sclose(sp);
  H5Dclose(d);
  return static_cast<size_t>(dims[0]);
}

void StatesWriter::keep_states_up_to(Resume resume) {
  // The states in order while their time is kept; the first later one and
  // all after it removed (written after the checkpoint).
  bool dropping = false;
  for (size_t k = 0;; ++k) {
    const std::string name = "states/" + state_name(k);
    if (H5Lexists(file_, "states", H5P_DEFAULT) <= 0 || H5Lexists(file_, name.c_str(), H5P_DEFAULT) <= 0)
      break;
    const hid_t g = H5Gopen2(file_, name.c_str(), H5P_DEFAULT);
    double t = 0.0;
    const hid_t ts = H5Dopen2(g, "time", H5P_DEFAULT);
    const bool ok = ts >= 0 && H5Dread(ts, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, &t) >= 0;
    if (ts >= 0) H5Dclose(ts);
    dropping = dropping || !ok || !resume.keeps(t);
    if (!dropping) {
      times_.push_back(t);
      sizes_.push_back(rows_of(g, "id"));
      fe_nodes_.push_back(rows_of(g, "nodes/id"));
      fe_elements_.push_back(rows_of(g, "shells/id"));
      bonds_.push_back(rows_of(g, "bonds/broken"));
    }
    H5Gclose(g);
    if (dropping && H5Ldelete(file_, name.c_str(), H5P_DEFAULT) < 0)
      throw Error(Status::IoError, dir_ + "/states.h5: cannot remove /" + name);
  }
}

StatesWriter::~StatesWriter() {
  try {
    close();
  } catch (...) {
  }
}

void StatesWriter::write(const Simulation& sim, const fem::Structure* fem) {
  const Particles& p = sim.particles();
  const size_t n = p.size();
  const std::string name = "states/" + state_name(times_.size());
  const hid_t g = H5Gcreate2(file_, name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  if (g < 0) throw Error(Status::IoError, "states.h5: cannot create /" + name);
  try {
    const double t = sim.time();
    const hid_t scalar = H5Screate(H5S_SCALAR);
    const hid_t ts = H5Dcreate2(g, "time", H5T_NATIVE_DOUBLE, scalar, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    const herr_t st = H5Dwrite(ts, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, &t);
    H5Dclose(ts);
    H5Sclose(scalar);
    check(st, "time");
    static_assert(sizeof(Vec3) == 3 * sizeof(double), "Vec3 arrays are written as N x 3 doubles");
    write_dataset(g, "id", H5T_NATIVE_INT64, p.id.data(), n, 1);
    write_dataset(g, "position", H5T_NATIVE_DOUBLE, p.x.data(), n, 3);
    write_velocities(g, sim);
    write_dataset(g, "force", H5T_NATIVE_DOUBLE, p.f.data(), n, 3);
    write_dataset(g, "radius", H5T_NATIVE_DOUBLE, p.radius.data(), n, 1);
    if (fem && fem->nodes() > 0) write_structure(g, *fem);
    bonds_.push_back(sim.bonds().empty() ? 0 : write_bonds(g, sim.bonds()));
  } catch (...) {
    H5Gclose(g);
    throw;
  }
  H5Gclose(g);
  H5Fflush(file_, H5F_SCOPE_LOCAL);
  times_.push_back(sim.time());
  sizes_.push_back(n);
  fe_nodes_.push_back(fem ? fem->nodes() : 0);
  fe_elements_.push_back(fem && fem->nodes() > 0 ? fem->elements() : 0);
}

void StatesWriter::close() {
  if (file_ < 0) return;
  H5Fclose(file_);
  file_ = -1;
  const std::string path = dir_ + "/states.xdmf";
  std::ofstream x(path);
  if (!x) throw Error(Status::IoError, path + ": cannot write");
  x << "<?xml version=\"1.0\" ?>\n<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n<Xdmf Version=\"2.0\">\n"
       " <Domain>\n  <Grid Name=\"particles\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (size_t k = 0; k < times_.size(); ++k) {
    const std::string s = "states.h5:/states/" + state_name(k) + "/";
    const size_t n = sizes_[k], fn = fe_nodes_[k], fe = fe_elements_[k];
    char tbuf[64];
    std::snprintf(tbuf, sizeof tbuf, "%.9e", times_[k]);
    auto item = [&](const std::string& field, size_t rows, int cols, const char* type) {
      x << "     <DataItem Dimensions=\"" << rows;
      if (cols > 1) x << " " << cols;
      x << "\" NumberType=\"" << type << "\" Precision=\"8\" Format=\"HDF\">" << s << field
        << "</DataItem>\n";
    };
    struct Attr {
      const char* name;  // in ParaView
      const char* field;
      int cols;
      const char* type;
      const char* center;
    };
    auto attribute = [&](const Attr& a, size_t rows) {
      const char* kind = a.cols == 3 ? "Vector" : (a.cols == 6 ? "Tensor6" : "Scalar");
      x << "    <Attribute Name=\"" << a.name << "\" AttributeType=\"" << kind << "\" Center=\"" << a.center
        << "\">\n";
      item(a.field, rows, a.cols, a.type);
      x << "    </Attribute>\n";
    };
    const size_t nb = bonds_[k];
    const bool with_fe = fn > 0, collection = with_fe || nb > 0;
    if (collection)
      x << "   <Grid Name=\"state" << state_name(k)
        << "\" GridType=\"Collection\" CollectionType=\"Spatial\">\n"
        << "    <Time Value=\"" << tbuf << "\"/>\n";
    if (n > 0 || !collection) {
      x << "   <Grid Name=\"" << (collection ? "particles" : "state" + state_name(k))
        << "\" GridType=\"Uniform\">\n"
        << "    <Time Value=\"" << tbuf << "\"/>\n"
        << "    <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << n
        << "\" NodesPerElement=\"1\"/>\n"
        << "    <Geometry GeometryType=\"XYZ\">\n";
      item("position", n, 3, "Float");
      x << "    </Geometry>\n";
      for (const Attr& a : {Attr{"id", "id", 1, "Int", "Node"}, Attr{"radius", "radius", 1, "Float", "Node"},
                            Attr{"velocity", "velocity", 3, "Float", "Node"},
                            Attr{"angular_velocity", "angular_velocity", 3, "Float", "Node"},
                            Attr{"force", "force", 3, "Float", "Node"}})
        attribute(a, n);
      x << "   </Grid>\n";
    }
    if (with_fe) {
      x << "   <Grid Name=\"shells\" GridType=\"Uniform\">\n"
        << "    <Time Value=\"" << tbuf << "\"/>\n"
        << "    <Topology TopologyType=\"Quadrilateral\" NumberOfElements=\"" << fe << "\">\n";
      item("shells/topology", fe, 4, "Int");
      x << "    </Topology>\n    <Geometry GeometryType=\"XYZ\">\n";
      item("nodes/position", fn, 3, "Float");
      x << "    </Geometry>\n";
      for (const Attr& a : {Attr{"node_id", "nodes/id", 1, "Int", "Node"},
                            Attr{"velocity", "nodes/velocity", 3, "Float", "Node"}})
        attribute(a, fn);
      for (const Attr& a :
           {Attr{"element_id", "shells/id", 1, "Int", "Cell"}, Attr{"part", "shells/part", 1, "Int", "Cell"},
            Attr{"stress", "shells/stress", 6, "Float", "Cell"},
            Attr{"strain", "shells/strain", 6, "Float", "Cell"}})
        attribute(a, fe);
      x << "   </Grid>\n";
    }
    if (nb > 0) {
      x << "   <Grid Name=\"bonds\" GridType=\"Uniform\">\n"
        << "    <Time Value=\"" << tbuf << "\"/>\n"
        << "    <Topology TopologyType=\"Polyline\" NumberOfElements=\"" << nb
        << "\" NodesPerElement=\"2\">\n";
      item("bonds/topology", nb, 2, "Int");
      x << "    </Topology>\n    <Geometry GeometryType=\"XYZ\">\n";
      item("position", n, 3, "Float");
      x << "    </Geometry>\n";
      for (const Attr& a :
           {Attr{"broken", "bonds/broken", 1, "Int", "Cell"},
            Attr{"sigma", "bonds/sigma", 1, "Float", "Cell"}, Attr{"tau", "bonds/tau", 1, "Float", "Cell"}})
        attribute(a, nb);
      x << "   </Grid>\n";
    }
    if (collection) x << "   </Grid>\n";
  }
  x << "  </Grid>\n </Domain>\n</Xdmf>\n";
  if (!x) throw Error(Status::IoError, path + ": write failed");
}

}  // namespace demfem::io
