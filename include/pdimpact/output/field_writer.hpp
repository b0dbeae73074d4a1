#pragma once
// Field snapshots in HDF5 with an XDMF index that ParaView opens (File > Open > fields.xdmf,
// "Xdmf Reader"). The node coordinates go to mesh.h5 once; each snapshot is its own file
// snapshot_<step>.h5, and fields.xdmf is rewritten after each, listing complete snapshots only.
// A rigid body (the impactor) gets its own index, impactor.xdmf: its triangulated surface in
// mesh.h5, its vertices and velocity at each snapshot. Every dataset carries its SI unit as the
// text attribute "units"; material and region ids their names ("names").
// Nodes are in global order. Under MPI every rank writes its block of rows (parallel/gather.hpp
// even_block) into the same files (parallel HDF5); rank 0 writes the index and the body.
// Collective.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "pdimpact/core/surface_mesh.hpp"
#include "pdimpact/core/types.hpp"

namespace pdimpact::output {

struct FieldData {
  std::string name;  // dataset name, e.g. "displacement"
  int components = 1;
  std::vector<double> values;  // node-major, this rank's block of rows x components
  std::string units;           // SI, e.g. "m/s"; "1" for a fraction
};

/// The mesh's static data, each vector this rank's block of rows.
struct MeshData {
  int node_count = 0;
  std::vector<double> coordinates, volume, material, region;
  // The set-up's per-node results: the bond constant with its calibration (PMB: the
  // micromodulus c; laminate nodes: their matrix bonds' c0) [N/m^6], the critical stretch s0
  // with any scatter (inf: never breaks) and the bonds stored at the node.
  std::vector<double> micromodulus, critical_stretch, stored_bonds;
  std::vector<std::string> material_names, region_names;  // by id
};

/// Where a rigid body is at a snapshot: its reference point (the one its surface's vertices
/// are relative to) and its velocity.
struct RigidBodyState {
  std::array<double, 3> position{}, velocity{};
};

class FieldWriter {
 public:
  /// Writes mesh.h5 into `directory`: the nodes and, if given, a rigid body's surface (relative
  /// to its reference point).
  FieldWriter(std::string directory, const MeshData& mesh,
              std::optional<SurfaceMesh> body = std::nullopt);

  /// Writes one snapshot and updates fields.xdmf (and impactor.xdmf with `body`, which a writer
  /// made with a body needs).
  void write(long step, double time, const std::vector<FieldData>& fields,
             const RigidBodyState* body = nullptr);

  /// A continued run (a restart) lists the snapshots of the run it continues, in
  /// `earlier_directory`, from before its own first one: at the next write, each earlier
  /// snapshot_<step>.h5 of a lower step that holds the same fields is linked (or copied) into
  /// this directory and indexed, so that fields.xdmf covers the whole run.
  void carry_over(std::string earlier_directory) { earlier_ = std::move(earlier_directory); }

  const std::string& directory() const { return directory_; }
  int node_count() const { return node_count_; }

 private:
  struct Entry {
    long step;
    double time;
    std::string file;
    std::vector<std::pair<std::string, int>> fields;
  };
  /// Root: the earlier run's snapshots before `step` with `fields` (carry_over).
  void adopt_earlier(long step, const std::vector<std::pair<std::string, int>>& fields);
  void write_xdmf() const;
  void write_body_xdmf() const;

  std::string directory_;
  int node_count_;
  std::optional<SurfaceMesh> body_;
  std::int64_t first_row_ = 0, rows_ = 0;  // this rank's block
  std::vector<Entry> snapshots_;
  std::string earlier_;  // carry_over's directory, until the next write
};

}  // namespace pdimpact::output
