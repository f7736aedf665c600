#include "droplet_sph/core/H5Output.hpp"

#include <hdf5.h>

#include <algorithm>
#include <charconv>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>

namespace droplet_sph {
namespace {

static_assert(sizeof(long) >= sizeof(hid_t), "hid_t must fit in the long members");

constexpr hsize_t kTimeseriesChunk = 256;

// Owns one HDF5 id and closes it with the matching H5?close function.
class Handle {
public:
  using Closer = herr_t (*)(hid_t);
  Handle(hid_t id, Closer close) : id_(id), close_(close) {}
  Handle(Handle&& o) noexcept : id_(o.id_), close_(o.close_) { o.id_ = -1; }
  Handle& operator=(Handle&&) = delete;
  ~Handle() {
    if (id_ >= 0) close_(id_);
  }
  hid_t get() const { return id_; }
  hid_t release() {
    const hid_t id = id_;
    id_ = -1;
    return id;
  }

private:
  hid_t id_;
  Closer close_;
};

Handle own(hid_t id, Handle::Closer close, const std::string& error) {
  if (id < 0) throw H5Error(error);
  return Handle(id, close);
}

void check(herr_t status, const std::string& error) {
  if (status < 0) throw H5Error(error);
}

// File access without advisory file locks, so a file can be read (by us or by
// h5py/ParaView) while a run still has it open for writing.
Handle fileAccess(const std::string& error) {
  Handle fapl = own(H5Pcreate(H5P_FILE_ACCESS), H5Pclose, error);
#if H5_VERSION_GE(1, 10, 7)
  check(H5Pset_file_locking(fapl.get(), false, true), error);
#endif
  return fapl;
}

Handle openReadOnly(const char* fn, const std::string& file) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  const std::string where = std::string(fn) + ": " + file + ": ";
  Handle fapl = fileAccess(where + "cannot create file access list");
  return own(H5Fopen(file.c_str(), H5F_ACC_RDONLY, fapl.get()), H5Fclose,
             where + "cannot open file");
}

// Writes a whole 1-D dataset `name` in `group`.
// `lcpl` may ask for the intermediate groups of a path to be created.
void writeArray(hid_t group, const std::string& name, hid_t fileType, hid_t memType,
                const void* data, size_t count, const std::string& error, hid_t lcpl = H5P_DEFAULT) {
  const hsize_t dims[1] = {count};
  Handle space = own(H5Screate_simple(1, dims, nullptr), H5Sclose, error);
  Handle ds = own(H5Dcreate2(group, name.c_str(), fileType, space.get(), lcpl,
                             H5P_DEFAULT, H5P_DEFAULT),
                  H5Dclose, error);
  if (count > 0)
    check(H5Dwrite(ds.get(), memType, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), error);
}

template <class T>
std::vector<T> readArray(const char* fn, const std::string& file, const std::string& dataset,
                         hid_t memType, H5T_class_t expectedClass) {
  const std::string where = std::string(fn) + ": " + file + ": dataset '" + dataset + "': ";
  Handle f = openReadOnly(fn, file);
  Handle ds = own(H5Dopen2(f.get(), dataset.c_str(), H5P_DEFAULT), H5Dclose,
                  where + "not found");
  Handle type = own(H5Dget_type(ds.get()), H5Tclose, where + "cannot get type");
  if (H5Tget_class(type.get()) != expectedClass) throw H5Error(where + "unexpected type");
  Handle space = own(H5Dget_space(ds.get()), H5Sclose, where + "cannot get dataspace");
  if (H5Sget_simple_extent_ndims(space.get()) != 1) throw H5Error(where + "not 1-D");
  hsize_t dims[1] = {0};
  check(H5Sget_simple_extent_dims(space.get(), dims, nullptr), where + "cannot get size");
  std::vector<T> out(dims[0]);
  if (!out.empty())
    check(H5Dread(ds.get(), memType, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()),
          where + "read failed");
  return out;
}

// Opens attribute `name` on `object` and checks that it holds a single value.
Handle openAttribute(hid_t file, const std::string& object, const std::string& name,
                     const std::string& where) {
  Handle obj = own(H5Oopen(file, object.c_str(), H5P_DEFAULT), H5Oclose,
                   where + "object '" + object + "' not found");
  if (H5Aexists(obj.get(), name.c_str()) <= 0)
    throw H5Error(where + "no attribute '" + name + "' on '" + object + "'");
  Handle attr = own(H5Aopen(obj.get(), name.c_str(), H5P_DEFAULT), H5Aclose,
                    where + "cannot open attribute '" + name + "' on '" + object + "'");
  Handle space = own(H5Aget_space(attr.get()), H5Sclose, where + "cannot get dataspace");
  if (H5Sget_simple_extent_npoints(space.get()) != 1)
    throw H5Error(where + "attribute '" + name + "' on '" + object + "' is not a single value");
  return attr;
}

std::string formatDouble(double v) {
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);  // shortest round-trip form
  return std::string(buf, res.ptr);
}

std::string xmlEscape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
  return out;
}

// A variable-length string keeps the text in the global heap, so a long scene does not
// run into the 64 KiB object header limit.
void writeSceneAttribute(hid_t file, const std::string& sceneText, const std::string& error) {
  Handle type = own(H5Tcopy(H5T_C_S1), H5Tclose, error);
  check(H5Tset_size(type.get(), H5T_VARIABLE), error);
  check(H5Tset_cset(type.get(), H5T_CSET_UTF8), error);
  Handle space = own(H5Screate(H5S_SCALAR), H5Sclose, error);
  Handle attr = own(H5Acreate2(file, "scene", type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose, error);
  const char* text = sceneText.c_str();
  check(H5Awrite(attr.get(), type.get(), &text), error);
}

}  // namespace

std::filesystem::path xdmfPathFor(const std::string& h5Path) {
  return std::filesystem::path(h5Path).replace_extension(".xdmf");
}

void h5WriteFileAtomic(const std::string& path, const std::string& sceneText, const H5Arrays& data) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  const std::string tmp = path + ".tmp", where = "h5WriteFileAtomic: " + tmp + ": ";
  {
    Handle fapl = fileAccess(where + "cannot create file access list");
    Handle file = own(H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl.get()), H5Fclose,
                      where + "cannot create file");
    writeSceneAttribute(file.get(), sceneText, where + "cannot write attribute 'scene'");
    Handle lcpl = own(H5Pcreate(H5P_LINK_CREATE), H5Pclose, where + "cannot create link list");
    check(H5Pset_create_intermediate_group(lcpl.get(), 1), where + "cannot set link list");
    for (const auto& [name, v] : data.doubles)
      writeArray(file.get(), name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, v.data(), v.size(),
                 where + "cannot write '" + name + "'", lcpl.get());
    for (const auto& [name, v] : data.ints)
      writeArray(file.get(), name, H5T_STD_I32LE, H5T_NATIVE_INT32, v.data(), v.size(),
                 where + "cannot write '" + name + "'", lcpl.get());
    check(H5Fflush(file.get(), H5F_SCOPE_GLOBAL), where + "flush failed");
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) throw H5Error("h5WriteFileAtomic: cannot rename " + tmp + " to " + path + ": " + ec.message());
}

H5Output::H5Output(const std::string& path, const std::string& sceneText) : path_(path) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  const std::string where = "H5Output: " + path_ + ": ";
  if (xdmfPathFor(path_) == std::filesystem::path(path_))
    throw H5Error(where + "the file must not have the .xdmf extension");

  Handle fapl = fileAccess(where + "cannot create file access list");
  Handle file = own(H5Fcreate(path_.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl.get()),
                    H5Fclose, where + "cannot create file");

  writeSceneAttribute(file.get(), sceneText, where + "cannot write attribute 'scene'");
  for (const char* group : {"/timeseries", "/frames"})
    own(H5Gcreate2(file.get(), group, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose,
        where + "cannot create group " + group);
  check(H5Fflush(file.get(), H5F_SCOPE_GLOBAL), where + "flush failed");
  file_ = file.release();
}

H5Output::~H5Output() {
  for (long ds : columnSets_) H5Dclose(ds);
  if (file_ >= 0) H5Fclose(file_);
}

void H5Output::appendTimeseries(const std::vector<std::pair<std::string, double>>& row) {
  const std::string where = "H5Output: " + path_ + ": timeseries: ";
  if (row.empty()) throw H5Error(where + "empty row");

  if (columns_.empty()) {
    // First row: validate the names, then create one dataset per column.
    for (size_t i = 0; i < row.size(); ++i) {
      const std::string& name = row[i].first;
      if (name.empty() || name == "." || name.find('/') != std::string::npos)
        throw H5Error(where + "invalid column name '" + name + "'");
      for (size_t j = 0; j < i; ++j)
        if (row[j].first == name) throw H5Error(where + "duplicate column '" + name + "'");
    }
    const hsize_t dims[1] = {0}, maxDims[1] = {H5S_UNLIMITED}, chunk[1] = {kTimeseriesChunk};
    std::vector<Handle> created;
    for (const auto& [name, value] : row) {
      const std::string error = where + "cannot create dataset /timeseries/" + name;
      Handle space = own(H5Screate_simple(1, dims, maxDims), H5Sclose, error);
      Handle dcpl = own(H5Pcreate(H5P_DATASET_CREATE), H5Pclose, error);
      check(H5Pset_chunk(dcpl.get(), 1, chunk), error);
      created.push_back(own(H5Dcreate2(file_, ("/timeseries/" + name).c_str(),
                                       H5T_IEEE_F64LE, space.get(), H5P_DEFAULT,
                                       dcpl.get(), H5P_DEFAULT),
                            H5Dclose, error));
    }
    for (size_t i = 0; i < row.size(); ++i) {
      columns_.push_back(row[i].first);
      columnSets_.push_back(created[i].release());
    }
  }

  // Map each column to its value in this row; the order may differ from the first row.
  std::vector<const double*> values(columns_.size(), nullptr);
  for (const auto& [name, value] : row) {
    size_t c = 0;
    while (c < columns_.size() && columns_[c] != name) ++c;
    if (c == columns_.size()) throw H5Error(where + "unexpected column '" + name + "'");
    if (values[c]) throw H5Error(where + "duplicate column '" + name + "'");
    values[c] = &value;
  }
  for (size_t c = 0; c < columns_.size(); ++c)
    if (!values[c]) throw H5Error(where + "missing column '" + columns_[c] + "'");

  const hsize_t newSize[1] = {static_cast<hsize_t>(rows_) + 1};
  const hsize_t start[1] = {static_cast<hsize_t>(rows_)}, count[1] = {1};
  Handle memSpace = own(H5Screate_simple(1, count, nullptr), H5Sclose, where + "cannot create dataspace");
  for (size_t c = 0; c < columns_.size(); ++c) {
    const std::string error = where + "cannot append to /timeseries/" + columns_[c];
    check(H5Dset_extent(columnSets_[c], newSize), error);
    Handle fileSpace = own(H5Dget_space(columnSets_[c]), H5Sclose, error);
    check(H5Sselect_hyperslab(fileSpace.get(), H5S_SELECT_SET, start, nullptr, count, nullptr),
          error);
    check(H5Dwrite(columnSets_[c], H5T_NATIVE_DOUBLE, memSpace.get(), fileSpace.get(),
                   H5P_DEFAULT, values[c]),
          error);
  }
  ++rows_;
  check(H5Fflush(file_, H5F_SCOPE_GLOBAL), where + "flush failed");
}

int H5Output::writeFrame(const Frame& f) {
  const int index = frameCount();
  const std::string group = "/frames/" + std::to_string(index);
  const std::string where = "H5Output: " + path_ + ": " + group + ": ";

  const size_t n = f.x.size();
  const std::pair<const char*, size_t> sizes[] = {
      {"y", f.y.size()},   {"vx", f.vx.size()},       {"vy", f.vy.size()},
      {"p", f.p.size()},   {"rho", f.rho.size()},     {"phase", f.phase.size()},
      {"id", f.id.size()}};
  for (const auto& [name, size] : sizes)
    if (size != n)
      throw H5Error(where + "array '" + name + "' has " + std::to_string(size) +
                    " entries, 'x' has " + std::to_string(n));

  try {
    Handle g = own(H5Gcreate2(file_, group.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                   H5Gclose, where + "cannot create group");
    const std::pair<const char*, const std::vector<double>*> doubles[] = {
        {"x", &f.x}, {"y", &f.y}, {"vx", &f.vx}, {"vy", &f.vy}, {"p", &f.p}, {"rho", &f.rho}};
    for (const auto& [name, data] : doubles)
      writeArray(g.get(), name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, data->data(), n,
                 where + "cannot write dataset '" + name + "'");
    const std::pair<const char*, const std::vector<int32_t>*> ints[] = {
        {"phase", &f.phase}, {"id", &f.id}};
    for (const auto& [name, data] : ints)
      writeArray(g.get(), name, H5T_STD_I32LE, H5T_NATIVE_INT32, data->data(), n,
                 where + "cannot write dataset '" + name + "'");

    const std::string timeError = where + "cannot write attribute 'time'";
    Handle space = own(H5Screate(H5S_SCALAR), H5Sclose, timeError);
    Handle attr = own(H5Acreate2(g.get(), "time", H5T_IEEE_F64LE, space.get(), H5P_DEFAULT,
                                 H5P_DEFAULT),
                      H5Aclose, timeError);
    check(H5Awrite(attr.get(), H5T_NATIVE_DOUBLE, &f.time), timeError);
  } catch (const H5Error&) {
    // Drop the half-written group so the next frame can reuse the index.
    if (H5Lexists(file_, group.c_str(), H5P_DEFAULT) > 0)
      H5Ldelete(file_, group.c_str(), H5P_DEFAULT);
    throw;
  }
  check(H5Fflush(file_, H5F_SCOPE_GLOBAL), where + "flush failed");

  frameTimes_.emplace_back(f.time, n);
  writeXdmf();
  return index;
}

void H5Output::writeXdmf() const {
  namespace fs = std::filesystem;
  const fs::path xdmf = xdmfPathFor(path_);
  const std::string h5Name = xmlEscape(fs::path(path_).filename().string());

  std::ostringstream out;
  out << "<?xml version=\"1.0\" ?>\n"
      << "<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n"
      << "<Xdmf Version=\"3.0\">\n"
      << "  <Domain>\n"
      << "    <Grid Name=\"particles\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (size_t i = 0; i < frameTimes_.size(); ++i) {
    const std::string n = std::to_string(frameTimes_[i].second);
    const std::string prefix = h5Name + ":/frames/" + std::to_string(i) + "/";
    auto item = [&](const char* field, const char* type, int precision) {
      out << "<DataItem Dimensions=\"" << n << "\" NumberType=\"" << type
          << "\" Precision=\"" << precision << "\" Format=\"HDF\">" << prefix << field
          << "</DataItem>\n";
    };
    out << "      <Grid Name=\"frame_" << i << "\" GridType=\"Uniform\">\n"
        << "        <Time Value=\"" << formatDouble(frameTimes_[i].first) << "\"/>\n"
        << "        <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << n
        << "\" NodesPerElement=\"1\"/>\n"
        << "        <Geometry GeometryType=\"X_Y\">\n";
    for (const char* axis : {"x", "y"}) {
      out << "          ";
      item(axis, "Float", 8);
    }
    out << "        </Geometry>\n";
    const std::pair<const char*, bool> fields[] = {{"vx", true}, {"vy", true}, {"p", true},
                                                   {"rho", true}, {"phase", false},
                                                   {"id", false}};
    for (const auto& [field, isFloat] : fields) {
      out << "        <Attribute Name=\"" << field
          << "\" AttributeType=\"Scalar\" Center=\"Node\">\n          ";
      item(field, isFloat ? "Float" : "Int", isFloat ? 8 : 4);
      out << "        </Attribute>\n";
    }
    out << "      </Grid>\n";
  }
  out << "    </Grid>\n"
      << "  </Domain>\n"
      << "</Xdmf>\n";

  // Write next to the target and rename, so readers never see a partial file.
  const fs::path tmp = xdmf.string() + ".tmp";
  {
    std::ofstream file(tmp, std::ios::binary | std::ios::trunc);
    file << out.str();
    file.close();
    if (!file) throw H5Error("H5Output: " + path_ + ": cannot write " + tmp.string());
  }
  std::error_code ec;
  fs::rename(tmp, xdmf, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw H5Error("H5Output: " + path_ + ": cannot rename " + tmp.string() + " to " +
                  xdmf.string());
  }
}

std::vector<double> h5ReadDoubles(const std::string& file, const std::string& dataset) {
  return readArray<double>("h5ReadDoubles", file, dataset, H5T_NATIVE_DOUBLE, H5T_FLOAT);
}

bool h5HasRootLink(const std::string& file, const std::string& name) {
  Handle f = openReadOnly("h5HasRootLink", file);
  return H5Lexists(f.get(), name.c_str(), H5P_DEFAULT) > 0;
}

std::vector<int32_t> h5ReadInts(const std::string& file, const std::string& dataset) {
  return readArray<int32_t>("h5ReadInts", file, dataset, H5T_NATIVE_INT32, H5T_INTEGER);
}

double h5ReadDoubleAttribute(const std::string& file, const std::string& object,
                             const std::string& name) {
  const std::string where = "h5ReadDoubleAttribute: " + file + ": ";
  Handle f = openReadOnly("h5ReadDoubleAttribute", file);
  Handle attr = openAttribute(f.get(), object, name, where);
  const std::string error = where + "cannot read attribute '" + name + "' on '" + object + "'";
  Handle type = own(H5Aget_type(attr.get()), H5Tclose, error);
  if (H5Tget_class(type.get()) != H5T_FLOAT) throw H5Error(error + " (not a float)");
  double value = 0.0;
  check(H5Aread(attr.get(), H5T_NATIVE_DOUBLE, &value), error);
  return value;
}

std::string h5ReadStringAttribute(const std::string& file, const std::string& object,
                                  const std::string& name) {
  const std::string where = "h5ReadStringAttribute: " + file + ": ";
  Handle f = openReadOnly("h5ReadStringAttribute", file);
  Handle attr = openAttribute(f.get(), object, name, where);
  const std::string error = where + "cannot read attribute '" + name + "' on '" + object + "'";
  Handle fileType = own(H5Aget_type(attr.get()), H5Tclose, error);
  if (H5Tget_class(fileType.get()) != H5T_STRING) throw H5Error(error + " (not a string)");

  if (H5Tis_variable_str(fileType.get()) > 0) {
    Handle memType = own(H5Tcopy(H5T_C_S1), H5Tclose, error);
    check(H5Tset_size(memType.get(), H5T_VARIABLE), error);
    check(H5Tset_cset(memType.get(), H5Tget_cset(fileType.get())), error);
    char* text = nullptr;
    check(H5Aread(attr.get(), memType.get(), &text), error);
    std::string out = text ? text : "";
    H5free_memory(text);
    return out;
  }

  // Fixed length: read the raw bytes and strip the padding.
  const size_t size = H5Tget_size(fileType.get());
  std::string out(size, '\0');
  if (size > 0) check(H5Aread(attr.get(), fileType.get(), out.data()), error);
  if (H5Tget_strpad(fileType.get()) == H5T_STR_SPACEPAD)
    out.erase(out.find_last_not_of(' ') + 1);
  else
    out.erase(std::min(out.find('\0'), out.size()));
  return out;
}

}  // namespace droplet_sph
