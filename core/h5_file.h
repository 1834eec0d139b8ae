#pragma once
// A thin RAII layer over the HDF5 C API (serial build): files, groups, 1D/2D datasets and
// scalar attributes (strings as variable-length UTF-8), units, descriptions and dimension scales. Errors become InputError naming the file and the object.
// Written files use the HDF5 1.8 object format (attributes of any size: the scene text) and
// store every non-empty dataset chunked with the Fletcher32 checksum, so a damaged file is
// refused on reading instead of read as numbers. A written file is built in memory (HDF5's core
// driver) and reaches the disk only in close(), through checked writes, fsync and close: HDF5
// never meets a disk error itself (after a failed H5Fclose it crashed at exit). A file whose
// close() was not called (an error on the way) never reaches the disk.
#include <hdf5.h>

#include <cstdint>
#include <string>
#include <vector>

namespace nlgran::h5 {

/// An owned HDF5 handle (file or group).
class Handle {
 public:
  Handle() = default;
  Handle(hid_t id, bool is_file, std::string file, std::string write_to = "")
      : id_(id), is_file_(is_file), file_(std::move(file)), write_to_(std::move(write_to)) {}
  Handle(Handle&& o) noexcept { *this = std::move(o); }
  Handle& operator=(Handle&& o) noexcept;
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  ~Handle();

  hid_t id() const { return id_; }
  const std::string& file() const { return file_; }

  /// Close, checking that everything reached the file (flush and close): throws on failure.
  void close();

  Handle group(const std::string& name);              ///< create (or open) a child group
  Handle open_group(const std::string& name) const;   ///< open an existing child group
  bool has(const std::string& path) const;

  void write(const std::string& name, const std::vector<double>& v, std::size_t rows = 0);
  void write(const std::string& name, const std::vector<std::int64_t>& v, std::size_t rows = 0);
  void write(const std::string& name, const std::vector<std::int8_t>& v);  ///< flags 0/1
  void write_scalar(const std::string& name, double v);
  /// The `units` and `description` attributes of a dataset of this group.
  void describe(const std::string& dataset, const std::string& units, const std::string& description);
  /// Make a 1D dataset a dimension scale; attach one (a path from this group, or absolute) to
  /// dimension `dim` of a dataset (h5py: dataset.dims[dim][0]).
  void make_scale(const std::string& dataset, const std::string& label);
  void attach_scale(const std::string& dataset, const std::string& scale, unsigned dim);
  bool is_dataset(const std::string& name) const;
  void attribute(const std::string& name, const std::string& v);
  void attribute(const std::string& name, double v);
  void attribute(const std::string& name, std::int64_t v);

  std::vector<double> read_doubles(const std::string& name, std::vector<std::size_t>* dims = nullptr) const;
  double read_scalar(const std::string& name) const;
  std::string read_string_attribute(const std::string& name) const;
  double read_double_attribute(const std::string& name) const;
  bool has_attribute(const std::string& name) const;
  std::vector<std::string> attribute_names() const;
  std::vector<std::string> children() const;

 private:
  [[noreturn]] void fail(const std::string& what) const;
  hid_t id_ = -1;
  bool is_file_ = false;
  std::string file_;
  std::string write_to_;  ///< a file being written: built in memory, written here by close()
};

/// Create (truncate) `path`; errors name `shown_as` (the target of an atomic write, not its
/// temporary) when given.
Handle create_file(const std::string& path, const std::string& shown_as = "");
/// Is `path` an HDF5 file (at offset 0 or after a user block, as nlgran's sealed files)?
bool is_hdf5_file(const std::string& path);
Handle open_file(const std::string& path);    ///< read-only

}  // namespace nlgran::h5
