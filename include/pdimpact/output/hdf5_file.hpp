#pragma once
// A small RAII wrapper over the HDF5 C API for the flat files pdimpact writes and reads: named
// datasets (1-D or N x k, written and read in blocks of rows, by one rank or by all together
// with MPI-IO), scalar attributes on the root group and text attributes (units, names). Every
// failure is a RunError naming the file and the dataset.
#include <hdf5.h>

#include <string>
#include <vector>

namespace pdimpact::output {

class H5File {
 public:
  enum class Mode { Create, Read };
  /// `shared`: every MPI rank opens the same file (MPI-IO; every call below is then collective)
  /// and writes its rows with dataset_rows. On one rank an ordinary file.
  H5File(const std::string& path, Mode mode, bool shared = false);
  ~H5File();
  H5File(const H5File&) = delete;
  H5File& operator=(const H5File&) = delete;

  /// A rows x cols dataset of which this rank writes rows [first, first + count) from `data`.
  void dataset_rows(const std::string& name, hid_t type, const void* data, hsize_t rows,
                    hsize_t cols, hsize_t first, hsize_t count);
  void attribute(const std::string& name, double value);
  void integer_attribute(const std::string& name, long long value);
  /// A text attribute of the dataset or group `object` (e.g. "/" or "/coordinates").
  void text_attribute(const std::string& object, const std::string& name, const std::string& value);
  /// Reads a dataset into `data` (rows x cols elements of `type`); the shape must match.
  void read(const std::string& name, hid_t type, void* data, hsize_t rows, hsize_t cols) const;
  /// Reads rows [first, first + count) of a rows x cols dataset; the shape must match.
  void read_rows(const std::string& name, hid_t type, void* data, hsize_t rows, hsize_t cols,
                 hsize_t first, hsize_t count) const;
  double read_attribute(const std::string& name) const;
  /// The number of rows of a dataset.
  hsize_t rows(const std::string& name) const;
  bool has_attribute(const std::string& name) const;
  bool has_dataset(const std::string& name) const;
  /// Closes the file, reporting a failure (the destructor cannot).
  void close();

 private:
  std::string path_;
  hid_t id_ = -1;
  bool parallel_ = false;  // opened with MPI-IO by every rank
  /// `ok` on every rank (collective when parallel_).
  bool all_ranks_ok(bool ok) const;
  void scalar_attribute(const std::string& object, const std::string& name, hid_t type,
                        const void* value);
};

}  // namespace pdimpact::output
