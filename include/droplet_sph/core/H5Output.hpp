// HDF5 output of a run: /timeseries/<name>, /frames/<index>/<field>, the scene text
// as a root attribute, and an XDMF index so ParaView opens the frames.
#pragma once
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace droplet_sph {

struct H5Error : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// One particle snapshot. All arrays have the same length (the particle count).
struct Frame {
  double time = 0.0;
  std::vector<double> x, y, vx, vy, p, rho;
  std::vector<int32_t> phase, id;
};

// Writes run.h5 incrementally. Every append/write is followed by H5Fflush, so a run
// that dies later leaves a readable file with everything written so far.
class H5Output {
public:
  // Creates (truncates) the file; `sceneText` is stored as root attribute "scene".
  H5Output(const std::string& path, const std::string& sceneText);
  ~H5Output();
  H5Output(const H5Output&) = delete;
  H5Output& operator=(const H5Output&) = delete;

  // One row of /timeseries: each name is a 1-D extendible float64 dataset
  // /timeseries/<name>. The first call fixes the set of names; a later row with a
  // different set throws H5Error.
  void appendTimeseries(const std::vector<std::pair<std::string, double>>& row);

  // Writes /frames/<index>/{x,y,vx,vy,p,rho} (float64), {phase,id} (int32), with a
  // float64 attribute "time" on the group; index counts from 0. Also rewrites the
  // XDMF file next to the .h5 (same stem, .xdmf). Returns the index.
  int writeFrame(const Frame& f);

  int frameCount() const { return static_cast<int>(frameTimes_.size()); }
  const std::string& path() const { return path_; }

private:
  void writeXdmf() const;

  std::string path_;
  long file_ = -1;  // hid_t, kept as long to keep hdf5.h out of this header
  std::vector<std::string> columns_;
  std::vector<long> columnSets_;
  long rows_ = 0;
  std::vector<std::pair<double, size_t>> frameTimes_;  // time, particle count
};

// A whole file at once: root string attribute "scene" and 1-D datasets by path (groups
// created as needed), written to `path`.tmp and renamed over `path`, so that a crash never
// leaves a half-written file in its place.
struct H5Arrays {
  std::vector<std::pair<std::string, std::vector<double>>> doubles;
  std::vector<std::pair<std::string, std::vector<int32_t>>> ints;
};
void h5WriteFileAtomic(const std::string& path, const std::string& sceneText, const H5Arrays& data);

// The XDMF index H5Output::writeFrame keeps beside an .h5 (same stem, .xdmf), for ParaView.
std::filesystem::path xdmfPathFor(const std::string& h5Path);

// Read-back helpers (tests, tools). Throw H5Error on a missing object.
std::vector<double> h5ReadDoubles(const std::string& file, const std::string& dataset);
std::vector<int32_t> h5ReadInts(const std::string& file, const std::string& dataset);
double h5ReadDoubleAttribute(const std::string& file, const std::string& object,
                             const std::string& name);
std::string h5ReadStringAttribute(const std::string& file, const std::string& object,
                                  const std::string& name);
// Whether `file` (which must open as HDF5) has a link `name` in its root group.
bool h5HasRootLink(const std::string& file, const std::string& name);

}  // namespace droplet_sph
