#include "pdimpact/output/field_writer.hpp"

#include <cstdio>
#include <sstream>

#include "pdimpact/core/error.hpp"
#include "pdimpact/output/atomic_file.hpp"
#include "pdimpact/output/hdf5_file.hpp"
#include "pdimpact/parallel/comm.hpp"
#include "pdimpact/parallel/gather.hpp"

namespace pdimpact::output {

FieldWriter::FieldWriter(std::string directory, int node_count,
                         const std::vector<double>& coordinates, const std::vector<double>& volume,
                         const std::vector<double>& material, const std::vector<double>& region)
    : directory_(std::move(directory)), node_count_(node_count) {
  const RowBlock block = even_block(node_count, comm::rank(), comm::size());
  first_row_ = block.first;
  rows_ = block.count;
  if (comm::root()) make_directory(directory_);
  comm::max(0);  // the directory exists before any rank opens a file in it
  const std::vector<int> material_ids(material.begin(), material.end()),
      region_ids(region.begin(), region.end());
  // Each node a vertex cell (the Polyvertex topology's connectivity: the Xdmf3 readers draw
  // nothing without it).
  std::vector<int> vertices(rows_);
  for (std::int64_t k = 0; k < rows_; ++k) vertices[k] = static_cast<int>(first_row_ + k);
  write_atomically_together(directory_ + "/mesh.h5", [&](const std::string& path) {
    H5File file(path, H5File::Mode::Create, true);
    const hsize_t n = node_count_;
    file.dataset_rows("coordinates", H5T_NATIVE_DOUBLE, coordinates.data(), n, 3, first_row_,
                      rows_);
    file.dataset_rows("volume", H5T_NATIVE_DOUBLE, volume.data(), n, 1, first_row_, rows_);
    file.dataset_rows("material", H5T_NATIVE_INT, material_ids.data(), n, 1, first_row_, rows_);
    file.dataset_rows("region", H5T_NATIVE_INT, region_ids.data(), n, 1, first_row_, rows_);
    file.dataset_rows("vertices", H5T_NATIVE_INT, vertices.data(), n, 1, first_row_, rows_);
    file.close();
  });
}

void FieldWriter::write(long step, double time, const std::vector<FieldData>& fields) {
  char name[64];
  std::snprintf(name, sizeof name, "snapshot_%08ld.h5", step);
  const std::string path = directory_ + "/" + name;
  Entry entry{step, time, name, {}};
  write_atomically_together(path, [&](const std::string& temporary) {
    H5File file(temporary, H5File::Mode::Create, true);
    file.attribute("time", time);
    file.attribute("step", static_cast<double>(step));
    for (const auto& f : fields) {
      if (f.values.size() != static_cast<std::size_t>(rows_) * f.components) {
        throw RunError("field " + f.name + " has the wrong size");
      }
      file.dataset_rows(f.name, H5T_NATIVE_DOUBLE, f.values.data(), node_count_, f.components,
                        first_row_, rows_);
      entry.fields.emplace_back(f.name, f.components);
    }
    file.close();
  });
  snapshots_.push_back(entry);
  if (comm::root()) write_xdmf();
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
             {"volume", "Float\" Precision=\"8"}, {"material", "Int"}, {"region", "Int"}}) {
      x << "    <Attribute Name=\"" << field << "\" AttributeType=\"Scalar\" Center=\"Node\">\n"
        << "     <DataItem Dimensions=\"" << n << "\" NumberType=\"" << type
        << "\" Format=\"HDF\">mesh.h5:/" << field << "</DataItem>\n    </Attribute>\n";
    }
    x << "   </Grid>\n";
  }
  x << "  </Grid>\n </Domain>\n</Xdmf>\n";
  write_text_atomically(directory_ + "/fields.xdmf", x.str());
}

}  // namespace pdimpact::output
