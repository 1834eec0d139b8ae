#include "core/h5_file.h"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>

#include <H5DSpublic.h>

#include "core/atomic_file.h"
#include "core/checksum.h"
#include "core/error.h"

namespace nlgran::h5 {

namespace {
// Every file nlgran writes starts with a user block of kUserBlock bytes holding kMagic and the
// CRC-32 of everything after the block, as 8 hex digits, before the HDF5 image (HDF5 and h5py
// find the superblock at 512 and read the file as usual): a reader refuses a file with any
// changed or missing byte before HDF5 decodes it. (HDF5 1.10 crashes on some damaged
// metadata: a flipped bit that makes a chunk dimension 0 is divided by inside H5Dopen.)
constexpr std::size_t kUserBlock = 512;
constexpr char kMagic[] = "nlgran-crc32 ";
constexpr char kHdf5Signature[] = "\x89HDF\r\n\x1a\n";

/// The file: the user block with the checksum of `image`, then `image`.
std::vector<char> sealed(const std::vector<char>& image) {
  std::vector<char> out(kUserBlock, '\0');
  char header[32];
  std::snprintf(header, sizeof header, "%s%08x\n", kMagic, unsigned(crc32_of(image.data(), image.size())));
  std::memcpy(out.data(), header, std::strlen(header));
  out.insert(out.end(), image.begin(), image.end());
  return out;
}

/// Refuses a sealed file whose checksum does not match; a file without a user block (written
/// before the seal existed) passes unchecked.
void check_seal(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (!in.eof() && in.fail()) throw InputError(path + ": cannot be read");
  const std::size_t signature = sizeof kHdf5Signature - 1;
  if (bytes.size() >= signature && std::memcmp(bytes.data(), kHdf5Signature, signature) == 0) return;  // unsealed
  const std::size_t magic = sizeof kMagic - 1;
  const bool sealed = bytes.size() > kUserBlock && std::memcmp(bytes.data(), kMagic, magic) == 0;
  const bool hdf5_after_block =
      bytes.size() > kUserBlock + signature && std::memcmp(bytes.data() + kUserBlock, kHdf5Signature, signature) == 0;
  if (!sealed) {
    if (hdf5_after_block) throw InputError(path + ": damaged (its checksum header is unreadable)");
    return;  // not ours and not HDF5 at offset 0: H5Fis_hdf5 decides
  }
  unsigned stored = 0;
  if (std::sscanf(bytes.data() + magic, "%8x", &stored) != 1)
    throw InputError(path + ": damaged (its checksum header is unreadable)");
  if (crc32_of(bytes.data() + kUserBlock, bytes.size() - kUserBlock) != stored)
    throw InputError(path + ": damaged (its checksum does not match: a changed, missing or extra byte)");
}

struct Silence {
  Silence() { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }
};
void silence() {
  static Silence s;
}

/// Closes an HDF5 id with `Close` at scope exit.
template <herr_t (*Close)(hid_t)>
struct Owned {
  hid_t id;
  Owned(const Owned&) = delete;
  Owned& operator=(const Owned&) = delete;
  ~Owned() {
    if (id >= 0) Close(id);
  }
};
using Space = Owned<H5Sclose>;
using Type = Owned<H5Tclose>;
using Attr = Owned<H5Aclose>;
using Set = Owned<H5Dclose>;
}  // namespace

Handle& Handle::operator=(Handle&& o) noexcept {
  if (this != &o) {
    this->~Handle();
    id_ = o.id_, is_file_ = o.is_file_, file_ = std::move(o.file_),
    write_to_ = std::move(o.write_to_);
    o.id_ = -1;
  }
  return *this;
}

Handle::~Handle() {
  if (id_ < 0) return;
  if (is_file_)
    H5Fclose(id_);
  else
    H5Gclose(id_);
  id_ = -1;
}

void Handle::close() {
  if (id_ < 0) return;
  const hid_t id = id_;
  id_ = -1;
  if (!is_file_) {
    if (H5Gclose(id) < 0) fail("cannot close a group (disk full?)");
    return;
  }
  if (write_to_.empty()) {
    if (H5Fclose(id) < 0) fail("cannot close the file");
    return;
  }
  std::vector<char> image;
  if (H5Fflush(id, H5F_SCOPE_LOCAL) >= 0) {
    const ssize_t size = H5Fget_file_image(id, nullptr, 0);
    if (size > 0) {
      image.resize(std::size_t(size));
      if (H5Fget_file_image(id, image.data(), image.size()) != size) image.clear();
    }
  }
  const herr_t closed = H5Fclose(id);
  if (image.empty() || closed < 0) fail("cannot build the HDF5 file in memory");
  const std::vector<char> file = sealed(image);
  write_file_durably(write_to_, file.data(), file.size(), file_, "HDF5 file");
}

void Handle::fail(const std::string& what) const {
  throw InputError(file_ + ": " + what);
}

Handle create_file(const std::string& path, const std::string& shown_as) {
  silence();
  const std::string name = shown_as.empty() ? path : shown_as;
  // built in memory (no backing store): close() writes the image with checked writes
  Owned<H5Pclose> access{H5Pcreate(H5P_FILE_ACCESS)};
  if (access.id < 0 || H5Pset_fapl_core(access.id, 1 << 20, 0) < 0)
    throw InputError(name + ": cannot set up the HDF5 file access");
  // the root's attributes in dense storage: no 64 KiB limit on one (a long scene text)
  Owned<H5Pclose> creation{H5Pcreate(H5P_FILE_CREATE)};
  if (creation.id < 0 || H5Pset_attr_creation_order(creation.id, H5P_CRT_ORDER_TRACKED) < 0 ||
      H5Pset_attr_phase_change(creation.id, 0, 0) < 0)
    throw InputError(name + ": cannot set up the HDF5 file creation");
  hid_t f = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, creation.id, access.id);
  if (f < 0) throw InputError(name + ": cannot create HDF5 file");
  return Handle(f, true, name, path);
}

bool is_hdf5_file(const std::string& path) {
  silence();
  return H5Fis_hdf5(path.c_str()) > 0;
}

Handle open_file(const std::string& path) {
  silence();
  check_seal(path);
  if (!is_hdf5_file(path))
    throw InputError(path + ": not an HDF5 file (or cannot be read)");
  hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) throw InputError(path + ": cannot open HDF5 file");
  return Handle(f, true, path);
}

Handle Handle::group(const std::string& name) {
  if (has(name)) return open_group(name);
  hid_t g = H5Gcreate2(id_, name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  if (g < 0) fail("cannot create group " + name);
  return Handle(g, false, file_);
}

Handle Handle::open_group(const std::string& name) const {
  if (!has(name)) fail("missing group /" + name);
  hid_t g = H5Gopen2(id_, name.c_str(), H5P_DEFAULT);
  if (g < 0) fail("cannot open group " + name);
  return Handle(g, false, file_);
}

bool Handle::has(const std::string& path) const {
  // check each component so that a missing parent is not an error
  std::size_t pos = 0;
  while (true) {
    const std::size_t next = path.find('/', pos);
    const std::string part = path.substr(0, next);
    if (H5Lexists(id_, part.c_str(), H5P_DEFAULT) <= 0) return false;
    if (next == std::string::npos) return true;
    pos = next + 1;
  }
}

static void write_any(Handle& h, hid_t type, const std::string& name, const void* data,
                      std::size_t size, std::size_t rows) {
  hsize_t dims[2];
  int rank = 1;
  if (rows > 0) {
    dims[0] = rows;
    dims[1] = size / rows;
    rank = 2;
  } else {
    dims[0] = size;
  }
  Space space{H5Screate_simple(rank, dims, nullptr)};
  // chunked with the Fletcher32 checksum (chunks of at most 2^17 values); empty: contiguous
  Owned<H5Pclose> create{H5Pcreate(H5P_DATASET_CREATE)};
  if (create.id < 0) throw InputError(h.file() + ": cannot write dataset " + name);
  if (size > 0) {
    constexpr hsize_t kChunkValues = hsize_t(1) << 17;
    hsize_t chunk[2];
    if (rank == 1) {
      chunk[0] = std::min<hsize_t>(dims[0], kChunkValues);
    } else {
      chunk[1] = std::max<hsize_t>(1, dims[1]);
      chunk[0] = std::clamp<hsize_t>(kChunkValues / chunk[1], 1, std::max<hsize_t>(1, dims[0]));
    }
    if (H5Pset_chunk(create.id, rank, chunk) < 0 || H5Pset_fletcher32(create.id) < 0)
      throw InputError(h.file() + ": cannot write dataset " + name);
  }
  Set set{H5Dcreate2(h.id(), name.c_str(), type, space.id, H5P_DEFAULT, create.id, H5P_DEFAULT)};
  if (set.id < 0 || H5Dwrite(set.id, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0)
    throw InputError(h.file() + ": cannot write dataset " + name);
}

void Handle::write(const std::string& name, const std::vector<double>& v, std::size_t rows) {
  write_any(*this, H5T_NATIVE_DOUBLE, name, v.data(), v.size(), rows);
}
void Handle::write(const std::string& name, const std::vector<std::int64_t>& v, std::size_t rows) {
  write_any(*this, H5T_NATIVE_INT64, name, v.data(), v.size(), rows);
}
void Handle::write(const std::string& name, const std::vector<std::int8_t>& v) {
  write_any(*this, H5T_NATIVE_INT8, name, v.data(), v.size(), 0);
}
void Handle::write_scalar(const std::string& name, double v) {
  Space space{H5Screate(H5S_SCALAR)};
  Set set{H5Dcreate2(id_, name.c_str(), H5T_NATIVE_DOUBLE, space.id, H5P_DEFAULT, H5P_DEFAULT,
                     H5P_DEFAULT)};
  if (set.id < 0 || H5Dwrite(set.id, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, &v) < 0)
    fail("cannot write dataset " + name);
}

/// A scalar attribute holding `v` as a variable-length UTF-8 string (h5py reads it as str).
static bool write_string_attribute(hid_t object, const std::string& name, const std::string& v) {
  Type type{H5Tcopy(H5T_C_S1)};
  if (type.id < 0 || H5Tset_size(type.id, H5T_VARIABLE) < 0 || H5Tset_cset(type.id, H5T_CSET_UTF8) < 0)
    return false;
  Space space{H5Screate(H5S_SCALAR)};
  Attr a{H5Acreate2(object, name.c_str(), type.id, space.id, H5P_DEFAULT, H5P_DEFAULT)};
  const char* data = v.c_str();
  return a.id >= 0 && H5Awrite(a.id, type.id, &data) >= 0;
}

void Handle::attribute(const std::string& name, const std::string& v) {
  if (!write_string_attribute(id_, name, v)) fail("cannot write attribute " + name);
}

bool Handle::is_dataset(const std::string& name) const {
  if (!has(name)) return false;
  H5O_info_t info;
  return H5Oget_info_by_name2(id_, name.c_str(), &info, H5O_INFO_BASIC, H5P_DEFAULT) >= 0 &&
         info.type == H5O_TYPE_DATASET;
}

void Handle::describe(const std::string& dataset, const std::string& units, const std::string& description) {
  Set set{H5Dopen2(id_, dataset.c_str(), H5P_DEFAULT)};
  if (set.id < 0 || !write_string_attribute(set.id, "units", units) ||
      !write_string_attribute(set.id, "description", description))
    fail("cannot describe dataset " + dataset);
}

void Handle::make_scale(const std::string& dataset, const std::string& label) {
  Set set{H5Dopen2(id_, dataset.c_str(), H5P_DEFAULT)};
  if (set.id < 0 || H5DSset_scale(set.id, label.c_str()) < 0) fail("cannot make " + dataset + " a dimension scale");
}

void Handle::attach_scale(const std::string& dataset, const std::string& scale, unsigned dim) {
  Set set{H5Dopen2(id_, dataset.c_str(), H5P_DEFAULT)};
  Set s{H5Dopen2(id_, scale.c_str(), H5P_DEFAULT)};
  if (set.id < 0 || s.id < 0 || H5DSattach_scale(set.id, s.id, dim) < 0)
    fail("cannot attach the dimension scale " + scale + " to " + dataset);
}

void Handle::attribute(const std::string& name, double v) {
  Space space{H5Screate(H5S_SCALAR)};
  Attr a{H5Acreate2(id_, name.c_str(), H5T_NATIVE_DOUBLE, space.id, H5P_DEFAULT, H5P_DEFAULT)};
  if (a.id < 0 || H5Awrite(a.id, H5T_NATIVE_DOUBLE, &v) < 0) fail("cannot write attribute " + name);
}
void Handle::attribute(const std::string& name, std::int64_t v) {
  Space space{H5Screate(H5S_SCALAR)};
  Attr a{H5Acreate2(id_, name.c_str(), H5T_NATIVE_INT64, space.id, H5P_DEFAULT, H5P_DEFAULT)};
  if (a.id < 0 || H5Awrite(a.id, H5T_NATIVE_INT64, &v) < 0) fail("cannot write attribute " + name);
}

std::vector<double> Handle::read_doubles(const std::string& name,
                                         std::vector<std::size_t>* dims_out) const {
  if (!has(name)) fail("missing dataset " + name);
  Set set{H5Dopen2(id_, name.c_str(), H5P_DEFAULT)};
  if (set.id < 0) fail("cannot open dataset " + name);
  Space space{H5Dget_space(set.id)};
  const int rank = H5Sget_simple_extent_ndims(space.id);
  if (rank < 0 || rank > 2)
    fail("dataset " + name + " has rank " + std::to_string(rank) + " (expected 0, 1 or 2)");
  hsize_t dims[2] = {1, 1};
  if (rank > 0) H5Sget_simple_extent_dims(space.id, dims, nullptr);
  Type type{H5Dget_type(set.id)};
  if (H5Tget_class(type.id) != H5T_FLOAT && H5Tget_class(type.id) != H5T_INTEGER)
    fail("dataset " + name + " is not numeric");
  // a damaged shape must not make us allocate more than the file could hold (even compressed)
  hsize_t file_size = 0;
  {
    Owned<H5Fclose> file{H5Iget_file_id(set.id)};
    if (file.id < 0 || H5Fget_filesize(file.id, &file_size) < 0) file_size = 0;
  }
  const double values = rank == 0   ? 1.0
                        : rank == 1 ? double(dims[0])
                                    : double(dims[0]) * double(dims[1]);
  if (values > 64.0 * double(file_size) + 1e6)
    fail("dataset " + name + " claims more values than the file can hold (damaged file)");
  const std::size_t n = std::size_t(values);
  std::vector<double> v(n);
  if (n > 0 && H5Dread(set.id, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) < 0)
    fail("cannot read dataset " + name);
  if (dims_out) {
    dims_out->clear();
    for (int r = 0; r < rank; ++r) dims_out->push_back(dims[r]);
  }
  return v;
}

double Handle::read_scalar(const std::string& name) const {
  auto v = read_doubles(name);
  if (v.size() != 1) fail("dataset " + name + " is not a scalar");
  return v[0];
}

bool Handle::has_attribute(const std::string& name) const {
  return H5Aexists(id_, name.c_str()) > 0;
}

std::string Handle::read_string_attribute(const std::string& name) const {
  if (!has_attribute(name)) fail("missing attribute " + name);
  Attr a{H5Aopen(id_, name.c_str(), H5P_DEFAULT)};
  Type type{H5Aget_type(a.id)};
  if (H5Tget_class(type.id) != H5T_STRING) fail("attribute " + name + " is not a string");
  if (H5Tis_variable_str(type.id) > 0) {
    char* s = nullptr;
    Type mem{H5Tcopy(H5T_C_S1)};
    H5Tset_size(mem.id, H5T_VARIABLE);
    H5Tset_cset(mem.id, H5Tget_cset(type.id));  // h5py writes UTF-8; HDF5 will not convert
    if (H5Aread(a.id, mem.id, &s) < 0) fail("cannot read attribute " + name);
    std::string out = s ? s : "";
    H5free_memory(s);
    return out;
  }
  const std::size_t size = H5Tget_size(type.id);
  std::string out(size, '\0');
  if (H5Aread(a.id, type.id, out.data()) < 0) fail("cannot read attribute " + name);
  out.resize(out.find('\0') == std::string::npos ? size : out.find('\0'));
  return out;
}

double Handle::read_double_attribute(const std::string& name) const {
  if (!has_attribute(name)) fail("missing attribute " + name);
  Attr a{H5Aopen(id_, name.c_str(), H5P_DEFAULT)};
  double v = 0;
  if (H5Aread(a.id, H5T_NATIVE_DOUBLE, &v) < 0) fail("cannot read attribute " + name);
  return v;
}

std::vector<std::string> Handle::attribute_names() const {
  std::vector<std::string> names;
  hsize_t at = 0;
  H5Aiterate2(
      id_, H5_INDEX_NAME, H5_ITER_INC, &at,
      [](hid_t, const char* name, const H5A_info_t*, void* data) -> herr_t {
        static_cast<std::vector<std::string>*>(data)->push_back(name);
        return 0;
      },
      &names);
  return names;
}

std::vector<std::string> Handle::children() const {
  std::vector<std::string> names;
  H5Literate(
      id_, H5_INDEX_NAME, H5_ITER_INC, nullptr,
      [](hid_t, const char* name, const H5L_info_t*, void* data) -> herr_t {
        static_cast<std::vector<std::string>*>(data)->push_back(name);
        return 0;
      },
      &names);
  return names;
}

}  // namespace nlgran::h5
