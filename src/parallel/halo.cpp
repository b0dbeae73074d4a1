#include "pdimpact/parallel/halo.hpp"

#include "pdimpact/parallel/mpi_communicator.hpp"

namespace pdimpact {

void Halo::exchange(double* data, int components) const {
  Kokkos::fence();  // the field's last kernel has finished writing the owned rows
  std::size_t total = 0;
  for (const auto& n : neighbors_) total += n.send.size();
  buffer_.resize(total * components);
  std::vector<MPI_Request> requests;
  requests.reserve(2 * neighbors_.size());
  for (const auto& n : neighbors_) {
    requests.emplace_back();
    MPI_Irecv(data + static_cast<std::size_t>(n.receive_begin) * components,
              n.receive_count * components, MPI_DOUBLE, n.rank, 0, comm::communicator(),
              &requests.back());
  }
  std::size_t at = 0;
  for (const auto& n : neighbors_) {
    double* out = buffer_.data() + at;
    for (std::size_t k = 0; k < n.send.size(); ++k) {
      const double* row = data + static_cast<std::size_t>(n.send[k]) * components;
      for (int c = 0; c < components; ++c) out[k * components + c] = row[c];
    }
    const int count = static_cast<int>(n.send.size()) * components;
    requests.emplace_back();
    MPI_Isend(out, count, MPI_DOUBLE, n.rank, 0, comm::communicator(), &requests.back());
    at += n.send.size() * components;
    doubles_sent_ += count;
  }
  MPI_Waitall(static_cast<int>(requests.size()), requests.data(), MPI_STATUSES_IGNORE);
}

}  // namespace pdimpact
