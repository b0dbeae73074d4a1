#pragma once
// The few MPI operations pdimpact uses, over MPI_COMM_WORLD, or over this rank's group while a
// GroupScope lives (`pdimpact v50 --groups`: groups run different shots at once). Without
// MPI_Init (unit tests that never start MPI) every call behaves as on one rank. All calls
// except the rank and size queries are collective: every rank (of the group) must make them in
// the same order.
#include <cstdint>
#include <string>
#include <vector>

namespace pdimpact::comm {

int rank();
int size();
inline bool root() {
  return rank() == 0;
}

double sum(double local);
std::int64_t sum(std::int64_t local);
double min(double local);
double max(double local);
int max(int local);
int min(int local);

/// Every rank's `local` values, concatenated in rank order, on every rank.
std::vector<double> all_gather(const std::vector<double>& local);
std::vector<std::int64_t> all_gather(const std::vector<std::int64_t>& local);

/// Sends send[q] to rank q; returns what each rank q sent here, indexed by q.
std::vector<std::vector<double>> exchange(const std::vector<std::vector<double>>& send);
std::vector<std::vector<std::int64_t>> exchange(const std::vector<std::vector<std::int64_t>>& send);

/// Rank `from`'s text on every rank.
std::string broadcast(const std::string& text, int from);

/// Rank and size among all ranks, whatever group is current.
int world_rank();
int world_size();

/// How many of all ranks run on this host (collective over all ranks on the first call, which
/// GroupScope makes before it splits them).
int ranks_on_this_host();

/// Splits all ranks into `groups` groups of consecutive ranks; while the scope lives every call
/// above (and halo exchanges and parallel HDF5 files) works within this rank's group.
/// Collective over all ranks; `groups` at most world_size().
class GroupScope {
 public:
  explicit GroupScope(int groups);
  ~GroupScope();
  GroupScope(const GroupScope&) = delete;
  GroupScope& operator=(const GroupScope&) = delete;
  int group() const { return group_; }

 private:
  int group_ = 0;
};

/// Ends every rank at once with `code` (MPI_Abort): for errors only some ranks saw while others
/// may be waiting in a collective call. Returns on one rank without MPI.
void abort_all(int code);

}  // namespace pdimpact::comm
