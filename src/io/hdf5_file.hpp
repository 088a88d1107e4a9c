#pragma once
// A thin layer over the HDF5 C API for cmdp's files: RAII handles, typed datasets and attributes,
// and every failure as an InputError naming the file and the object (HDF5's own error stack is
// silenced and its innermost message appended). Not thread-safe, like Debian's serial HDF5.
#include <hdf5.h>

#include <cstdint>
#include <string>
#include <type_traits>
#include <vector>

#include "cmdp/error.hpp"

namespace cmdp::h5 {

// Owns one HDF5 identifier and closes it with the matching H5?close.
class Handle {
 public:
  Handle() = default;
  explicit Handle(hid_t id) : id_(id) {}
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  Handle(Handle&& o) noexcept : id_(o.id_) { o.id_ = H5I_INVALID_HID; }
  Handle& operator=(Handle&& o) noexcept;
  ~Handle() { reset(); }
  hid_t get() const { return id_; }
  bool valid() const { return id_ >= 0; }
  void reset();

 private:
  hid_t id_ = H5I_INVALID_HID;
};

template <class T>
hid_t native_type() {
  if constexpr (std::is_same_v<T, double>) return H5T_NATIVE_DOUBLE;
  else if constexpr (std::is_same_v<T, float>) return H5T_NATIVE_FLOAT;
  else if constexpr (std::is_same_v<T, std::int32_t>) return H5T_NATIVE_INT32;
  else if constexpr (std::is_same_v<T, std::uint32_t>) return H5T_NATIVE_UINT32;
  else if constexpr (std::is_same_v<T, std::int64_t>) return H5T_NATIVE_INT64;
  else if constexpr (std::is_same_v<T, std::uint64_t>) return H5T_NATIVE_UINT64;
  else if constexpr (std::is_same_v<T, std::uint8_t>) return H5T_NATIVE_UINT8;
  else static_assert(sizeof(T) == 0, "unsupported HDF5 element type");
}

// An open file; the path is kept for messages.
class File {
 public:
  static File create(const std::string& path);  // truncates
  static File open(const std::string& path);    // read-only; checks that it is HDF5
  const std::string& path() const { return path_; }
  hid_t id() const { return file_.get(); }
  void close();  // flushes; errors are reported (a destructor cannot)

  [[noreturn]] void fail(const std::string& what) const;  // InputError(path, 0, what + HDF5's reason)

  // Groups are created on demand from "/a/b/name" paths.
  void ensure_group(const std::string& path);
  bool exists(const std::string& path) const;

  template <class T>
  void write(const std::string& path, const std::vector<T>& data, std::size_t columns = 1) {
    write_raw(path, native_type<T>(), data.data(), columns ? data.size() / columns : 0, columns);
  }
  // Reads a 1-D (columns == 1) or 2-D dataset of `columns` columns into data; returns the row count.
  // The stored element class must match T's (integer or float); sizes are converted.
  template <class T>
  std::size_t read(const std::string& path, std::vector<T>& data, std::size_t columns = 1) const {
    const std::size_t rows = shape(path, columns, std::is_floating_point_v<T> ? H5T_FLOAT : H5T_INTEGER);
    data.resize(rows * columns);
    read_raw(path, native_type<T>(), data.data());
    return rows;
  }
  void write_text(const std::string& path, const std::string& text);
  std::string read_text(const std::string& path) const;

  // Attributes of an object (group or dataset).
  void set_string(const std::string& object, const std::string& name, const std::string& value);
  void set_double(const std::string& object, const std::string& name, double value);
  void set_int(const std::string& object, const std::string& name, std::int64_t value);
  void set_uint(const std::string& object, const std::string& name, std::uint64_t value);
  bool has(const std::string& object, const std::string& name) const;
  // The names of an object's attributes, in HDF5's name order; InputError if the object is missing.
  std::vector<std::string> attribute_names(const std::string& object) const;
  std::string get_string(const std::string& object, const std::string& name) const;
  double get_double(const std::string& object, const std::string& name) const;
  std::int64_t get_int(const std::string& object, const std::string& name) const;
  std::uint64_t get_uint(const std::string& object, const std::string& name) const;

 private:
  File(std::string path, hid_t id) : path_(std::move(path)), file_(id) {}
  void write_raw(const std::string& path, hid_t type, const void* data, std::size_t rows, std::size_t columns);
  std::size_t shape(const std::string& path, std::size_t columns, H5T_class_t klass) const;
  void check_size(const std::string& path, hid_t dset, hsize_t rows, std::size_t columns, std::size_t element_bytes) const;
  void read_raw(const std::string& path, hid_t type, void* data) const;
  void set_scalar(const std::string& object, const std::string& name, hid_t file_type, hid_t memory_type,
                  const void* value);
  Handle open_attribute(const std::string& object, const std::string& name, H5T_class_t klass) const;
  std::string path_;
  Handle file_;
};

}  // namespace cmdp::h5
