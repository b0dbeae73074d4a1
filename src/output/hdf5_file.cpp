#include "pdimpact/output/hdf5_file.hpp"

#include <exception>

#include "pdimpact/core/error.hpp"
#include "pdimpact/parallel/comm.hpp"
#include "pdimpact/parallel/mpi_communicator.hpp"

namespace pdimpact::output {
namespace {

/// Selects rows [first, first + count) of a dataset's `file_space` (`rank` 1 or 2, `cols` per
/// row); returns the matching memory space (close it with H5Sclose).
hid_t select_rows(hid_t file_space, int rank, hsize_t cols, hsize_t first, hsize_t count) {
  const hsize_t start[2] = {first, 0}, block[2] = {count, cols};
  const hid_t memory_space = H5Screate_simple(rank, block, nullptr);
  if (count > 0) {
    H5Sselect_hyperslab(file_space, H5S_SELECT_SET, start, nullptr, block, nullptr);
  } else {
    H5Sselect_none(file_space);
    H5Sselect_none(memory_space);
  }
  return memory_space;
}

}  // namespace

H5File::H5File(const std::string& path, Mode mode, bool shared)
    : path_(path), parallel_(shared && comm::size() > 1) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // errors are reported by us, once
  hid_t access = H5P_DEFAULT;
  if (parallel_) {
#ifdef H5_HAVE_PARALLEL
    access = H5Pcreate(H5P_FILE_ACCESS);
    H5Pset_fapl_mpio(access, comm::communicator(), MPI_INFO_NULL);
#else
    throw RunError("cannot write " + path +
                   " from several MPI ranks: this build's HDF5 is serial (build against "
                   "parallel HDF5, e.g. Debian's libhdf5-openmpi-dev)");
#endif
  }
  id_ = mode == Mode::Create ? H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, access)
                             : H5Fopen(path.c_str(), H5F_ACC_RDONLY, access);
  if (access != H5P_DEFAULT) H5Pclose(access);
  if (!all_ranks_ok(id_ >= 0)) {
    id_ = -1;  // not closed: a collective close with a rank that has no file would hang
    throw RunError(std::string(mode == Mode::Create ? "cannot create" : "cannot open") +
                   " HDF5 file " + path);
  }
}

H5File::~H5File() {
  // While an error unwinds this rank, the others may be in another collective call: closing
  // (collective under MPI-IO) would hang both. The error ends every rank (main.cpp) instead.
  if (id_ >= 0 && !(parallel_ && std::uncaught_exceptions() > 0)) H5Fclose(id_);
}

bool H5File::all_ranks_ok(bool ok) const {
  return parallel_ ? comm::min(ok ? 1 : 0) == 1 : ok;
}

void H5File::dataset_rows(const std::string& name, hid_t type, const void* data, hsize_t rows,
                          hsize_t cols, hsize_t first, hsize_t count) {
  const hsize_t dims[2] = {rows, cols};
  const int rank = cols > 1 ? 2 : 1;
  const hid_t file_space = H5Screate_simple(rank, dims, nullptr);
  const hid_t memory_space = select_rows(file_space, rank, cols, first, count);
  hid_t transfer = H5P_DEFAULT;
#ifdef H5_HAVE_PARALLEL
  if (parallel_) {
    transfer = H5Pcreate(H5P_DATASET_XFER);
    H5Pset_dxpl_mpio(transfer, H5FD_MPIO_COLLECTIVE);
  }
#endif
  // Every collective step only where every rank got through the one before (a full file
  // system may fail one rank's part alone).
  const hid_t set =
      H5Dcreate2(id_, name.c_str(), type, file_space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  const bool created = all_ranks_ok(set >= 0);
  const bool written =
      created && all_ranks_ok(H5Dwrite(set, type, memory_space, file_space, transfer, data) >= 0);
  const bool closed = set >= 0 && created && all_ranks_ok(H5Dclose(set) >= 0);
  if (transfer != H5P_DEFAULT) H5Pclose(transfer);
  H5Sclose(memory_space);
  H5Sclose(file_space);
  if (!written || !closed) {
    throw RunError("cannot write dataset /" + name + " to " + path_ + " (is the disk full?)");
  }
}

void H5File::scalar_attribute(const std::string& object, const std::string& name, hid_t type,
                              const void* value) {
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t attr = H5Acreate_by_name(id_, object.c_str(), name.c_str(), type, space, H5P_DEFAULT,
                                       H5P_DEFAULT, H5P_DEFAULT);
  const bool created = all_ranks_ok(attr >= 0);
  const bool written = created && all_ranks_ok(H5Awrite(attr, type, value) >= 0);
  if (attr >= 0 && created) H5Aclose(attr);
  H5Sclose(space);
  if (!written) throw RunError("cannot write attribute " + name + " of " + object + " to " + path_);
}

void H5File::attribute(const std::string& name, double value) {
  scalar_attribute("/", name, H5T_NATIVE_DOUBLE, &value);
}

void H5File::integer_attribute(const std::string& name, long long value) {
  scalar_attribute("/", name, H5T_NATIVE_LLONG, &value);
}

void H5File::text_attribute(const std::string& object, const std::string& name,
                            const std::string& value) {
  const hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, H5T_VARIABLE);
  H5Tset_cset(type, H5T_CSET_UTF8);
  const char* text = value.c_str();
  try {
    scalar_attribute(object, name, type, &text);
  } catch (...) {
    H5Tclose(type);
    throw;
  }
  H5Tclose(type);
}

void H5File::read(const std::string& name, hid_t type, void* data, hsize_t rows,
                  hsize_t cols) const {
  read_rows(name, type, data, rows, cols, 0, rows);
}

void H5File::read_rows(const std::string& name, hid_t type, void* data, hsize_t rows, hsize_t cols,
                       hsize_t first, hsize_t count) const {
  const hid_t set = H5Dopen2(id_, name.c_str(), H5P_DEFAULT);
  if (set < 0) throw RunError(path_ + " has no dataset /" + name);
  const hid_t file_space = H5Dget_space(set);
  hsize_t dims[2] = {0, 0};
  const int rank = H5Sget_simple_extent_dims(file_space, dims, nullptr);
  const bool shape_ok =
      rank == (cols > 1 ? 2 : 1) && dims[0] == rows && (cols <= 1 || dims[1] == cols);
  herr_t status = -1;
  if (shape_ok) {
    const hid_t memory_space = select_rows(file_space, rank, cols, first, count);
    status = H5Dread(set, type, memory_space, file_space, H5P_DEFAULT, data);
    H5Sclose(memory_space);
  }
  H5Sclose(file_space);
  H5Dclose(set);
  if (!shape_ok) throw RunError(path_ + ": dataset /" + name + " does not fit this model");
  if (status < 0) throw RunError("cannot read dataset /" + name + " from " + path_);
}

hsize_t H5File::rows(const std::string& name) const {
  const hid_t set = H5Dopen2(id_, name.c_str(), H5P_DEFAULT);
  if (set < 0) throw RunError(path_ + " has no dataset /" + name);
  const hid_t space = H5Dget_space(set);
  hsize_t dims[2] = {0, 0};
  H5Sget_simple_extent_dims(space, dims, nullptr);
  H5Sclose(space);
  H5Dclose(set);
  return dims[0];
}

bool H5File::has_attribute(const std::string& name) const {
  return H5Aexists(id_, name.c_str()) > 0;
}

bool H5File::has_dataset(const std::string& name) const {
  return H5Lexists(id_, name.c_str(), H5P_DEFAULT) > 0;
}

double H5File::read_attribute(const std::string& name) const {
  const hid_t attr = H5Aopen(id_, name.c_str(), H5P_DEFAULT);
  if (attr < 0) throw RunError(path_ + " has no attribute " + name);
  double value = 0;
  const herr_t status = H5Aread(attr, H5T_NATIVE_DOUBLE, &value);
  H5Aclose(attr);
  if (status < 0) throw RunError("cannot read attribute " + name + " from " + path_);
  return value;
}

void H5File::close() {
  const bool closed = all_ranks_ok(H5Fclose(id_) >= 0);
  id_ = -1;
  if (!closed) throw RunError("cannot close HDF5 file " + path_ + " (is the disk full?)");
}

}  // namespace pdimpact::output
