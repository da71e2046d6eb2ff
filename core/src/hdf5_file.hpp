#pragma once
// The HDF5 files Tsuchi writes (field snapshots, checkpoints) and reads back (checkpoints):
// created exclusively under a temporary name, never through a link, and renamed into place.
#include <fcntl.h>
#include <hdf5.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "tsuchi/error.hpp"
#include "tsuchi/types.hpp"

namespace tsuchi::detail {

// Create `tmp` anew (O_CREAT | O_EXCL | O_NOFOLLOW): whatever is at that name already, a
// leftover of a killed run or a planted link, is unlinked (the link itself, never its target)
// and the file made fresh; `create` returns a handle or a negative value with errno set.
template <class Create>
auto create_exclusive(const std::string& tmp, Create create) {
  auto handle = create();
  if (handle < 0 && errno == EEXIST && ::unlink(tmp.c_str()) == 0) handle = create();
  if (handle < 0)
    throw RunError("cannot create " + tmp + ": " + std::strerror(errno) +
                   " (check the output folder's permissions and free space)");
  return handle;
}

inline void rename_into_place(const std::string& tmp, const std::string& path) {
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) throw RunError("cannot rename " + tmp + " to " + path + ": " + ec.message());
}

// The HDF5 type of a C++ element type, in memory and in the file (little-endian).
template <class T>
struct H5Type;
template <>
struct H5Type<double> {
  static hid_t memory() { return H5T_NATIVE_DOUBLE; }
  static hid_t file() { return H5T_IEEE_F64LE; }
};
template <>
struct H5Type<std::int32_t> {
  static hid_t memory() { return H5T_NATIVE_INT32; }
  static hid_t file() { return H5T_STD_I32LE; }
};
template <>
struct H5Type<std::uint8_t> {
  static hid_t memory() { return H5T_NATIVE_UINT8; }
  static hid_t file() { return H5T_STD_U8LE; }
};

class H5File {
 public:
  // A new file (H5F_ACC_EXCL: never through a link or over a file already there).
  explicit H5File(const std::string& path) {
    id_ = create_exclusive(path, [&] {
      errno = 0;
      const hid_t id = H5Fcreate(path.c_str(), H5F_ACC_EXCL, H5P_DEFAULT, H5P_DEFAULT);
      if (id < 0 && errno == 0) errno = EEXIST;  // HDF5 may not leave open()'s errno
      return id;
    });
  }
  // An existing file, to read; id() < 0 where it is not a readable HDF5 file.
  struct ForReading {};
  H5File(const std::string& path, ForReading) {
    id_ = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  }
  H5File(const H5File&) = delete;
  H5File& operator=(const H5File&) = delete;
  ~H5File() {
    if (id_ >= 0) H5Fclose(id_);
  }
  hid_t id() const { return id_; }
  void close() {
    if (id_ >= 0 && H5Fclose(id_) < 0) throw RunError("closing an HDF5 file failed");
    id_ = -1;
  }
  // A dataset of rows x columns values (columns 1: one dimension). A name with '/' makes its
  // groups.
  template <class T>
  void write(const std::string& name, const T* data, Index rows, int columns = 1) {
    hsize_t dims[2] = {static_cast<hsize_t>(rows), static_cast<hsize_t>(columns)};
    hid_t space = H5Screate_simple(columns == 1 ? 1 : 2, dims, nullptr);
    hid_t links = H5Pcreate(H5P_LINK_CREATE);
    H5Pset_create_intermediate_group(links, 1);
    hid_t set =
        H5Dcreate2(id_, name.c_str(), H5Type<T>::file(), space, links, H5P_DEFAULT, H5P_DEFAULT);
    const herr_t status =
        set >= 0 && rows * columns > 0
            ? H5Dwrite(set, H5Type<T>::memory(), H5S_ALL, H5S_ALL, H5P_DEFAULT, data)
            : (set >= 0 ? 0 : -1);
    if (set >= 0) H5Dclose(set);
    H5Pclose(links);
    H5Sclose(space);
    if (status < 0) throw RunError("writing HDF5 dataset " + name + " failed (disk full?)");
  }
  void attribute(const std::string& name, double value) {
    hid_t space = H5Screate(H5S_SCALAR);
    hid_t attr = H5Acreate2(id_, name.c_str(), H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT);
    H5Awrite(attr, H5T_NATIVE_DOUBLE, &value);
    H5Aclose(attr);
    H5Sclose(space);
  }
  // A text attribute (a variable-length UTF-8 string: h5py reads it as a str) of the file
  // (`object` "") or of one of its datasets.
  void attribute(const std::string& object, const std::string& name, const std::string& text) {
    const hid_t target = object.empty() ? H5Gopen2(id_, "/", H5P_DEFAULT)
                                        : H5Dopen2(id_, object.c_str(), H5P_DEFAULT);
    const hid_t type = H5Tcopy(H5T_C_S1);
    H5Tset_size(type, H5T_VARIABLE);
    H5Tset_cset(type, H5T_CSET_UTF8);
    const hid_t space = H5Screate(H5S_SCALAR);
    const hid_t attr = H5Acreate2(target, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT);
    const char* value = text.c_str();
    const herr_t status = attr >= 0 ? H5Awrite(attr, type, &value) : -1;
    if (attr >= 0) H5Aclose(attr);
    H5Sclose(space);
    H5Tclose(type);
    if (object.empty())
      H5Gclose(target);
    else if (target >= 0)
      H5Dclose(target);
    if (status < 0) throw RunError("writing HDF5 attribute " + object + "/" + name + " failed");
  }
  // Whether dataset `name` (a path of groups) exists.
  bool has(const std::string& name) const {
    for (std::size_t slash = name.find('/'); slash != std::string::npos;
         slash = name.find('/', slash + 1))
      if (H5Lexists(id_, name.substr(0, slash).c_str(), H5P_DEFAULT) <= 0) return false;
    return H5Lexists(id_, name.c_str(), H5P_DEFAULT) > 0;
  }
  // Every value of dataset `name` into `values`; false where it is missing or unreadable.
  template <class T>
  bool read(const std::string& name, std::vector<T>& values) const {
    if (!has(name)) return false;
    const hid_t set = H5Dopen2(id_, name.c_str(), H5P_DEFAULT);
    if (set < 0) return false;
    const hid_t space = H5Dget_space(set);
    const hssize_t n = space >= 0 ? H5Sget_simple_extent_npoints(space) : -1;
    bool ok = n >= 0;
    if (ok) {
      values.resize(static_cast<std::size_t>(n));
      ok = n == 0 ||
           H5Dread(set, H5Type<T>::memory(), H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()) >= 0;
    }
    if (space >= 0) H5Sclose(space);
    H5Dclose(set);
    return ok;
  }

 private:
  hid_t id_ = -1;
};

}  // namespace tsuchi::detail
