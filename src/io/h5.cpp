#include "io/h5.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>

#include "core/errors.hpp"

namespace talus {

namespace {
// Before any other HDF5 call: errors are reported by the callers, not printed by HDF5, and the
// library does not clean up at exit. Every file Talus writes is flushed and closed explicitly
// (H5File::close); a file whose write failed on a full disk may fail to close, and HDF5's own
// clean-up at exit would then crash on it.
struct Quiet {
  Quiet() {
    H5dont_atexit();
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  }
};
const Quiet quiet_hdf5;

struct Hid {
  hid_t id;
  herr_t (*close)(hid_t);
  ~Hid() {
    if (id >= 0) close(id);
  }
};

void fsync_path(const std::string& path, bool dir) {
  const int fd = ::open(path.c_str(), dir ? O_RDONLY | O_DIRECTORY : O_RDONLY);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

std::string dir_of(const std::string& path) {
  const auto s = path.find_last_of('/');
  return s == std::string::npos ? "." : (s == 0 ? "/" : path.substr(0, s));
}
}  // namespace

H5File::H5File(const std::string& path, Mode mode) : path_(path) {
  if (mode == Mode::Create) {
    id_ = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    if (id_ < 0) throw RunError(path + ": cannot create the HDF5 file (" + std::strerror(errno) + ")");
  } else {
    if (H5Fis_hdf5(path.c_str()) <= 0) {
      std::ifstream probe(path);
      throw InputError(path + (probe ? ": not a readable HDF5 file (truncated or corrupt?)"
                                     : ": cannot open (no such file?)"));
    }
    id_ = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    if (id_ < 0) throw InputError(path + ": cannot open the HDF5 file (truncated or corrupt?)");
  }
}

H5File::~H5File() {
  if (id_ >= 0) H5Fclose(id_);
}

void H5File::close() {
  if (id_ < 0) return;
  const herr_t f = H5Fflush(id_, H5F_SCOPE_LOCAL);
  const herr_t c = H5Fclose(id_);
  id_ = -1;
  if (f < 0 || c < 0) throw RunError(path_ + ": writing the HDF5 file failed (disk full?)");
}

void H5File::fail(const std::string& what) const { throw RunError(path_ + ": " + what); }

void H5File::group(const std::string& name) {
  Hid g{H5Gcreate2(id_, name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose};
  if (g.id < 0) fail("cannot create group " + name);
}

bool H5File::exists(const std::string& name) const {
  // Check each path component so that a missing parent is not an HDF5 error.
  std::size_t pos = 0;
  while (true) {
    pos = name.find('/', pos + 1);
    const std::string part = name.substr(0, pos);
    if (!part.empty() && part != "/" && H5Lexists(id_, part.c_str(), H5P_DEFAULT) <= 0) return false;
    if (pos == std::string::npos) return true;
  }
}

void H5File::write_raw(const std::string& name, hid_t mem_type, hid_t file_type, const void* data,
                       std::size_t rows, std::size_t cols) {
  hsize_t dims[2] = {rows, cols};
  Hid space{H5Screate_simple(cols == 1 ? 1 : 2, dims, nullptr), H5Sclose};
  Hid ds{H5Dcreate2(id_, name.c_str(), file_type, space.id, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
         H5Dclose};
  if (space.id < 0 || ds.id < 0) fail("cannot create dataset " + name);
  if (rows * cols > 0 && H5Dwrite(ds.id, mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0)
    fail("cannot write dataset " + name + " (disk full?)");
}

void H5File::write(const std::string& name, const double* d, std::size_t rows, std::size_t cols) {
  write_raw(name, H5T_NATIVE_DOUBLE, H5T_IEEE_F64LE, d, rows, cols);
}
void H5File::write(const std::string& name, const std::uint32_t* d, std::size_t rows) {
  write_raw(name, H5T_NATIVE_UINT32, H5T_STD_U32LE, d, rows, 1);
}
void H5File::write(const std::string& name, const std::int32_t* d, std::size_t rows) {
  write_raw(name, H5T_NATIVE_INT32, H5T_STD_I32LE, d, rows, 1);
}
void H5File::write(const std::string& name, const std::uint16_t* d, std::size_t rows) {
  write_raw(name, H5T_NATIVE_UINT16, H5T_STD_U16LE, d, rows, 1);
}
void H5File::write(const std::string& name, const std::uint8_t* d, std::size_t rows) {
  write_raw(name, H5T_NATIVE_UINT8, H5T_STD_U8LE, d, rows, 1);
}

void H5File::write_string(const std::string& name, const std::string& text) {
  write_raw(name, H5T_NATIVE_CHAR, H5T_STD_I8LE, text.data(), text.size(), 1);
}

namespace {
hid_t open_obj(hid_t file, const std::string& obj) {
  return H5Oopen(file, obj.empty() ? "/" : obj.c_str(), H5P_DEFAULT);
}
}  // namespace

void H5File::attr(const std::string& obj, const std::string& key, double v) {
  Hid o{open_obj(id_, obj), H5Oclose};
  Hid sp{H5Screate(H5S_SCALAR), H5Sclose};
  Hid a{H5Acreate2(o.id, key.c_str(), H5T_IEEE_F64LE, sp.id, H5P_DEFAULT, H5P_DEFAULT), H5Aclose};
  if (o.id < 0 || a.id < 0 || H5Awrite(a.id, H5T_NATIVE_DOUBLE, &v) < 0)
    fail("cannot write attribute " + key);
}
void H5File::attr(const std::string& obj, const std::string& key, long v) {
  Hid o{open_obj(id_, obj), H5Oclose};
  Hid sp{H5Screate(H5S_SCALAR), H5Sclose};
  const long long vv = v;
  Hid a{H5Acreate2(o.id, key.c_str(), H5T_STD_I64LE, sp.id, H5P_DEFAULT, H5P_DEFAULT), H5Aclose};
  if (o.id < 0 || a.id < 0 || H5Awrite(a.id, H5T_NATIVE_LLONG, &vv) < 0)
    fail("cannot write attribute " + key);
}
void H5File::attr(const std::string& obj, const std::string& key, const std::string& v) {
  Hid o{open_obj(id_, obj), H5Oclose};
  Hid sp{H5Screate(H5S_SCALAR), H5Sclose};
  Hid t{H5Tcopy(H5T_C_S1), H5Tclose};
  H5Tset_size(t.id, v.empty() ? 1 : v.size());
  H5Tset_strpad(t.id, H5T_STR_NULLPAD);
  Hid a{H5Acreate2(o.id, key.c_str(), t.id, sp.id, H5P_DEFAULT, H5P_DEFAULT), H5Aclose};
  const std::string buf = v.empty() ? std::string(1, '\0') : v;
  if (o.id < 0 || a.id < 0 || H5Awrite(a.id, t.id, buf.data()) < 0)
    fail("cannot write attribute " + key);
}

bool H5File::has_attr(const std::string& obj, const std::string& key) const {
  return H5Aexists_by_name(id_, obj.empty() ? "/" : obj.c_str(), key.c_str(), H5P_DEFAULT) > 0;
}

double H5File::attr_double(const std::string& obj, const std::string& key) const {
  double v = 0;
  Hid a{H5Aopen_by_name(id_, obj.empty() ? "/" : obj.c_str(), key.c_str(), H5P_DEFAULT, H5P_DEFAULT),
        H5Aclose};
  if (a.id < 0 || H5Aread(a.id, H5T_NATIVE_DOUBLE, &v) < 0)
    throw InputError(path_ + ": missing or unreadable attribute " + obj + "@" + key);
  return v;
}
long H5File::attr_long(const std::string& obj, const std::string& key) const {
  long long v = 0;
  Hid a{H5Aopen_by_name(id_, obj.empty() ? "/" : obj.c_str(), key.c_str(), H5P_DEFAULT, H5P_DEFAULT),
        H5Aclose};
  if (a.id < 0 || H5Aread(a.id, H5T_NATIVE_LLONG, &v) < 0)
    throw InputError(path_ + ": missing or unreadable attribute " + obj + "@" + key);
  return static_cast<long>(v);
}
std::string H5File::attr_string(const std::string& obj, const std::string& key) const {
  Hid a{H5Aopen_by_name(id_, obj.empty() ? "/" : obj.c_str(), key.c_str(), H5P_DEFAULT, H5P_DEFAULT),
        H5Aclose};
  if (a.id < 0) throw InputError(path_ + ": missing attribute " + obj + "@" + key);
  Hid t{H5Aget_type(a.id), H5Tclose};
  if (H5Tget_class(t.id) != H5T_STRING || H5Tis_variable_str(t.id) > 0)
    throw InputError(path_ + ": attribute " + obj + "@" + key + " is not a fixed-length string");
  const std::size_t n = H5Tget_size(t.id);
  std::string buf(n, '\0');
  if (H5Aread(a.id, t.id, buf.data()) < 0)
    throw InputError(path_ + ": unreadable attribute " + obj + "@" + key);
  const auto z = buf.find('\0');
  if (z != std::string::npos) buf.resize(z);
  return buf;
}

std::vector<std::size_t> H5File::shape(const std::string& name) const {
  if (!exists(name)) throw InputError(path_ + ": missing dataset " + name);
  Hid ds{H5Dopen2(id_, name.c_str(), H5P_DEFAULT), H5Dclose};
  if (ds.id < 0) throw InputError(path_ + ": cannot open dataset " + name);
  Hid sp{H5Dget_space(ds.id), H5Sclose};
  const int nd = H5Sget_simple_extent_ndims(sp.id);
  if (nd < 1 || nd > 2) throw InputError(path_ + ": dataset " + name + " has unexpected rank");
  hsize_t dims[2] = {0, 1};
  H5Sget_simple_extent_dims(sp.id, dims, nullptr);
  std::vector<std::size_t> out{static_cast<std::size_t>(dims[0])};
  if (nd == 2) out.push_back(static_cast<std::size_t>(dims[1]));
  return out;
}

template <class T>
std::vector<T> H5File::read_1d(const std::string& name, hid_t mem_type) const {
  const auto sh = shape(name);
  std::size_t n = sh[0] * (sh.size() > 1 ? sh[1] : 1);
  std::vector<T> out(n);
  Hid ds{H5Dopen2(id_, name.c_str(), H5P_DEFAULT), H5Dclose};
  if (n > 0 && H5Dread(ds.id, mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()) < 0)
    throw InputError(path_ + ": cannot read dataset " + name + " (truncated or corrupt?)");
  return out;
}

std::vector<double> H5File::read_doubles(const std::string& name, std::size_t& cols) const {
  const auto sh = shape(name);
  cols = sh.size() > 1 ? sh[1] : 1;
  return read_1d<double>(name, H5T_NATIVE_DOUBLE);
}
std::vector<std::uint32_t> H5File::read_u32(const std::string& name) const {
  return read_1d<std::uint32_t>(name, H5T_NATIVE_UINT32);
}
std::vector<std::int32_t> H5File::read_i32(const std::string& name) const {
  return read_1d<std::int32_t>(name, H5T_NATIVE_INT32);
}
std::vector<std::uint16_t> H5File::read_u16(const std::string& name) const {
  return read_1d<std::uint16_t>(name, H5T_NATIVE_UINT16);
}
std::string H5File::read_string(const std::string& name) const {
  const auto v = read_1d<char>(name, H5T_NATIVE_CHAR);
  return std::string(v.begin(), v.end());
}

void commit_file(const std::string& tmp, const std::string& path) {
  fsync_path(tmp, false);
  if (std::rename(tmp.c_str(), path.c_str()) != 0)
    throw RunError(path + ": cannot move the finished file into place (" + std::strerror(errno) + ")");
  fsync_path(dir_of(path), true);
}

void write_text_atomic(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << text;
    out.flush();
    if (!out) {
      std::remove(tmp.c_str());
      throw RunError(path + ": cannot write (disk full?)");
    }
  }
  commit_file(tmp, path);
}

}  // namespace talus
