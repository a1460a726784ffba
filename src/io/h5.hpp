// A thin RAII layer over the HDF5 C API: what Talus writes (1D/2D datasets of doubles and
// integers, scalar and string attributes) and reads back, with errors that name the file and
// the object instead of HDF5's stack dump.
#pragma once
#include <hdf5.h>

#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

namespace talus {

class H5File {
 public:
  enum class Mode { Create, Read };
  H5File(const std::string& path, Mode mode);
  ~H5File();
  H5File(const H5File&) = delete;
  H5File& operator=(const H5File&) = delete;

  const std::string& path() const { return path_; }
  void group(const std::string& name);
  bool exists(const std::string& name) const;

  // rows x cols dataset (cols = 1 writes a 1D dataset).
  void write(const std::string& name, const double* data, std::size_t rows, std::size_t cols = 1);
  void write(const std::string& name, const std::uint32_t* data, std::size_t rows);
  void write(const std::string& name, const std::int32_t* data, std::size_t rows);
  void write(const std::string& name, const std::uint16_t* data, std::size_t rows);
  void write(const std::string& name, const std::uint8_t* data, std::size_t rows);
  void write_string(const std::string& name, const std::string& text);

  void attr(const std::string& obj, const std::string& key, double v);
  void attr(const std::string& obj, const std::string& key, long v);
  void attr(const std::string& obj, const std::string& key, const std::string& v);

  // Shape of a dataset: {rows} or {rows, cols}.
  std::vector<std::size_t> shape(const std::string& name) const;
  std::vector<double> read_doubles(const std::string& name, std::size_t& cols) const;
  std::vector<std::uint32_t> read_u32(const std::string& name) const;
  std::vector<std::int32_t> read_i32(const std::string& name) const;
  std::vector<std::uint16_t> read_u16(const std::string& name) const;
  std::string read_string(const std::string& name) const;
  double attr_double(const std::string& obj, const std::string& key) const;
  long attr_long(const std::string& obj, const std::string& key) const;
  std::string attr_string(const std::string& obj, const std::string& key) const;
  bool has_attr(const std::string& obj, const std::string& key) const;

  // Flushes and closes; errors are thrown here rather than lost in the destructor.
  void close();

 private:
  void write_raw(const std::string& name, hid_t mem_type, hid_t file_type, const void* data,
                 std::size_t rows, std::size_t cols);
  template <class T>
  std::vector<T> read_1d(const std::string& name, hid_t mem_type) const;
  [[noreturn]] void fail(const std::string& what) const;
  std::string path_;
  hid_t id_ = -1;
};

// Writes `tmp` then renames it over `path` after fsync, so a reader (or a crash) only ever sees
// the old complete file or the new complete one.
void commit_file(const std::string& tmp, const std::string& path);
// Writes text to path atomically (tmp + fsync + rename).
void write_text_atomic(const std::string& path, const std::string& text);

// Creates path + ".tmp", lets write(H5File&) fill it, closes and commits it. If anything throws
// (a full disk, an HDF5 error), the partial .tmp is removed before the exception goes on, so a
// failed write neither leaves a half file nor keeps the space it took.
template <class Write>
void write_h5_atomic(const std::string& path, Write&& write) {
  const std::string tmp = path + ".tmp";
  try {
    H5File f(tmp, H5File::Mode::Create);
    write(f);
    f.close();
    commit_file(tmp, path);
  } catch (...) {
    std::remove(tmp.c_str());
    throw;
  }
}

}  // namespace talus
