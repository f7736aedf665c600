#include "droplet_sph/core/H5Output.hpp"

#include "droplet_sph/core/Checkpoint.hpp"

#include <gtest/gtest.h>
#include <hdf5.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace droplet_sph;

namespace {

// Each test gets its own empty directory under the system temp dir.
class H5OutputTest : public ::testing::Test {
protected:
  void SetUp() override {
    const std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    dir_ = fs::temp_directory_path() /
           ("droplet_sph_h5_" + std::to_string(::getpid()) + "_" + test);
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    file_ = (dir_ / "run.h5").string();
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }

  fs::path dir_;
  std::string file_;
};

Frame frameA() {
  Frame f;
  f.time = 0.0375;
  f.x = {0.0, -1.5, 2.25e-3};
  f.y = {1.0, -0.1, 3.0e10};
  f.vx = {-2.5, 0.125, 1e-300};
  f.vy = {7.0, -7.0, 0.3};
  f.p = {101325.0, -12.75, 0.0};
  f.rho = {998.2, 1.204, 1000.0};
  f.phase = {0, 1, 2};
  f.id = {7, -3, std::numeric_limits<int32_t>::max()};
  return f;
}

Frame frameB() {
  Frame f;
  f.time = 1.0 / 3.0;
  f.x = {-4.0, 4.0};
  f.y = {0.5, -0.5};
  f.vx = {0.1, 0.2};
  f.vy = {-0.3, -0.4};
  f.p = {-1.0, 1.0};
  f.rho = {999.0, 1001.0};
  f.phase = {1, 0};
  f.id = {std::numeric_limits<int32_t>::min(), 42};
  return f;
}

void expectFrame(const std::string& file, int index, const Frame& f) {
  const std::string g = "/frames/" + std::to_string(index);
  SCOPED_TRACE(g);
  EXPECT_EQ(h5ReadDoubles(file, g + "/x"), f.x);
  EXPECT_EQ(h5ReadDoubles(file, g + "/y"), f.y);
  EXPECT_EQ(h5ReadDoubles(file, g + "/vx"), f.vx);
  EXPECT_EQ(h5ReadDoubles(file, g + "/vy"), f.vy);
  EXPECT_EQ(h5ReadDoubles(file, g + "/p"), f.p);
  EXPECT_EQ(h5ReadDoubles(file, g + "/rho"), f.rho);
  EXPECT_EQ(h5ReadInts(file, g + "/phase"), f.phase);
  EXPECT_EQ(h5ReadInts(file, g + "/id"), f.id);
  EXPECT_EQ(h5ReadDoubleAttribute(file, g, "time"), f.time);
}

std::string readText(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

const char* kScene =
    "name: \"sessile drop\"\n"
    "fluid:\n"
    "  rho: 998.2   # 'water'\n"
    "  sigma: 0.0728\n";

}  // namespace

TEST_F(H5OutputTest, RoundTripsTimeseriesFramesAndScene) {
  {
    H5Output out(file_, kScene);
    EXPECT_EQ(out.path(), file_);
    out.appendTimeseries({{"t", 0.0}, {"E_kin", -1.5}});
    out.appendTimeseries({{"t", 0.01}, {"E_kin", 2.75e-8}});
    out.appendTimeseries({{"E_kin", 3.0}, {"t", 0.02}});  // order may differ
    EXPECT_EQ(out.writeFrame(frameA()), 0);
    EXPECT_EQ(out.writeFrame(frameB()), 1);
    EXPECT_EQ(out.frameCount(), 2);

    // Readable through a second, read-only handle while the writer is still open.
    EXPECT_EQ(h5ReadDoubles(file_, "/timeseries/t"), (std::vector<double>{0.0, 0.01, 0.02}));
    EXPECT_EQ(h5ReadDoubles(file_, "/frames/1/x"), frameB().x);
  }

  EXPECT_EQ(h5ReadStringAttribute(file_, "/", "scene"), kScene);
  EXPECT_EQ(h5ReadDoubles(file_, "/timeseries/t"), (std::vector<double>{0.0, 0.01, 0.02}));
  EXPECT_EQ(h5ReadDoubles(file_, "/timeseries/E_kin"),
            (std::vector<double>{-1.5, 2.75e-8, 3.0}));
  expectFrame(file_, 0, frameA());
  expectFrame(file_, 1, frameB());
}

TEST_F(H5OutputTest, EmptySceneAndEmptyFrameRoundTrip) {
  {
    H5Output out(file_, "");
    EXPECT_EQ(out.writeFrame(Frame{}), 0);
  }
  EXPECT_EQ(h5ReadStringAttribute(file_, "/", "scene"), "");
  expectFrame(file_, 0, Frame{});
}

TEST_F(H5OutputTest, RejectsColumnSetMismatch) {
  H5Output out(file_, kScene);
  out.appendTimeseries({{"t", 0.0}, {"E_kin", 1.0}});

  auto expectThrowNaming = [&](const std::vector<std::pair<std::string, double>>& row,
                               const std::string& column) {
    try {
      out.appendTimeseries(row);
      ADD_FAILURE() << "no H5Error for a row missing/adding '" << column << "'";
    } catch (const H5Error& e) {
      EXPECT_NE(std::string(e.what()).find("'" + column + "'"), std::string::npos) << e.what();
    }
  };
  expectThrowNaming({{"t", 0.1}, {"E_pot", 1.0}}, "E_pot");             // renamed
  expectThrowNaming({{"t", 0.1}}, "E_kin");                             // missing
  expectThrowNaming({{"t", 0.1}, {"E_kin", 1.0}, {"n", 3.0}}, "n");     // extra
  expectThrowNaming({{"t", 0.1}, {"t", 0.2}}, "t");                     // duplicate
  EXPECT_THROW(out.appendTimeseries({}), H5Error);

  // Rejected rows leave nothing behind; a good row still appends.
  out.appendTimeseries({{"t", 0.1}, {"E_kin", 2.0}});
  EXPECT_EQ(h5ReadDoubles(file_, "/timeseries/t"), (std::vector<double>{0.0, 0.1}));
  EXPECT_EQ(h5ReadDoubles(file_, "/timeseries/E_kin"), (std::vector<double>{1.0, 2.0}));
}

TEST_F(H5OutputTest, RejectsBadColumnNames) {
  H5Output out(file_, kScene);
  EXPECT_THROW(out.appendTimeseries({{"a/b", 1.0}}), H5Error);
  EXPECT_THROW(out.appendTimeseries({{"", 1.0}}), H5Error);
  EXPECT_THROW(out.appendTimeseries({{"t", 1.0}, {"t", 2.0}}), H5Error);
}

TEST_F(H5OutputTest, RejectsMismatchedArrayLengths) {
  H5Output out(file_, kScene);
  Frame bad = frameA();
  bad.rho.pop_back();
  EXPECT_THROW(out.writeFrame(bad), H5Error);
  bad = frameA();
  bad.id.push_back(1);
  EXPECT_THROW(out.writeFrame(bad), H5Error);
  EXPECT_EQ(out.frameCount(), 0);
  EXPECT_EQ(out.writeFrame(frameA()), 0);  // the index was not used up
}

TEST_F(H5OutputTest, WritesXdmfIndex) {
  {
    H5Output out(file_, kScene);
    out.writeFrame(frameA());
    out.writeFrame(frameB());
  }
  const fs::path xdmf = dir_ / "run.xdmf";
  ASSERT_TRUE(fs::exists(xdmf));
  EXPECT_FALSE(fs::exists(dir_ / "run.xdmf.tmp"));
  const std::string text = readText(xdmf);
  EXPECT_NE(text.find("CollectionType=\"Temporal\""), std::string::npos);
  EXPECT_NE(text.find("TopologyType=\"Polyvertex\" NumberOfElements=\"3\""), std::string::npos);
  EXPECT_NE(text.find("TopologyType=\"Polyvertex\" NumberOfElements=\"2\""), std::string::npos);
  // Relative reference (basename only), so the .h5/.xdmf pair can be moved.
  EXPECT_NE(text.find(">run.h5:/frames/1/x<"), std::string::npos);
  EXPECT_NE(text.find(">run.h5:/frames/0/id<"), std::string::npos);
  EXPECT_EQ(text.find(dir_.string()), std::string::npos);

  std::vector<double> times;
  const std::regex timeRe("<Time Value=\"([^\"]+)\"");
  for (std::sregex_iterator it(text.begin(), text.end(), timeRe), end; it != end; ++it)
    times.push_back(std::stod((*it)[1].str()));
  EXPECT_EQ(times, (std::vector<double>{frameA().time, frameB().time}));
}

TEST_F(H5OutputTest, ReadHelpersThrowOnMissingObjects) {
  { H5Output out(file_, kScene); out.writeFrame(frameA()); }
  EXPECT_THROW(h5ReadDoubles(file_, "/frames/0/nope"), H5Error);
  EXPECT_THROW(h5ReadDoubles(file_, "/frames/5/x"), H5Error);
  EXPECT_THROW(h5ReadInts(file_, "/timeseries/t"), H5Error);
  EXPECT_THROW(h5ReadDoubleAttribute(file_, "/frames/0", "nope"), H5Error);
  EXPECT_THROW(h5ReadDoubleAttribute(file_, "/frames/9", "time"), H5Error);
  EXPECT_THROW(h5ReadStringAttribute(file_, "/", "nope"), H5Error);
  EXPECT_THROW(h5ReadDoubles((dir_ / "missing.h5").string(), "/x"), H5Error);
  EXPECT_THROW(h5ReadInts(file_, "/frames/0/x"), H5Error);  // float data is not read as int

  try {
    h5ReadDoubles(file_, "/frames/0/nope");
  } catch (const H5Error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(file_), std::string::npos) << msg;
    EXPECT_NE(msg.find("/frames/0/nope"), std::string::npos) << msg;
  }
}

// A snapshot (frames, no /format) given where a checkpoint is expected: the error names the
// kind of file, not the first dataset the reader misses.
TEST_F(H5OutputTest, ACheckpointReadOfASnapshotSaysItIsNotACheckpoint) {
  { H5Output out(file_, kScene); out.writeFrame(frameA()); }
  EXPECT_TRUE(h5HasRootLink(file_, "frames"));
  EXPECT_FALSE(h5HasRootLink(file_, "format"));
  try {
    readCheckpoint(file_);
    ADD_FAILURE() << "a snapshot was read as a checkpoint";
  } catch (const H5Error& e) {
    EXPECT_NE(std::string(e.what()).find("is a snapshot or run record (frames), not a checkpoint"), std::string::npos) << e.what();
  }
  EXPECT_THROW(h5HasRootLink((dir_ / "missing.h5").string(), "frames"), H5Error);
}

TEST_F(H5OutputTest, ReadsFixedLengthStringAttribute) {
  // Written with the plain C API, as other tools may do.
  const std::string text = "fixed: 'length'";
  hid_t file = H5Fcreate(file_.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, text.size() + 4);
  H5Tset_strpad(type, H5T_STR_NULLPAD);
  hid_t space = H5Screate(H5S_SCALAR);
  hid_t attr = H5Acreate2(file, "note", type, space, H5P_DEFAULT, H5P_DEFAULT);
  std::string buf = text + std::string(4, '\0');
  EXPECT_GE(H5Awrite(attr, type, buf.data()), 0);
  H5Aclose(attr);
  H5Sclose(space);
  H5Tclose(type);
  H5Fclose(file);

  EXPECT_EQ(h5ReadStringAttribute(file_, "/", "note"), text);
}

// A second process writes and then dies without closing the file: while it is
// alive the file must be readable, and afterwards everything flushed must be there.
TEST_F(H5OutputTest, ReadableWhileWriterAliveAndAfterCrash) {
  int ready[2], done[2];
  ASSERT_EQ(::pipe(ready), 0);
  ASSERT_EQ(::pipe(done), 0);
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    ::close(ready[0]);
    ::close(done[1]);
    int code = 0;
    try {
      auto* out = new H5Output(file_, kScene);  // never deleted: simulates a crash
      out->appendTimeseries({{"t", 0.5}, {"E_kin", -2.0}});
      out->writeFrame(frameA());
    } catch (...) {
      code = 1;
    }
    char c = 1;
    if (::write(ready[1], &c, 1) != 1) code = 2;
    if (::read(done[0], &c, 1) < 0) code = 3;  // wait until the parent has read
    ::_exit(code);
  }
  ::close(ready[1]);
  ::close(done[0]);
  char c = 0;
  const bool childReady = ::read(ready[0], &c, 1) == 1;
  if (childReady) {
    // No exception may escape here: the child waits for done[1] to close.
    EXPECT_NO_THROW({
      EXPECT_EQ(h5ReadDoubles(file_, "/timeseries/E_kin"), (std::vector<double>{-2.0}));
      expectFrame(file_, 0, frameA());
    });
    // Also with HDF5's default access (file locking on), as external tools open it.
    hid_t f = H5Fopen(file_.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    EXPECT_GE(f, 0) << "the open writer blocks a default read-only open";
    if (f >= 0) H5Fclose(f);
  }
  ::close(done[1]);
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(childReady);
  ASSERT_TRUE(WIFEXITED(status));
  ASSERT_EQ(WEXITSTATUS(status), 0);

  EXPECT_EQ(h5ReadStringAttribute(file_, "/", "scene"), kScene);
  EXPECT_EQ(h5ReadDoubles(file_, "/timeseries/t"), (std::vector<double>{0.5}));
  expectFrame(file_, 0, frameA());
  EXPECT_TRUE(fs::exists(dir_ / "run.xdmf"));
}
