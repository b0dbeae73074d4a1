#pragma once
// Field snapshots in HDF5 with an XDMF index that ParaView opens (File > Open > fields.xdmf,
// "Xdmf Reader"). The node coordinates go to mesh.h5 once; each snapshot is its own file
// snapshot_<step>.h5, and fields.xdmf is rewritten after each, listing complete snapshots only.
// Nodes are in global order. Under MPI every rank writes its block of rows (parallel/gather.hpp
// even_block) into the same files (parallel HDF5); rank 0 writes the index. Collective.
#include <cstdint>
#include <string>
#include <vector>

#include "pdimpact/core/types.hpp"

namespace pdimpact::output {

struct FieldData {
  std::string name;  // dataset name, e.g. "displacement"
  int components = 1;
  std::vector<double> values;  // node-major, this rank's block of rows x components
};

class FieldWriter {
 public:
  /// Writes mesh.h5 (coordinates, volume, material, region of `node_count` nodes; each
  /// argument this rank's block of rows) into `directory`.
  FieldWriter(std::string directory, int node_count, const std::vector<double>& coordinates,
              const std::vector<double>& volume, const std::vector<double>& material,
              const std::vector<double>& region);

  /// Writes one snapshot and updates fields.xdmf.
  void write(long step, double time, const std::vector<FieldData>& fields);

  const std::string& directory() const { return directory_; }
  int node_count() const { return node_count_; }

 private:
  struct Entry {
    long step;
    double time;
    std::string file;
    std::vector<std::pair<std::string, int>> fields;
  };
  void write_xdmf() const;

  std::string directory_;
  int node_count_;
  std::int64_t first_row_ = 0, rows_ = 0;  // this rank's block
  std::vector<Entry> snapshots_;
};

}  // namespace pdimpact::output
