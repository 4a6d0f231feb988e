// Checkpoints in HDF5 (checkpoint.hpp): three passes over the World's state
// list — its layout, then the file's values into staging buffers (every
// check done there), then the buffers into the fields — so a refused file
// changes nothing.
#include "demfem/io/checkpoint.hpp"

#include <fcntl.h>
#include <hdf5.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <type_traits>
#include <vector>

#include "demfem/base/status.hpp"

#ifndef DEMFEM_VERSION_STRING
#define DEMFEM_VERSION_STRING "unknown"
#endif

namespace demfem::io {
namespace {

constexpr const char* kFormat = "demfem checkpoint";
constexpr hsize_t kChunkRows = 65536;

template <class T>
struct is_vector : std::false_type {};
template <class T>
struct is_vector<std::vector<T>> : std::true_type {};

// The element of a field as the file holds it: its HDF5 memory type, the
// numbers per element (3 for a Vec3) and its name in the state layout.
struct ElementType {
  hid_t mem;
  int width;
  const char* code;
};
template <class>
struct NotAField : std::false_type {};

template <class T>
ElementType element_type() {
  if constexpr (std::is_same_v<T, double>) {
    return {H5T_NATIVE_DOUBLE, 1, "f64"};
  } else if constexpr (std::is_same_v<T, Vec3>) {
    return {H5T_NATIVE_DOUBLE, 3, "vec3"};
  } else if constexpr (std::is_same_v<T, bool>) {
    return {H5T_NATIVE_UINT8, 1, "bool"};
  } else if constexpr (std::is_same_v<T, int64_t>) {
    return {H5T_NATIVE_INT64, 1, "i64"};
  } else if constexpr (std::is_same_v<T, uint64_t>) {
    return {H5T_NATIVE_UINT64, 1, "u64"};
  } else if constexpr (std::is_same_v<T, int32_t>) {
    return {H5T_NATIVE_INT32, 1, "i32"};
  } else if constexpr (std::is_same_v<T, uint32_t>) {
    return {H5T_NATIVE_UINT32, 1, "u32"};
  } else if constexpr (std::is_same_v<T, uint16_t>) {
    return {H5T_NATIVE_UINT16, 1, "u16"};
  } else if constexpr (std::is_same_v<T, uint8_t>) {
    return {H5T_NATIVE_UINT8, 1, "u8"};
  } else {
    static_assert(NotAField<T>::value, "a checkpoint field is a number, a bool, a Vec3 or a vector of them");
  }
}
static_assert(sizeof(Vec3) == 3 * sizeof(double), "a Vec3 is written as three doubles");
static_assert(sizeof(bool) == 1, "a bool is written as one byte");

template <class T>
struct ElementOf {
  using type = T;
};
template <class T>
struct ElementOf<std::vector<T>> {
  using type = T;
};
template <class T>
using Element = typename ElementOf<T>::type;

// Name and type of every field, in list order.
struct LayoutPass {
  std::string layout;
  template <class T>
  void operator()(const char* name, T&) {
    layout += name;
    layout += ':';
    layout += element_type<Element<T>>().code;
    if constexpr (is_vector<T>::value) layout += "[]";
    layout += ';';
  }
};

// Closes an HDF5 handle when it leaves scope.
struct Handle {
  hid_t id = H5I_INVALID_HID;
  herr_t (*close)(hid_t) = nullptr;
  Handle(hid_t i, herr_t (*c)(hid_t)) : id(i), close(c) {}
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  ~Handle() {
    if (id >= 0) close(id);
  }
  bool ok() const { return id >= 0; }
};

[[noreturn]] void fail(Status s, const std::string& path, const std::string& what) {
  throw Error(s, "checkpoint " + path + ": " + what);
}

class WritePass {
 public:
  WritePass(hid_t file, std::string path) : file_(file), path_(std::move(path)) {}
  template <class T>
  void operator()(const char* name, T& field) {
    using E = Element<T>;
    const ElementType et = element_type<E>();
    if constexpr (is_vector<T>::value) {
      if constexpr (std::is_same_v<E, bool>) {
        static_assert(!std::is_same_v<E, bool>, "std::vector<bool> is not a checkpoint field");
      } else {
        write(name, et, field.data(), field.size());
      }
    } else if constexpr (std::is_same_v<E, bool>) {
      const uint8_t b = field ? 1 : 0;
      write(name, et, &b, 1);
    } else {
      write(name, et, &field, 1);
    }
  }

 private:
  void write(const char* name, const ElementType& et, const void* data, size_t count) {
    const hsize_t rows = count;
    const hsize_t dims[2] = {rows, static_cast<hsize_t>(et.width)};
    const int rank = et.width == 1 ? 1 : 2;
    Handle space(H5Screate_simple(rank, dims, nullptr), H5Sclose);
    Handle lcpl(H5Pcreate(H5P_LINK_CREATE), H5Pclose);
    Handle dcpl(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
    if (!space.ok() || !lcpl.ok() || !dcpl.ok())
      fail(Status::IoError, path_, std::string("cannot describe ") + name);
    H5Pset_create_intermediate_group(lcpl.id, 1);
    if (rows > 0) {  // an empty field has nothing to checksum
      const hsize_t chunk[2] = {rows < kChunkRows ? rows : kChunkRows, static_cast<hsize_t>(et.width)};
      if (H5Pset_chunk(dcpl.id, rank, chunk) < 0 || H5Pset_fletcher32(dcpl.id) < 0)
        fail(Status::IoError, path_, std::string("cannot set the checksum of ") + name);
    }
    Handle set(H5Dcreate2(file_, name, et.mem, space.id, lcpl.id, dcpl.id, H5P_DEFAULT), H5Dclose);
    if (!set.ok()) fail(Status::IoError, path_, std::string("cannot create ") + name);
    if (rows > 0 && H5Dwrite(set.id, et.mem, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0)
      fail(Status::IoError, path_, std::string("cannot write ") + name);
  }
  hid_t file_;
  std::string path_;
};

// The file's values, checked and staged in list order.
class LoadPass {
 public:
  LoadPass(hid_t file, std::string path) : file_(file), path_(std::move(path)) {}
  std::vector<std::vector<unsigned char>> staged;
  std::vector<size_t> rows;

  template <class T>
  void operator()(const char* name, T&) {
    using E = Element<T>;
    const ElementType et = element_type<E>();
    const std::string field = std::string("field ") + name;
    if (H5Lexists(file_, name, H5P_DEFAULT) <= 0) fail(Status::IoError, path_, field + " is missing");
    Handle set(H5Dopen2(file_, name, H5P_DEFAULT), H5Dclose);
    if (!set.ok()) fail(Status::IoError, path_, field + " cannot be opened");
    Handle type(H5Dget_type(set.id), H5Tclose);
    Handle space(H5Dget_space(set.id), H5Sclose);
    if (!type.ok() || !space.ok()) fail(Status::IoError, path_, field + " cannot be read");
    if (H5Tget_class(type.id) != H5Tget_class(et.mem) || H5Tget_size(type.id) != H5Tget_size(et.mem) ||
        (H5Tget_class(et.mem) == H5T_INTEGER && H5Tget_sign(type.id) != H5Tget_sign(et.mem)))
      fail(Status::IoError, path_, field + " has another type than " + et.code);
    const int rank = H5Sget_simple_extent_ndims(space.id);
    hsize_t dims[2] = {0, 0};
    if (rank != (et.width == 1 ? 1 : 2) || H5Sget_simple_extent_dims(space.id, dims, nullptr) < 0 ||
        (rank == 2 && dims[1] != static_cast<hsize_t>(et.width)))
      fail(Status::IoError, path_, field + " has another shape than " + et.code);
    if (!is_vector<T>::value && dims[0] != 1) fail(Status::IoError, path_, field + " is not one value");
    std::vector<unsigned char> buf(static_cast<size_t>(dims[0]) * sizeof(E));
    if (dims[0] > 0 && H5Dread(set.id, et.mem, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf.data()) < 0)
      fail(Status::IoError, path_, field + " fails its checksum or cannot be read (a damaged file)");
    staged.push_back(std::move(buf));
    rows.push_back(static_cast<size_t>(dims[0]));
  }

 private:
  hid_t file_;
  std::string path_;
};

// The staged values into the fields (nothing left to fail).
struct AssignPass {
  const LoadPass& load;
  size_t next = 0;
  template <class T>
  void operator()(const char*, T& field) {
    using E = Element<T>;
    const std::vector<unsigned char>& buf = load.staged[next];
    const size_t n = load.rows[next++];
    if constexpr (is_vector<T>::value) {
      field.resize(n);
      if (n > 0) std::memcpy(static_cast<void*>(field.data()), buf.data(), n * sizeof(E));
    } else if constexpr (std::is_same_v<E, bool>) {
      field = buf[0] != 0;
    } else {
      std::memcpy(static_cast<void*>(&field), buf.data(), sizeof(E));
    }
  }
};

void write_string_attribute(hid_t file, const char* name, const std::string& value, const std::string& path) {
  Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(type.id, value.empty() ? 1 : value.size());
  Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  Handle attr(H5Acreate2(file, name, type.id, space.id, H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  if (!attr.ok() || H5Awrite(attr.id, type.id, value.c_str()) < 0)
    fail(Status::IoError, path, std::string("cannot write the attribute ") + name);
}

// "" when absent or not a string.
std::string read_string_attribute(hid_t file, const char* name) {
  if (H5Aexists(file, name) <= 0) return "";
  Handle attr(H5Aopen(file, name, H5P_DEFAULT), H5Aclose);
  Handle type(H5Aget_type(attr.id), H5Tclose);
  if (!attr.ok() || !type.ok() || H5Tget_class(type.id) != H5T_STRING) return "";
  const size_t size = H5Tget_size(type.id);
  if (size == 0 || size > (size_t{1} << 24)) return "";
  std::string s(size, '\0');
  Handle mem(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(mem.id, size);
  if (H5Aread(attr.id, mem.id, s.data()) < 0) return "";
  s.resize(std::strlen(s.c_str()));
  return s;
}

// -1 when absent or not an integer.
int64_t read_int_attribute(hid_t file, const char* name) {
  if (H5Aexists(file, name) <= 0) return -1;
  Handle attr(H5Aopen(file, name, H5P_DEFAULT), H5Aclose);
  int64_t v = -1;
  if (!attr.ok() || H5Aread(attr.id, H5T_NATIVE_INT64, &v) < 0) return -1;
  return v;
}

// fsync of a file or a folder; false if it fails.
bool sync_path(const std::string& p, bool folder) {
  const int fd = ::open(p.c_str(), folder ? O_RDONLY | O_DIRECTORY : O_RDONLY);
  if (fd < 0) return false;
  const bool ok = ::fsync(fd) == 0;
  ::close(fd);
  return ok;
}

// A checkpoint opened for reading, its format checked: a refused file is
// named with why (missing, not HDF5 or damaged, not a checkpoint).
hid_t open_checkpoint(const std::string& path) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) fail(Status::IoError, path, "no such file");
  if (H5Fis_hdf5(path.c_str()) <= 0)
    fail(Status::IoError, path, "not an HDF5 file, or a truncated or damaged one");
  Handle file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  if (!file.ok()) fail(Status::IoError, path, "cannot be opened (a truncated or damaged file)");
  if (read_string_attribute(file.id, "format") != kFormat)
    fail(Status::InvalidInput, path, "not a demfem checkpoint");
  const hid_t id = file.id;
  file.id = H5I_INVALID_HID;  // handed to the caller's Handle
  return id;
}

}  // namespace

void write_checkpoint(const std::string& path, world::World& w) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // errors are reported through return codes
  LayoutPass layout;
  w.archive(layout);
  const std::string tmp = path + ".tmp";
  {
    Handle file(H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose);
    if (!file.ok()) fail(Status::IoError, path, "cannot create " + tmp);
    write_string_attribute(file.id, "format", kFormat, path);
    write_string_attribute(file.id, "demfem_version", DEMFEM_VERSION_STRING, path);
    write_string_attribute(file.id, "state_layout", layout.layout, path);
    {
      const int64_t v = kCheckpointFormatVersion;
      Handle space(H5Screate(H5S_SCALAR), H5Sclose);
      Handle attr(H5Acreate2(file.id, "format_version", H5T_STD_I64LE, space.id, H5P_DEFAULT, H5P_DEFAULT),
                  H5Aclose);
      if (!attr.ok() || H5Awrite(attr.id, H5T_NATIVE_INT64, &v) < 0)
        fail(Status::IoError, path, "cannot write the format version");
    }
    WritePass write(file.id, path);
    w.archive(write);
    // The deck's files, so a restart builds the same model without them.
    const std::vector<world::DeckSource>& sources = w.deck_sources();
    std::string paths;
    for (size_t k = 0; k < sources.size(); ++k) {
      std::vector<uint8_t> text(sources[k].text.begin(), sources[k].text.end());
      write(("model/source_" + std::to_string(k)).c_str(), text);
      paths += sources[k].path + '\n';
    }
    write_string_attribute(file.id, "deck_files", paths, path);
    if (H5Fflush(file.id, H5F_SCOPE_GLOBAL) < 0) fail(Status::IoError, path, "cannot flush " + tmp);
  }
  if (!sync_path(tmp, false)) fail(Status::IoError, path, "cannot sync " + tmp + ": " + std::strerror(errno));
  if (std::rename(tmp.c_str(), path.c_str()) != 0)
    fail(Status::IoError, path, "cannot rename " + tmp + ": " + std::strerror(errno));
  const std::filesystem::path folder = std::filesystem::absolute(path).parent_path();
  sync_path(folder.string(), true);  // the rename itself on disk; a folder that refuses fsync still holds it
}

void read_checkpoint(const std::string& path, world::World& w) {
  const Handle file(open_checkpoint(path), H5Fclose);
  const std::string theirs = read_string_attribute(file.id, "demfem_version");
  const int64_t version = read_int_attribute(file.id, "format_version");
  const std::string who = "written by demfem " + (theirs.empty() ? std::string("(unknown)") : theirs) +
                          " (checkpoint format " + std::to_string(version) + "); this is demfem " +
                          DEMFEM_VERSION_STRING + " (format " + std::to_string(kCheckpointFormatVersion) +
                          ")";
  if (version != kCheckpointFormatVersion) fail(Status::InvalidInput, path, "of another format: " + who);
  LayoutPass layout;
  w.archive(layout);
  if (read_string_attribute(file.id, "state_layout") != layout.layout)
    fail(Status::InvalidInput, path,
         "holds another state layout (another model, or a demfem whose state lists differ): " + who);
  LoadPass load(file.id, path);
  w.archive(load);
  AssignPass assign{load};
  w.archive(assign);
  w.restored();
}

std::vector<world::DeckSource> read_checkpoint_deck(const std::string& path) {
  const Handle file(open_checkpoint(path), H5Fclose);
  const std::string paths = read_string_attribute(file.id, "deck_files");
  std::vector<world::DeckSource> sources;
  size_t at = 0;
  while (at < paths.size()) {
    const size_t eol = paths.find('\n', at);
    sources.push_back({paths.substr(at, eol - at), {}});
    at = eol == std::string::npos ? paths.size() : eol + 1;
  }
  if (sources.empty())
    fail(Status::InvalidInput, path,
         "holds no deck (a run built by calls): rebuild its model and read the state");
  LoadPass load(file.id, path);
  for (size_t k = 0; k < sources.size(); ++k) {
    std::vector<uint8_t> text;
    load(("model/source_" + std::to_string(k)).c_str(), text);
    const std::vector<unsigned char>& buf = load.staged.back();
    sources[k].text.assign(buf.begin(), buf.end());
  }
  return sources;
}

}  // namespace demfem::io
