#pragma once
// Output files are complete or absent: each is written under a temporary name and renamed into
// place only once it has been written and closed without error.
#include <functional>
#include <string>

namespace pdimpact::output {

/// Calls `write(temporary_path)` then renames the temporary to `path`. On any failure the
/// temporary is removed and a RunError names the file.
void write_atomically(const std::string& path,
                      const std::function<void(const std::string&)>& write);
/// The same for a file every MPI rank writes together (parallel HDF5): all ranks call `write`,
/// which must end with the file closed by all; rank 0 then renames it. `data_bytes`: what the
/// file's datasets hold (all ranks together); a file that would not fit in the free space is
/// refused before it is opened, as HDF5 cannot recover from a disk that fills while it closes
/// a file (it keeps the file open and can crash or hang when MPI ends). Collective.
void write_atomically_together(const std::string& path, double data_bytes,
                               const std::function<void(const std::string&)>& write);

/// Writes `text` to `path` atomically.
void write_text_atomically(const std::string& path, const std::string& text);

/// Creates a directory (and parents); RunError when impossible.
void make_directory(const std::string& path);

/// Whether `name` is one of the names a run writes (mesh.h5, snapshot_<8 digits>.h5, ...).
bool is_output_file_name(const std::string& name);

/// Removes the files an earlier run wrote into `directory`: those of our own names, and the
/// same names with .partial (files being written), so its stale snapshots cannot mix with a new
/// run's. Other files (a user's notes, downloads) stay.
void remove_previous_output(const std::string& directory);

}  // namespace pdimpact::output
