#include "pdimpact/geometry/node_writer.hpp"

namespace pdimpact {

NodeWriter::NodeWriter(int count) {
  nodes_.count = count;
  nodes_.owned = count;
  nodes_.x = VectorField("pdimpact::x", count);
  nodes_.volume = ScalarField("pdimpact::volume", count);
  nodes_.material = IndexField("pdimpact::material", count);
  nodes_.region = IndexField("pdimpact::region", count);
  nodes_.layer = IndexField("pdimpact::layer", count);
  nodes_.fiber_angle = ScalarField("pdimpact::fiber_angle", count);
  nodes_.ply = PlaneField("pdimpact::ply", count);
  nodes_.global_id = IndexField("pdimpact::global_id", count);
  x_ = Kokkos::create_mirror_view(nodes_.x);
  volume_ = Kokkos::create_mirror_view(nodes_.volume);
  material_ = Kokkos::create_mirror_view(nodes_.material);
  region_ = Kokkos::create_mirror_view(nodes_.region);
  layer_ = Kokkos::create_mirror_view(nodes_.layer);
  angle_ = Kokkos::create_mirror_view(nodes_.fiber_angle);
  ply_ = Kokkos::create_mirror_view(nodes_.ply);
  id_ = Kokkos::create_mirror_view(nodes_.global_id);
}

void NodeWriter::set(int n, const Node& node) {
  x_(n, 0) = node.x;
  x_(n, 1) = node.y;
  x_(n, 2) = node.z;
  volume_(n) = node.volume;
  material_(n) = node.material;
  region_(n) = node.region;
  layer_(n) = node.layer;
  angle_(n) = node.fiber_angle;
  ply_(n, 0) = node.ply0;
  ply_(n, 1) = node.ply1;
  id_(n) = node.global_id;
}

Nodes NodeWriter::finish() {
  Kokkos::deep_copy(nodes_.x, x_);
  Kokkos::deep_copy(nodes_.volume, volume_);
  Kokkos::deep_copy(nodes_.material, material_);
  Kokkos::deep_copy(nodes_.region, region_);
  Kokkos::deep_copy(nodes_.layer, layer_);
  Kokkos::deep_copy(nodes_.fiber_angle, angle_);
  Kokkos::deep_copy(nodes_.ply, ply_);
  Kokkos::deep_copy(nodes_.global_id, id_);
  return nodes_;
}

}  // namespace pdimpact
