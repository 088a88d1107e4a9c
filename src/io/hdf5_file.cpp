#include "io/hdf5_file.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <limits>

namespace cmdp::h5 {
namespace {

// HDF5 prints its error stack to stderr by default; cmdp reports errors itself. The setting is
// per thread in a thread-safe HDF5 (chunks are written from worker threads), so every thread that
// opens a file turns it off for itself.
void silence_hdf5() {
  // HDF5 1.10 closes every file still open when the process exits; a file whose close failed (a full
  // disk) makes that crash. cmdp closes its files itself, so the exit handler is not installed (this
  // must come before any other HDF5 call of the process).
  static const bool no_atexit = [] {
    H5dont_atexit();
    return true;
  }();
  (void)no_atexit;
  thread_local const bool done = [] {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    return true;
  }();
  (void)done;
}

// Physical memory of this machine, in bytes (0 if unknown).
std::uint64_t physical_memory() {
  const long pages = sysconf(_SC_PHYS_PAGES), size = sysconf(_SC_PAGE_SIZE);
  return pages > 0 && size > 0 ? static_cast<std::uint64_t>(pages) * static_cast<std::uint64_t>(size) : 0;
}

// The innermost (most specific) message on HDF5's error stack, e.g. "truncated file: eof = ...".
std::string hdf5_reason() {
  std::string reason;
  H5Ewalk2(
      H5E_DEFAULT, H5E_WALK_UPWARD,
      [](unsigned, const H5E_error2_t* e, void* out) -> herr_t {
        auto* r = static_cast<std::string*>(out);
        if (r->empty() && e->desc && *e->desc) *r = e->desc;
        return 0;
      },
      &reason);
  H5Eclear2(H5E_DEFAULT);
  // A failed write says "... errno = 28, error message = 'No space left on device', buf = ...":
  // the system's message is the reason; other descriptions are kept on one line.
  const std::string key = "error message = '";
  const auto at = reason.find(key);
  if (at != std::string::npos) {
    const auto end = reason.find('\'', at + key.size());
    if (end != std::string::npos) return reason.substr(at + key.size(), end - at - key.size());
  }
  for (char& c : reason)
    if (c == '\n' || c == '\r') c = ' ';
  return reason;
}

std::string parent_of(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == 0 || slash == std::string::npos ? "/" : path.substr(0, slash);
}

}  // namespace

Handle& Handle::operator=(Handle&& o) noexcept {
  if (this != &o) {
    reset();
    id_ = o.id_;
    o.id_ = H5I_INVALID_HID;
  }
  return *this;
}

void Handle::reset() {
  if (id_ < 0) return;
  switch (H5Iget_type(id_)) {
    case H5I_FILE: H5Fclose(id_); break;
    case H5I_GROUP: H5Gclose(id_); break;
    case H5I_DATASET: H5Dclose(id_); break;
    case H5I_DATASPACE: H5Sclose(id_); break;
    case H5I_DATATYPE: H5Tclose(id_); break;
    case H5I_ATTR: H5Aclose(id_); break;
    case H5I_GENPROP_LST: H5Pclose(id_); break;
    default: break;
  }
  id_ = H5I_INVALID_HID;
}

File File::create(const std::string& path) {
  silence_hdf5();
  // The 1.10 file format: its superblock and object headers carry checksums, so a damaged file is
  // refused by HDF5's checksum before its headers are decoded (the 1.8 format's are not checked,
  // and HDF5 1.10.8 can read out of bounds decoding a damaged one: found by fuzz_plan_file).
  Handle fapl(H5Pcreate(H5P_FILE_ACCESS));
  H5Pset_libver_bounds(fapl.get(), H5F_LIBVER_V110, H5F_LIBVER_V110);
  const hid_t id = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl.get());
  if (id < 0) throw InputError(path, 0, "cannot create this file (" + hdf5_reason() + ")");
  return File(path, id);
}

File File::open(const std::string& path) {
  silence_hdf5();
  if (std::FILE* f = std::fopen(path.c_str(), "rb")) {
    std::fclose(f);
  } else {
    throw InputError(path, 0, "cannot open this file (does it exist?)");
  }
  const htri_t is_hdf5 = H5Fis_hdf5(path.c_str());
  if (is_hdf5 == 0) throw InputError(path, 0, "not an HDF5 file (no HDF5 signature): not a cmdp plan");
  if (is_hdf5 < 0) throw InputError(path, 0, "cannot read as HDF5 (" + hdf5_reason() + ")");
  const hid_t id = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (id < 0)
    throw InputError(path, 0, "damaged HDF5 file, perhaps truncated (" + hdf5_reason() + ")");
  File f(path, id);
  // Only files whose metadata carries checksums (superblock version 2 and later, the 1.10 format
  // cmdp writes) are decoded: HDF5 1.10.8 reads out of bounds on some damaged 1.8-format headers
  // (found by fuzz_plan_file), and without checksums it cannot tell that they are damaged.
  H5F_info2_t info{};
  if (H5Fget_info2(id, &info) < 0) f.fail("cannot read the superblock");
  if (info.super.version < 2)
    throw InputError(path, 0,
                     "written in the HDF5 1.8 file format (superblock version " + std::to_string(info.super.version) +
                         "), whose headers carry no checksums, so damage cannot be told apart: convert it with "
                         "'h5repack -L " + path + " NEW.h5' (hdf5-tools) or plan again");
  return f;
}

void File::close() {
  if (!file_.valid()) return;
  const herr_t flushed = H5Fflush(file_.get(), H5F_SCOPE_LOCAL);
  const herr_t closed = H5Fclose(file_.get());
  Handle released(H5I_INVALID_HID);
  file_ = std::move(released);
  if (flushed < 0 || closed < 0) fail("cannot finish writing this file");
}

void File::fail(const std::string& what) const {
  const std::string reason = hdf5_reason();
  throw InputError(path_, 0, reason.empty() ? what : what + " (" + reason + ")");
}

void File::ensure_group(const std::string& path) {
  if (path == "/" || exists(path)) return;
  ensure_group(parent_of(path));
  Handle g(H5Gcreate2(id(), path.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
  if (!g.valid()) fail("cannot create group " + path);
}

bool File::exists(const std::string& path) const {
  if (path == "/") return true;
  if (!exists(parent_of(path))) return false;
  return H5Lexists(id(), path.c_str(), H5P_DEFAULT) > 0;
}

void File::write_raw(const std::string& path, hid_t type, const void* data, std::size_t rows, std::size_t columns) {
  ensure_group(parent_of(path));
  const hsize_t dims[2] = {rows, columns};
  Handle space(H5Screate_simple(columns == 1 ? 1 : 2, dims, nullptr));
  Handle dset(H5Dcreate2(id(), path.c_str(), type, space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
  if (!dset.valid()) fail("cannot create dataset " + path);
  if (rows * columns > 0 && H5Dwrite(dset.get(), type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0)
    fail("cannot write dataset " + path);
}

std::size_t File::shape(const std::string& path, std::size_t columns, H5T_class_t klass) const {
  if (!exists(path)) fail("missing dataset " + path);
  Handle dset(H5Dopen2(id(), path.c_str(), H5P_DEFAULT));
  if (!dset.valid()) fail("cannot open dataset " + path);
  Handle type(H5Dget_type(dset.get()));
  if (H5Tget_class(type.get()) != klass)
    fail("dataset " + path + " has the wrong element type (expected " +
         (klass == H5T_FLOAT ? "floating point" : "integers") + ")");
  Handle space(H5Dget_space(dset.get()));
  const int rank = H5Sget_simple_extent_ndims(space.get());
  hsize_t dims[2] = {0, 0};
  if (rank < 1 || rank > 2 || H5Sget_simple_extent_dims(space.get(), dims, nullptr) < 0)
    fail("dataset " + path + " has an unexpected shape");
  const std::size_t expected_rank = columns == 1 ? 1 : 2;
  if (static_cast<std::size_t>(rank) != expected_rank || (rank == 2 && dims[1] != columns))
    fail("dataset " + path + " has shape " + std::to_string(dims[0]) + (rank == 2 ? " x " + std::to_string(dims[1]) : "") +
         ", expected " + (columns == 1 ? "one dimension" : "N x " + std::to_string(columns)));
  check_size(path, dset.get(), dims[0], columns, H5Tget_size(type.get()));
  return static_cast<std::size_t>(dims[0]);
}

// Before anything is allocated: the dataset's claimed size must be what the file holds (a damaged
// shape field would otherwise ask for terabytes), and what this machine can hold.
void File::check_size(const std::string& path, hid_t dset, hsize_t rows, std::size_t columns,
                      std::size_t element_bytes) const {
  const hsize_t max = std::numeric_limits<hsize_t>::max();
  if (element_bytes == 0 || rows > max / columns / element_bytes)
    fail("dataset " + path + " claims " + std::to_string(rows) + " rows, more than any file holds: the file is damaged");
  const hsize_t bytes = rows * columns * element_bytes;
  hsize_t file_bytes = 0;
  H5Fget_filesize(id(), &file_bytes);
  Handle plist(H5Dget_create_plist(dset));
  const bool contiguous = plist.valid() && H5Pget_layout(plist.get()) == H5D_CONTIGUOUS;
  // Contiguous (as cmdp writes): every byte is in the file. Chunked (say, recompressed by
  // h5repack): allow generous compression.
  const hsize_t holds = contiguous ? std::min<hsize_t>(H5Dget_storage_size(dset), file_bytes)
                                   : (file_bytes > max / 1024 ? max : file_bytes * 1024);
  if (bytes > holds)
    fail("dataset " + path + " claims " + std::to_string(rows) + " rows (" + std::to_string(bytes) +
         " bytes) but the file holds " + std::to_string(holds) + " bytes of it: the file is damaged or truncated");
  const std::uint64_t memory = physical_memory();
  if (memory && bytes > memory / 2)
    fail("dataset " + path + " needs " + std::to_string(bytes >> 20) + " MB of memory, more than half of this machine's " +
         std::to_string(memory >> 20) + " MB");
}

void File::read_raw(const std::string& path, hid_t type, void* data) const {
  Handle dset(H5Dopen2(id(), path.c_str(), H5P_DEFAULT));
  Handle space(H5Dget_space(dset.get()));
  if (H5Sget_simple_extent_npoints(space.get()) == 0) return;
  if (H5Dread(dset.get(), type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0)
    fail("cannot read dataset " + path + ": the file is damaged or truncated");
}

void File::write_text(const std::string& path, const std::string& text) {
  ensure_group(parent_of(path));
  Handle type(H5Tcopy(H5T_C_S1));
  H5Tset_size(type.get(), std::max<std::size_t>(1, text.size()));
  H5Tset_cset(type.get(), H5T_CSET_UTF8);
  Handle space(H5Screate(H5S_SCALAR));
  Handle dset(H5Dcreate2(id(), path.c_str(), type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
  if (!dset.valid() || H5Dwrite(dset.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, text.c_str()) < 0)
    fail("cannot write dataset " + path);
}

std::string File::read_text(const std::string& path) const {
  if (!exists(path)) fail("missing dataset " + path);
  Handle dset(H5Dopen2(id(), path.c_str(), H5P_DEFAULT));
  Handle type(H5Dget_type(dset.get()));
  if (H5Tget_class(type.get()) != H5T_STRING || H5Tis_variable_str(type.get()) > 0)
    fail("dataset " + path + " is not a fixed-length string");
  check_size(path, dset.get(), 1, 1, H5Tget_size(type.get()));
  std::string text(H5Tget_size(type.get()), '\0');
  if (H5Dread(dset.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, text.data()) < 0)
    fail("cannot read dataset " + path + ": the file is damaged or truncated");
  while (!text.empty() && text.back() == '\0') text.pop_back();
  return text;
}

void File::set_string(const std::string& object, const std::string& name, const std::string& value) {
  Handle type(H5Tcopy(H5T_C_S1));
  H5Tset_size(type.get(), std::max<std::size_t>(1, value.size()));
  H5Tset_cset(type.get(), H5T_CSET_UTF8);
  Handle space(H5Screate(H5S_SCALAR));
  Handle attr(H5Acreate_by_name(id(), object.c_str(), name.c_str(), type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT,
                                H5P_DEFAULT));
  if (!attr.valid() || H5Awrite(attr.get(), type.get(), value.c_str()) < 0)
    fail("cannot write attribute " + name + " of " + object);
}

void File::set_scalar(const std::string& object, const std::string& name, hid_t file_type, hid_t memory_type,
                      const void* value) {
  Handle space(H5Screate(H5S_SCALAR));
  Handle attr(H5Acreate_by_name(id(), object.c_str(), name.c_str(), file_type, space.get(), H5P_DEFAULT, H5P_DEFAULT,
                                H5P_DEFAULT));
  if (!attr.valid() || H5Awrite(attr.get(), memory_type, value) < 0)
    fail("cannot write attribute " + name + " of " + object);
}

void File::set_double(const std::string& object, const std::string& name, double value) {
  set_scalar(object, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &value);
}
void File::set_int(const std::string& object, const std::string& name, std::int64_t value) {
  set_scalar(object, name, H5T_STD_I64LE, H5T_NATIVE_INT64, &value);
}
void File::set_uint(const std::string& object, const std::string& name, std::uint64_t value) {
  set_scalar(object, name, H5T_STD_U64LE, H5T_NATIVE_UINT64, &value);
}

bool File::has(const std::string& object, const std::string& name) const {
  return exists(object) && H5Aexists_by_name(id(), object.c_str(), name.c_str(), H5P_DEFAULT) > 0;
}

std::vector<std::string> File::attribute_names(const std::string& object) const {
  if (!exists(object)) fail("missing " + object);
  std::vector<std::string> names;
  const auto collect = [](hid_t, const char* name, const H5A_info_t*, void* out) -> herr_t {
    static_cast<std::vector<std::string>*>(out)->emplace_back(name);
    return 0;
  };
  hsize_t index = 0;
  if (H5Aiterate_by_name(id(), object.c_str(), H5_INDEX_NAME, H5_ITER_INC, &index, collect, &names, H5P_DEFAULT) < 0)
    fail("cannot list the attributes of " + object);
  return names;
}

Handle File::open_attribute(const std::string& object, const std::string& name, H5T_class_t klass) const {
  if (!has(object, name)) fail("missing attribute '" + name + "' of " + object);
  Handle attr(H5Aopen_by_name(id(), object.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT));
  if (!attr.valid()) fail("cannot open attribute '" + name + "' of " + object);
  Handle type(H5Aget_type(attr.get()));
  Handle space(H5Aget_space(attr.get()));
  const H5T_class_t have = H5Tget_class(type.get());
  const bool numeric = klass != H5T_STRING && (have == H5T_INTEGER || have == H5T_FLOAT);
  if ((have != klass && !numeric) || H5Sget_simple_extent_npoints(space.get()) != 1)
    fail("attribute '" + name + "' of " + object + " has the wrong type");
  return attr;
}

std::string File::get_string(const std::string& object, const std::string& name) const {
  Handle attr = open_attribute(object, name, H5T_STRING);
  Handle type(H5Aget_type(attr.get()));
  if (H5Tis_variable_str(type.get()) > 0) fail("attribute '" + name + "' of " + object + " is not a fixed-length string");
  hsize_t file_bytes = 0;
  H5Fget_filesize(id(), &file_bytes);
  if (H5Tget_size(type.get()) > file_bytes)
    fail("attribute '" + name + "' of " + object + " claims more bytes than the file holds: the file is damaged");
  std::string value(H5Tget_size(type.get()), '\0');
  if (H5Aread(attr.get(), type.get(), value.data()) < 0) fail("cannot read attribute '" + name + "' of " + object);
  while (!value.empty() && value.back() == '\0') value.pop_back();
  return value;
}

double File::get_double(const std::string& object, const std::string& name) const {
  Handle attr = open_attribute(object, name, H5T_FLOAT);
  double v = 0.0;
  if (H5Aread(attr.get(), H5T_NATIVE_DOUBLE, &v) < 0) fail("cannot read attribute '" + name + "' of " + object);
  return v;
}

std::int64_t File::get_int(const std::string& object, const std::string& name) const {
  Handle attr = open_attribute(object, name, H5T_INTEGER);
  std::int64_t v = 0;
  if (H5Aread(attr.get(), H5T_NATIVE_INT64, &v) < 0) fail("cannot read attribute '" + name + "' of " + object);
  return v;
}

std::uint64_t File::get_uint(const std::string& object, const std::string& name) const {
  Handle attr = open_attribute(object, name, H5T_INTEGER);
  std::uint64_t v = 0;
  if (H5Aread(attr.get(), H5T_NATIVE_UINT64, &v) < 0) fail("cannot read attribute '" + name + "' of " + object);
  return v;
}

}  // namespace cmdp::h5
