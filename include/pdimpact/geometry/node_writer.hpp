#pragma once
// Fills a node array on the host, one node at a time, then hands it to the kernels' memory
// space: what the lattice generators share.
#include "pdimpact/geometry/nodes.hpp"

namespace pdimpact {

class NodeWriter {
 public:
  /// `count` nodes, all owned.
  explicit NodeWriter(int count);

  struct Node {
    double x, y, z;
    double volume;
    int material, region, layer;
    double fiber_angle;
    double ply0, ply1;  // in the layer's own plane
    int global_id;
  };
  void set(int n, const Node& node);
  /// The nodes, copied to the kernels' memory space.
  Nodes finish();

 private:
  Nodes nodes_;
  VectorField::HostMirror x_;
  ScalarField::HostMirror volume_, angle_;
  IndexField::HostMirror material_, region_, layer_, id_;
  PlaneField::HostMirror ply_;
};

}  // namespace pdimpact
