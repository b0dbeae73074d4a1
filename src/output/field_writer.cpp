#include "pdimpact/output/field_writer.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "pdimpact/core/error.hpp"
#include "pdimpact/output/atomic_file.hpp"
#include "pdimpact/output/hdf5_file.hpp"
#include "pdimpact/parallel/comm.hpp"
#include "pdimpact/parallel/gather.hpp"

namespace pdimpact::output {

namespace {

/// "0 = name0, 1 = name1, ..." for the "names" attribute of an id dataset.
std::string id_names(const std::vector<std::string>& names) {
  std::string text;
  for (std::size_t k = 0; k < names.size(); ++k) {
    text += (k ? ", " : "") + std::to_string(k) + " = " + names[k];
  }
  return text;
}

}  // namespace

FieldWriter::FieldWriter(std::string directory, const MeshData& mesh,
                         std::optional<SurfaceMesh> body)
    : directory_(std::move(directory)), node_count_(mesh.node_count), body_(std::move(body)) {
  const RowBlock block = even_block(node_count_, comm::rank(), comm::size());
  first_row_ = block.first;
  rows_ = block.count;
  if (comm::root()) make_directory(directory_);
  comm::max(0);  // the directory exists before any rank opens a file in it
  const std::vector<int> material_ids(mesh.material.begin(), mesh.material.end()),
      region_ids(mesh.region.begin(), mesh.region.end()),
      bond_counts(mesh.stored_bonds.begin(), mesh.stored_bonds.end());
  // Each node a vertex cell (the Polyvertex topology's connectivity: the Xdmf3 readers draw
  // nothing without it).
  std::vector<int> vertices(rows_);
  for (std::int64_t k = 0; k < rows_; ++k) vertices[k] = static_cast<int>(first_row_ + k);
  // Per node: coordinates, volume, micromodulus, critical stretch (doubles); material, region,
  // vertex, stored bonds (ints).
  const double mesh_bytes =
      node_count_ * (6 * 8.0 + 4 * 4.0) +
      (body_ ? body_->points.size() * 8.0 + body_->triangles.size() * 4.0 : 0);
  write_atomically_together(directory_ + "/mesh.h5", mesh_bytes, [&](const std::string& path) {
    H5File file(path, H5File::Mode::Create, true);
    const hsize_t n = node_count_;
    file.dataset_rows("coordinates", H5T_NATIVE_DOUBLE, mesh.coordinates.data(), n, 3, first_row_,
                      rows_);
    file.dataset_rows("volume", H5T_NATIVE_DOUBLE, mesh.volume.data(), n, 1, first_row_, rows_);
    file.dataset_rows("material", H5T_NATIVE_INT, material_ids.data(), n, 1, first_row_, rows_);
    file.dataset_rows("region", H5T_NATIVE_INT, region_ids.data(), n, 1, first_row_, rows_);
    file.dataset_rows("vertices", H5T_NATIVE_INT, vertices.data(), n, 1, first_row_, rows_);
    file.dataset_rows("micromodulus", H5T_NATIVE_DOUBLE, mesh.micromodulus.data(), n, 1, first_row_,
                      rows_);
    file.dataset_rows("critical_stretch", H5T_NATIVE_DOUBLE, mesh.critical_stretch.data(), n, 1,
                      first_row_, rows_);
    file.dataset_rows("stored_bonds", H5T_NATIVE_INT, bond_counts.data(), n, 1, first_row_, rows_);
    file.text_attribute("/coordinates", "units", "m");
    file.text_attribute("/micromodulus", "units", "N/m^6");
    file.text_attribute("/volume", "units", "m^3");
    file.text_attribute("/material", "names", id_names(mesh.material_names));
    file.text_attribute("/region", "names", id_names(mesh.region_names));
    if (body_) {
      // The body is one block, written by rank 0.
      const hsize_t points = body_->points.size() / 3, facets = body_->triangles.size() / 3;
      const bool root = comm::root();
      file.dataset_rows("impactor_surface", H5T_NATIVE_DOUBLE, body_->points.data(), points, 3, 0,
                        root ? points : 0);
      file.dataset_rows("impactor_triangles", H5T_NATIVE_INT, body_->triangles.data(), facets, 3, 0,
                        root ? facets : 0);
      file.text_attribute("/impactor_surface", "units", "m");
    }
    file.close();
  });
}

void FieldWriter::write(long step, double time, const std::vector<FieldData>& fields,
                        const RigidBodyState* body) {
  char name[64];
  std::snprintf(name, sizeof name, "snapshot_%08ld.h5", step);
  const std::string path = directory_ + "/" + name;
  Entry entry{step, time, name, {}};
  double bytes = body_ ? 2 * body_->points.size() * 8.0 : 0;  // impactor points, velocities
  for (const auto& f : fields) bytes += 8.0 * node_count_ * f.components;
  write_atomically_together(path, bytes, [&](const std::string& temporary) {
    H5File file(temporary, H5File::Mode::Create, true);
    file.attribute("time", time);
    file.integer_attribute("step", step);
    for (const auto& f : fields) {
      if (f.values.size() != static_cast<std::size_t>(rows_) * f.components) {
        throw RunError("field " + f.name + " has the wrong size");
      }
      file.dataset_rows(f.name, H5T_NATIVE_DOUBLE, f.values.data(), node_count_, f.components,
                        first_row_, rows_);
      file.text_attribute("/" + f.name, "units", f.units);
      entry.fields.emplace_back(f.name, f.components);
    }
    if (body_) {
      if (!body) throw RunError("snapshot " + path + " has no impactor state");
      const std::size_t points = body_->points.size() / 3;
      std::vector<double> where(3 * points), velocity(3 * points);
      for (std::size_t k = 0; k < 3 * points; ++k) {
        where[k] = body->position[k % 3] + body_->points[k];
        velocity[k] = body->velocity[k % 3];
      }
      const hsize_t rows = comm::root() ? points : 0;
      file.dataset_rows("impactor_points", H5T_NATIVE_DOUBLE, where.data(), points, 3, 0, rows);
      file.dataset_rows("impactor_velocity", H5T_NATIVE_DOUBLE, velocity.data(), points, 3, 0,
                        rows);
      file.text_attribute("/impactor_points", "units", "m");
      file.text_attribute("/impactor_velocity", "units", "m/s");
    }
    file.close();
  });
  if (!earlier_.empty()) {
    if (comm::root()) adopt_earlier(step, entry.fields);
    earlier_.clear();
  }
  snapshots_.push_back(entry);
  if (comm::root()) {
    write_xdmf();
    if (body_) write_body_xdmf();
  }
}

void FieldWriter::adopt_earlier(long step, const std::vector<std::pair<std::string, int>>& fields) {
  namespace fs = std::filesystem;
  std::vector<Entry> found;
  std::error_code ec;
  for (const auto& file : fs::directory_iterator(earlier_, ec)) {
    const std::string name = file.path().filename().string();
    long at = -1;
    char canonical[64] = "";
    if (std::sscanf(name.c_str(), "snapshot_%ld", &at) == 1) {
      std::snprintf(canonical, sizeof canonical, "snapshot_%08ld.h5", at);
    }
    if (name != canonical || !(at < step)) continue;
    Entry e{at, 0.0, name, fields};
    try {  // on rank 0 only: a file it cannot read is left out, not fatal
      H5File h5(file.path().string(), H5File::Mode::Read);
      bool same = h5.has_attribute("time");
      for (const auto& f : fields) same &= h5.has_dataset(f.first);
      if (body_) same &= h5.has_dataset("impactor_points") && h5.has_dataset("impactor_velocity");
      if (!same) continue;
      e.time = h5.read_attribute("time");
    } catch (const RunError&) {
      continue;
    }
    const fs::path to = fs::path(directory_) / name;
    fs::remove(to, ec);
    fs::create_hard_link(file.path(), to, ec);
    if (ec) fs::copy_file(file.path(), to, ec);
    if (ec)
      throw RunError("cannot carry " + file.path().string() + " over into " + directory_ + ": " +
                     ec.message());
    found.push_back(e);
  }
  std::sort(found.begin(), found.end(),
            [](const Entry& a, const Entry& b) { return a.step < b.step; });
  snapshots_.insert(snapshots_.begin(), found.begin(), found.end());
}

void FieldWriter::write_xdmf() const {
  std::ostringstream x;
  x.precision(17);
  const int n = node_count_;
  x << "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n <Domain>\n"
    << "  <Grid Name=\"pdimpact\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (const auto& s : snapshots_) {
    x << "   <Grid Name=\"step " << s.step << "\" GridType=\"Uniform\">\n"
      << "    <Time Value=\"" << s.time << "\"/>\n"
      << "    <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << n
      << "\" NodesPerElement=\"1\">\n"
      << "     <DataItem Dimensions=\"" << n << "\" NumberType=\"Int\" Precision=\"4\" "
      << "Format=\"HDF\">mesh.h5:/vertices</DataItem>\n    </Topology>\n"
      << "    <Geometry GeometryType=\"XYZ\">\n"
      << "     <DataItem Dimensions=\"" << n << " 3\" NumberType=\"Float\" Precision=\"8\" "
      << "Format=\"HDF\">mesh.h5:/coordinates</DataItem>\n    </Geometry>\n";
    for (const auto& [field, components] : s.fields) {
      x << "    <Attribute Name=\"" << field << "\" AttributeType=\""
        << (components == 3 ? "Vector" : "Scalar") << "\" Center=\"Node\">\n"
        << "     <DataItem Dimensions=\"" << n
        << (components > 1 ? " " + std::to_string(components) : "")
        << "\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">" << s.file << ":/" << field
        << "</DataItem>\n    </Attribute>\n";
    }
    for (const auto& [field, type] : std::vector<std::pair<std::string, std::string>>{
             {"volume", "Float\" Precision=\"8"},
             {"material", "Int"},
             {"region", "Int"},
             {"micromodulus", "Float\" Precision=\"8"},
             {"critical_stretch", "Float\" Precision=\"8"},
             {"stored_bonds", "Int"}}) {
      x << "    <Attribute Name=\"" << field << "\" AttributeType=\"Scalar\" Center=\"Node\">\n"
        << "     <DataItem Dimensions=\"" << n << "\" NumberType=\"" << type
        << "\" Format=\"HDF\">mesh.h5:/" << field << "</DataItem>\n    </Attribute>\n";
    }
    x << "   </Grid>\n";
  }
  x << "  </Grid>\n </Domain>\n</Xdmf>\n";
  write_text_atomically(directory_ + "/fields.xdmf", x.str());
}

void FieldWriter::write_body_xdmf() const {
  std::ostringstream x;
  x.precision(17);
  const std::size_t points = body_->points.size() / 3, facets = body_->triangles.size() / 3;
  x << "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n <Domain>\n"
    << "  <Grid Name=\"impactor\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (const auto& s : snapshots_) {
    x << "   <Grid Name=\"step " << s.step << "\" GridType=\"Uniform\">\n"
      << "    <Time Value=\"" << s.time << "\"/>\n"
      << "    <Topology TopologyType=\"Triangle\" NumberOfElements=\"" << facets << "\">\n"
      << "     <DataItem Dimensions=\"" << facets << " 3\" NumberType=\"Int\" Precision=\"4\" "
      << "Format=\"HDF\">mesh.h5:/impactor_triangles</DataItem>\n    </Topology>\n"
      << "    <Geometry GeometryType=\"XYZ\">\n"
      << "     <DataItem Dimensions=\"" << points << " 3\" NumberType=\"Float\" Precision=\"8\" "
      << "Format=\"HDF\">" << s.file << ":/impactor_points</DataItem>\n    </Geometry>\n"
      << "    <Attribute Name=\"velocity\" AttributeType=\"Vector\" Center=\"Node\">\n"
      << "     <DataItem Dimensions=\"" << points << " 3\" NumberType=\"Float\" Precision=\"8\" "
      << "Format=\"HDF\">" << s.file << ":/impactor_velocity</DataItem>\n    </Attribute>\n"
      << "   </Grid>\n";
  }
  x << "  </Grid>\n </Domain>\n</Xdmf>\n";
  write_text_atomically(directory_ + "/impactor.xdmf", x.str());
}

}  // namespace pdimpact::output
