#include "pdimpact/parallel/comm.hpp"

#include <mpi.h>

#include <exception>

#include "pdimpact/parallel/mpi_communicator.hpp"

namespace pdimpact::comm {
namespace {

/// The communicator of every call: MPI_COMM_WORLD, or this rank's group inside a GroupScope.
MPI_Comm& current() {
  static MPI_Comm c = MPI_COMM_WORLD;
  return c;
}

bool active() {
  int started = 0, finished = 0;
  MPI_Initialized(&started);
  if (started) MPI_Finalized(&finished);
  return started && !finished;
}

template <class T>
T reduce(T local, MPI_Datatype type, MPI_Op op) {
  if (!active()) return local;
  T result;
  MPI_Allreduce(&local, &result, 1, type, op, current());
  return result;
}

template <class T>
MPI_Datatype type_of();
template <>
MPI_Datatype type_of<double>() {
  return MPI_DOUBLE;
}
template <>
MPI_Datatype type_of<std::int64_t>() {
  return MPI_INT64_T;
}

/// Every rank's `local`, concatenated in rank order, on every rank.
template <class T>
std::vector<T> gather_everywhere(const std::vector<T>& local) {
  if (!active() || size() == 1) return local;
  const int p = size();
  int n = static_cast<int>(local.size());
  std::vector<int> counts(p), displs(p, 0);
  MPI_Allgather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, current());
  for (int q = 1; q < p; ++q) displs[q] = displs[q - 1] + counts[q - 1];
  std::vector<T> all(displs[p - 1] + counts[p - 1]);
  MPI_Allgatherv(local.data(), n, type_of<T>(), all.data(), counts.data(), displs.data(),
                 type_of<T>(), current());
  return all;
}

template <class T>
std::vector<std::vector<T>> all_to_all(const std::vector<std::vector<T>>& send) {
  if (!active() || size() == 1) return send;
  const int p = size();
  std::vector<int> send_counts(p), recv_counts(p), send_displs(p, 0), recv_displs(p, 0);
  for (int q = 0; q < p; ++q) send_counts[q] = static_cast<int>(send[q].size());
  MPI_Alltoall(send_counts.data(), 1, MPI_INT, recv_counts.data(), 1, MPI_INT, current());
  for (int q = 1; q < p; ++q) {
    send_displs[q] = send_displs[q - 1] + send_counts[q - 1];
    recv_displs[q] = recv_displs[q - 1] + recv_counts[q - 1];
  }
  std::vector<T> out(send_displs[p - 1] + send_counts[p - 1]);
  std::vector<T> in(recv_displs[p - 1] + recv_counts[p - 1]);
  for (int q = 0; q < p; ++q)
    std::copy(send[q].begin(), send[q].end(), out.begin() + send_displs[q]);
  MPI_Alltoallv(out.data(), send_counts.data(), send_displs.data(), type_of<T>(), in.data(),
                recv_counts.data(), recv_displs.data(), type_of<T>(), current());
  std::vector<std::vector<T>> received(p);
  for (int q = 0; q < p; ++q) {
    received[q].assign(in.begin() + recv_displs[q], in.begin() + recv_displs[q] + recv_counts[q]);
  }
  return received;
}

}  // namespace

int rank() {
  if (!active()) return 0;
  int r = 0;
  MPI_Comm_rank(current(), &r);
  return r;
}

int size() {
  if (!active()) return 1;
  int p = 1;
  MPI_Comm_size(current(), &p);
  return p;
}

double sum(double local) {
  return reduce(local, MPI_DOUBLE, MPI_SUM);
}
std::int64_t sum(std::int64_t local) {
  return reduce(local, MPI_INT64_T, MPI_SUM);
}
double min(double local) {
  return reduce(local, MPI_DOUBLE, MPI_MIN);
}
double max(double local) {
  return reduce(local, MPI_DOUBLE, MPI_MAX);
}
int max(int local) {
  return reduce(local, MPI_INT, MPI_MAX);
}
int min(int local) {
  return reduce(local, MPI_INT, MPI_MIN);
}

std::vector<double> all_gather(const std::vector<double>& local) {
  return gather_everywhere(local);
}
std::vector<std::int64_t> all_gather(const std::vector<std::int64_t>& local) {
  return gather_everywhere(local);
}

std::vector<std::vector<double>> exchange(const std::vector<std::vector<double>>& send) {
  return all_to_all(send);
}
std::vector<std::vector<std::int64_t>> exchange(
    const std::vector<std::vector<std::int64_t>>& send) {
  return all_to_all(send);
}

std::string broadcast(const std::string& text, int from) {
  if (!active() || size() == 1) return text;
  int n = static_cast<int>(text.size());
  MPI_Bcast(&n, 1, MPI_INT, from, current());
  std::string out = rank() == from ? text : std::string(n, ' ');
  MPI_Bcast(out.data(), n, MPI_CHAR, from, current());
  return out;
}

MPI_Comm communicator() {
  return current();
}

int world_rank() {
  if (!active()) return 0;
  int r = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &r);
  return r;
}

int world_size() {
  if (!active()) return 1;
  int p = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &p);
  return p;
}

int ranks_on_this_host() {
  // Found once, over all ranks: a group (GroupScope) must never need a collective over all.
  static int count = 0;
  if (count > 0) return count;
  count = 1;
  if (!active() || world_size() == 1) return count;
  MPI_Comm host;
  MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, world_rank(), MPI_INFO_NULL, &host);
  MPI_Comm_size(host, &count);
  MPI_Comm_free(&host);
  return count;
}

GroupScope::GroupScope(int groups) {
  ranks_on_this_host();  // while every rank is here
  const int ranks = world_size();
  group_ = world_rank() * groups / ranks;  // consecutive ranks, sizes differing by at most one
  if (!active() || groups == 1) return;
  MPI_Comm group;
  MPI_Comm_split(MPI_COMM_WORLD, group_, world_rank(), &group);
  current() = group;
}

GroupScope::~GroupScope() {
  if (current() == MPI_COMM_WORLD) return;
  // Freeing is collective over the group: not while an error unwinds one rank of it.
  if (std::uncaught_exceptions() == 0) MPI_Comm_free(&current());
  current() = MPI_COMM_WORLD;
}

void abort_all(int code) {
  if (active() && world_size() > 1) MPI_Abort(MPI_COMM_WORLD, code);
}

}  // namespace pdimpact::comm
