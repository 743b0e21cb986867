// The run's output file (HDF5) and its XDMF companion: write, reopen with the HDF5 C API, check.
#include <doctest/doctest.h>
#include <hdf5.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "overtop/output/hdf5_writer.hpp"
#include "overtop/output/xdmf.hpp"

namespace fs = std::filesystem;
using namespace overtop;

namespace {

/// A fresh, empty directory for one test, removed at the end.
struct TempDir {
  fs::path path;
  TempDir() {
    static int counter = 0;
    path = fs::temp_directory_path() /
           ("overtop_test_output_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
  std::string file(const std::string& name) const { return (path / name).string(); }
};

/// An HDF5 identifier closed at the end of the scope.
struct H5Id {
  hid_t id;
  herr_t (*closer)(hid_t);
  ~H5Id() {
    if (id >= 0) closer(id);
  }
};

std::vector<hsize_t> dataset_dims(hid_t file, const std::string& path) {
  H5Id d{H5Dopen2(file, path.c_str(), H5P_DEFAULT), H5Dclose};
  REQUIRE_MESSAGE(d.id >= 0, path);
  H5Id space{H5Dget_space(d.id), H5Sclose};
  std::vector<hsize_t> dims(static_cast<std::size_t>(H5Sget_simple_extent_ndims(space.id)));
  H5Sget_simple_extent_dims(space.id, dims.data(), nullptr);
  return dims;
}

template <class T>
std::vector<T> read_dataset(hid_t file, const std::string& path, hid_t memory_type) {
  std::size_t n = 1;
  for (hsize_t d : dataset_dims(file, path)) n *= static_cast<std::size_t>(d);
  std::vector<T> values(n);
  H5Id d{H5Dopen2(file, path.c_str(), H5P_DEFAULT), H5Dclose};
  if (n > 0) REQUIRE(H5Dread(d.id, memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()) >= 0);
  return values;
}

std::string read_string_attribute(hid_t file, const std::string& object, const std::string& name) {
  H5Id attr{H5Aopen_by_name(file, object.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT),
            H5Aclose};
  REQUIRE_MESSAGE(attr.id >= 0, object << " @" << name);
  H5Id type{H5Tcopy(H5T_C_S1), H5Tclose};
  H5Tset_size(type.id, H5T_VARIABLE);
  H5Tset_cset(type.id, H5T_CSET_UTF8);
  char* text = nullptr;
  REQUIRE(H5Aread(attr.id, type.id, &text) >= 0);
  std::string value(text != nullptr ? text : "");
  H5free_memory(text);
  return value;
}

template <class T>
T read_attribute(hid_t file, const std::string& object, const std::string& name,
                 hid_t memory_type) {
  H5Id attr{H5Aopen_by_name(file, object.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT),
            H5Aclose};
  REQUIRE_MESSAGE(attr.id >= 0, object << " @" << name);
  T value{};
  REQUIRE(H5Aread(attr.id, memory_type, &value) >= 0);
  return value;
}

long long complete_flag(hid_t file) {
  return read_attribute<long long>(file, "/", "complete", H5T_NATIVE_LLONG);
}

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// A small particle set whose values are easy to check: x = 10 k + i, and so on.
struct Particles {
  std::vector<double> x, y;
  std::vector<float> u, v, rho, p;
  std::vector<std::int8_t> type;
  std::vector<std::int32_t> id;
  explicit Particles(std::size_t n, int k) {
    for (std::size_t i = 0; i < n; ++i) {
      const double f = static_cast<double>(i);
      x.push_back(10.0 * k + f);
      y.push_back(0.5 * f);
      u.push_back(static_cast<float>(f));
      v.push_back(-static_cast<float>(f));
      rho.push_back(1000.0f + static_cast<float>(i));
      p.push_back(9.81f * static_cast<float>(i));
      type.push_back(static_cast<std::int8_t>(i % 4));
      id.push_back(static_cast<std::int32_t>(100 + i));
    }
  }
  SnapshotView view(double time) const {
    return {time,     x.size(),   x.data(), y.data(),    u.data(),
            v.data(), rho.data(), p.data(), type.data(), id.data()};
  }
};

std::vector<SeriesColumn> test_columns() {
  return {{"time", "s", "simulated time", 1},
          {"gauges", "m", "free-surface elevation at the gauges", 3},
          {"dt", "s", "time step", 1}};
}

std::vector<double> test_row(int r) {
  const double t = 0.1 * r;
  return {t, 1.0 + r, 2.0 + r, 3.0 + r, 1e-4 * (r + 1)};
}

int open_object_count() { return static_cast<int>(H5Fget_obj_count(H5F_OBJ_ALL, H5F_OBJ_ALL)); }

}  // namespace

TEST_CASE("output: hdf5 file round-trip (series, snapshots, attributes, xdmf)") {
  TempDir dir;
  const std::string path = dir.file("run.h5");
  const int rows = 5;
  {
    Hdf5Writer w(path, false);
    CHECK(fs::exists(path + ".partial"));
    CHECK_FALSE(fs::exists(path));
    CHECK(w.current_path() == path + ".partial");
    w.set_attribute("case_text", "[case]\nname = \"tiny\"  # ünïcode\n");
    w.set_attribute("c0", 24.5, "m/s");
    w.set_attribute("particles", 42LL);
    w.set_attribute("c0", 25.0, "m/s");  // replaces
    w.define_series(test_columns());
    for (int r = 0; r < 3; ++r) w.append_series(test_row(r));
    const Particles a(4, 0), b(3, 1);
    w.write_snapshot(a.view(0.0));
    for (int r = 3; r < rows; ++r) w.append_series(test_row(r));
    w.write_snapshot(b.view(0.1));
    w.write_array("/geometry/bed/x", {0.0, 1.5, 3.0}, "m");
    w.write_array("/geometry/bed/x", {0.0, 2.0}, "m");  // replaces
    w.finish(true, "complete");
    w.finish(false, "ignored");  // idempotent
    CHECK(w.current_path() == path);
  }
  CHECK(open_object_count() == 0);
  CHECK_FALSE(fs::exists(path + ".partial"));
  REQUIRE(fs::exists(path));

  const std::string xmf = dir.file("run.xmf");
  REQUIRE(fs::exists(xmf));
  const std::string xml = read_text(xmf);
  CHECK(xml.find("run.h5:/snapshots/000000/x") != std::string::npos);
  CHECK(xml.find("run.h5:/snapshots/000001/rho") != std::string::npos);
  CHECK(xml.find(".partial") == std::string::npos);
  CHECK(xml.find("<Time Value=\"0.1\"/>") != std::string::npos);
  CHECK(xml.find("HyperSlab") != std::string::npos);  // snapshot 1 has fewer particles

  H5Id file{H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose};
  REQUIRE(file.id >= 0);
  const hid_t f = file.id;
  CHECK(complete_flag(f) == 1);
  CHECK(read_string_attribute(f, "/", "status") == "complete");
  CHECK(read_string_attribute(f, "/", "format") == "overtop-output");
  CHECK(read_string_attribute(f, "/", "case_text") == "[case]\nname = \"tiny\"  # ünïcode\n");
  CHECK(read_attribute<double>(f, "/", "c0", H5T_NATIVE_DOUBLE) == 25.0);
  CHECK(read_string_attribute(f, "/", "c0_unit") == "m/s");
  CHECK(read_attribute<long long>(f, "/", "particles", H5T_NATIVE_LLONG) == 42);

  CHECK(dataset_dims(f, "/series/time") == std::vector<hsize_t>{rows});
  CHECK(dataset_dims(f, "/series/gauges") == std::vector<hsize_t>{rows, 3});
  const auto time = read_dataset<double>(f, "/series/time", H5T_NATIVE_DOUBLE);
  const auto gauges = read_dataset<double>(f, "/series/gauges", H5T_NATIVE_DOUBLE);
  const auto dt = read_dataset<double>(f, "/series/dt", H5T_NATIVE_DOUBLE);
  for (int r = 0; r < rows; ++r) {
    const auto expected = test_row(r);
    CHECK(time[static_cast<std::size_t>(r)] == expected[0]);
    for (int j = 0; j < 3; ++j) {
      CHECK(gauges[static_cast<std::size_t>(3 * r + j)] ==
            expected[static_cast<std::size_t>(1 + j)]);
    }
    CHECK(dt[static_cast<std::size_t>(r)] == expected[4]);
  }
  CHECK(read_string_attribute(f, "/series/gauges", "unit") == "m");
  CHECK(read_string_attribute(f, "/series/gauges", "description") ==
        "free-surface elevation at the gauges");

  CHECK(read_attribute<double>(f, "/snapshots/000001", "time", H5T_NATIVE_DOUBLE) == 0.1);
  CHECK(read_string_attribute(f, "/snapshots/000001", "time_unit") == "s");
  const Particles b(3, 1);
  CHECK(read_dataset<double>(f, "/snapshots/000001/x", H5T_NATIVE_DOUBLE) == b.x);
  CHECK(read_dataset<float>(f, "/snapshots/000001/p", H5T_NATIVE_FLOAT) == b.p);
  CHECK(read_dataset<std::int8_t>(f, "/snapshots/000001/type", H5T_NATIVE_INT8) == b.type);
  CHECK(read_dataset<std::int32_t>(f, "/snapshots/000001/id", H5T_NATIVE_INT32) == b.id);
  CHECK(dataset_dims(f, "/snapshots/000000/u") == std::vector<hsize_t>{4});
  CHECK(read_string_attribute(f, "/snapshots/000000/rho", "unit") == "kg/m3");
  CHECK(read_dataset<std::int32_t>(f, "/xdmf/vertex_index", H5T_NATIVE_INT32) ==
        std::vector<std::int32_t>{0, 1, 2, 3});
  CHECK(read_dataset<double>(f, "/geometry/bed/x", H5T_NATIVE_DOUBLE) ==
        std::vector<double>{0.0, 2.0});
  CHECK(read_string_attribute(f, "/geometry/bed/x", "unit") == "m");
}

TEST_CASE("output: an unfinished writer (destructor) leaves complete = 0 under the final name") {
  TempDir dir;
  const std::string path = dir.file("cut.h5");
  {
    Hdf5Writer w(path, false);
    w.define_series(test_columns());
    w.append_series(test_row(0));
    const Particles a(2, 0);
    w.write_snapshot(a.view(0.0));
    w.append_series(test_row(1));  // written by the destructor's finish
  }
  CHECK(open_object_count() == 0);
  CHECK_FALSE(fs::exists(path + ".partial"));
  H5Id file{H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose};
  REQUIRE(file.id >= 0);
  CHECK(complete_flag(file.id) == 0);
  CHECK(read_string_attribute(file.id, "/", "status") == "not finished (destructor)");
  CHECK(dataset_dims(file.id, "/series/time") == std::vector<hsize_t>{2});
  CHECK(read_text(dir.file("cut.xmf")).find("cut.h5:/snapshots/000000/x") != std::string::npos);
}

TEST_CASE("output: interrupted run keeps complete = 0 and its status") {
  TempDir dir;
  const std::string path = dir.file("int.h5");
  Hdf5Writer w(path, false);
  w.define_series(test_columns());
  w.append_series(test_row(0));
  w.finish(false, "interrupted: SIGINT at t=0.25 s");
  CHECK(fs::exists(path));
  H5Id file{H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose};
  CHECK(complete_flag(file.id) == 0);
  CHECK(read_string_attribute(file.id, "/", "status") == "interrupted: SIGINT at t=0.25 s");
  CHECK_FALSE(fs::exists(dir.file("int.xmf")));  // no snapshots, no XDMF file
}

TEST_CASE("output: a killed run leaves a readable .partial file with every snapshot so far") {
  TempDir dir;
  const std::string path = dir.file("killed.h5");
  const pid_t child = ::fork();
  REQUIRE(child >= 0);
  if (child == 0) {
    // The "run": two snapshots, then more series rows and a SIGKILL before any flush.
    Hdf5Writer w(path, false);
    w.set_attribute("case_text", "x");
    w.define_series(test_columns());
    const Particles a(5, 0);
    for (int r = 0; r < 4; ++r) w.append_series(test_row(r));
    w.write_snapshot(a.view(0.0));
    for (int r = 4; r < 7; ++r) w.append_series(test_row(r));
    w.write_snapshot(a.view(0.1));
    for (int r = 7; r < 9; ++r) w.append_series(test_row(r));
    ::raise(SIGKILL);
    std::_Exit(3);
  }
  int status = 0;
  ::waitpid(child, &status, 0);
  REQUIRE(WIFSIGNALED(status));
  CHECK_FALSE(fs::exists(path));
  REQUIRE(fs::exists(path + ".partial"));
  H5Id file{H5Fopen((path + ".partial").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose};
  REQUIRE(file.id >= 0);
  CHECK(complete_flag(file.id) == 0);
  CHECK(read_string_attribute(file.id, "/", "status") == "running");
  CHECK(dataset_dims(file.id, "/series/gauges") == std::vector<hsize_t>{7, 3});
  CHECK(dataset_dims(file.id, "/snapshots/000001/x") == std::vector<hsize_t>{5});
  const std::string xml = read_text(dir.file("killed.xmf"));
  CHECK(xml.find("killed.h5.partial:/snapshots/000001/x") != std::string::npos);

  // A leftover .partial blocks a new run unless it may overwrite.
  CHECK_THROWS_AS(Hdf5Writer(path, false), OutputError);
  Hdf5Writer again(path, true);
  again.finish(true, "complete");
  CHECK_FALSE(fs::exists(path + ".partial"));
  CHECK_FALSE(fs::exists(dir.file("killed.xmf")));  // the old one went with --overwrite
}

TEST_CASE("output: an existing file without overwrite throws OutputError") {
  TempDir dir;
  const std::string path = dir.file("exists.h5");
  { Hdf5Writer(path, false).finish(true, "complete"); }
  try {
    Hdf5Writer w(path, false);
    FAIL("no exception");
  } catch (const OutputError& e) {
    CHECK(std::string(e.what()) == "output file exists: " + path + " (use --overwrite)");
  }
  Hdf5Writer w(path, true);
  CHECK_FALSE(fs::exists(path));  // removed by overwrite
  w.finish(true, "complete");
  CHECK(fs::exists(path));
  CHECK(open_object_count() == 0);
}

TEST_CASE("output: a missing or unwritable directory throws OutputError naming the path") {
  TempDir dir;
  const std::string path = dir.file("no/such/dir/run.h5");
  try {
    Hdf5Writer w(path, false);
    FAIL("no exception");
  } catch (const OutputError& e) {
    const std::string message = e.what();
    CHECK(message.find(path) != std::string::npos);
    CHECK(message.find("directory does not exist") != std::string::npos);
  }
  if (::geteuid() != 0) {  // root writes anywhere
    const fs::path locked = dir.path / "locked";
    fs::create_directory(locked);
    fs::permissions(locked, fs::perms::owner_read | fs::perms::owner_exec);
    CHECK_THROWS_WITH_AS(Hdf5Writer((locked / "run.h5").string(), false),
                         doctest::Contains("not writable"), OutputError);
    fs::permissions(locked, fs::perms::owner_all);
  }
  CHECK(open_object_count() == 0);
}

TEST_CASE("output: two writers on two files in one process") {
  TempDir dir;
  Hdf5Writer a(dir.file("a.h5"), false), b(dir.file("b.h5"), false);
  a.define_series({{"time", "s", "t", 1}});
  b.define_series({{"time", "s", "t", 1}, {"energy", "J/m", "e", 2}});
  for (int r = 0; r < 10; ++r) {
    a.append_series({1.0 * r});
    b.append_series({2.0 * r, 1.0, 2.0});
    if (r % 4 == 0) {
      const Particles pa(3, r), pb(6, r);
      a.write_snapshot(pa.view(r));
      b.write_snapshot(pb.view(r));
    }
  }
  b.finish(true, "complete");
  a.flush();
  a.finish(false, "failed: test");
  CHECK(open_object_count() == 0);
  H5Id fa{H5Fopen(dir.file("a.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose};
  H5Id fb{H5Fopen(dir.file("b.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose};
  CHECK(complete_flag(fa.id) == 0);
  CHECK(complete_flag(fb.id) == 1);
  CHECK(dataset_dims(fa.id, "/series/time") == std::vector<hsize_t>{10});
  CHECK(dataset_dims(fb.id, "/series/energy") == std::vector<hsize_t>{10, 2});
  CHECK(dataset_dims(fa.id, "/snapshots/000002/x") == std::vector<hsize_t>{3});
  CHECK(dataset_dims(fb.id, "/snapshots/000002/x") == std::vector<hsize_t>{6});
}

TEST_CASE("output: many series rows go through the buffer in one write per snapshot") {
  TempDir dir;
  const std::string path = dir.file("long.h5");
  const int rows = 20000;
  {
    Hdf5Writer w(path, false);
    w.define_series(test_columns());
    const Particles a(10, 0);
    for (int r = 0; r < rows; ++r) {
      w.append_series(test_row(r));
      if (r % 5000 == 4999) w.write_snapshot(a.view(0.1 * r));
    }
    w.finish(true, "complete");
  }
  H5Id file{H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose};
  const auto gauges = read_dataset<double>(file.id, "/series/gauges", H5T_NATIVE_DOUBLE);
  REQUIRE(gauges.size() == 3u * rows);
  CHECK(gauges[3u * 12345 + 2] == 3.0 + 12345);
}

TEST_CASE("output: misuse is reported with OutputError") {
  TempDir dir;
  Hdf5Writer w(dir.file("misuse.h5"), false);
  CHECK_THROWS_AS(w.append_series({1.0}), OutputError);  // before define_series
  CHECK_THROWS_AS(w.define_series({{"a/b", "s", "", 1}}), OutputError);
  CHECK_THROWS_AS(w.define_series({{"a", "s", "", 0}}), OutputError);
  CHECK_THROWS_AS(w.define_series({{"a", "s", "", 1}, {"a", "s", "", 1}}), OutputError);
  w.define_series(test_columns());
  CHECK_THROWS_AS(w.define_series(test_columns()), OutputError);
  CHECK_THROWS_WITH_AS(w.append_series({1.0, 2.0}),
                       "append_series: row has 2 values, the series need 5", OutputError);
  CHECK_THROWS_AS(w.set_attribute("complete", 1LL), OutputError);
  CHECK_THROWS_AS(w.write_array("/snapshots/000000/extra", {1.0}, "1"), OutputError);
  CHECK_THROWS_AS(w.write_array("relative/path", {1.0}, "1"), OutputError);
  CHECK_THROWS_AS(w.write_array("/series", {1.0}, "1"), OutputError);
  SnapshotView broken{};
  broken.n = 3;
  CHECK_THROWS_AS(w.write_snapshot(broken), OutputError);
  w.write_array("/geometry/wall", {1.0}, "m");
  CHECK_THROWS_AS(w.write_array("/geometry", {1.0}, "m"), OutputError);  // a group
  w.finish(true, "complete");
  CHECK_THROWS_AS(w.append_series(test_row(0)), OutputError);
  CHECK_THROWS_AS(w.set_attribute("x", "y"), OutputError);
  Hdf5Writer moved(std::move(w));
  CHECK(moved.path() == dir.file("misuse.h5"));
  CHECK_THROWS_AS(w.flush(), OutputError);  // NOLINT(bugprone-use-after-move): on purpose
  CHECK(open_object_count() == 0);
}

TEST_CASE("xdmf: file name and text") {
  CHECK(xdmf_path_for("out/run.h5") == "out/run.xmf");
  CHECK(xdmf_path_for("run.hdf5") == "run.xmf");
  CHECK(xdmf_path_for("run") == "run.xmf");
  CHECK(xdmf_path_for(".h5") == ".h5.xmf");

  const std::vector<XdmfSnapshot> snaps = {
      {"/snapshots/000000", 0.0, 4}, {"/snapshots/000001", 0.05, 0}, {"/snapshots/000002", 0.1, 3}};
  const std::string xml = render_xdmf("a&b.h5", snaps, 4);
  CHECK(xml.find("CollectionType=\"Temporal\"") != std::string::npos);
  CHECK(xml.find("a&amp;b.h5:/snapshots/000000/x") != std::string::npos);
  CHECK(xml.find("000001") == std::string::npos);  // empty snapshot left out
  CHECK(xml.find("<Time Value=\"0.1\"/>") != std::string::npos);
  CHECK(xml.find("TopologyType=\"Polyvertex\" NumberOfElements=\"3\"") != std::string::npos);
  CHECK(xml.find("<DataItem Dimensions=\"3 1\" Format=\"XML\">0 1 3</DataItem>") !=
        std::string::npos);
  CHECK(xml.find("GeometryType=\"X_Y\"") != std::string::npos);
  CHECK(xml.find("Name=\"velocity\" AttributeType=\"Vector\"") != std::string::npos);
  CHECK(xml.find("NumberType=\"Char\" Precision=\"1\"") != std::string::npos);  // type, int8
}

TEST_CASE("xdmf: XdmfFile appends in place and always equals render_xdmf") {
  TempDir dir;
  XdmfFile file(dir.file("run.xmf"));
  file.rewrite("run.h5.partial", 0);  // no snapshots: nothing written
  CHECK_FALSE(fs::exists(file.path()));
  std::vector<XdmfSnapshot> snaps;
  auto add = [&](XdmfSnapshot s, const std::string& h5, std::size_t length) {
    snaps.push_back(s);
    file.add(s, h5, length);
    CHECK(read_text(file.path()) == render_xdmf(h5, snaps, length));
  };
  add({"/snapshots/000000", 0.0, 4}, "run.h5.partial", 4);
  add({"/snapshots/000001", 0.05, 4}, "run.h5.partial", 4);  // in place
  add({"/snapshots/000002", 0.1, 0}, "run.h5.partial", 4);   // empty: nothing to append
  add({"/snapshots/000003", 0.15, 3}, "run.h5.partial", 4);
  add({"/snapshots/000004", 0.2, 6}, "run.h5.partial", 6);  // index grew: rewrite
  file.rewrite("run.h5", 6);
  CHECK(read_text(file.path()) == render_xdmf("run.h5", snaps, 6));
  CHECK_FALSE(fs::exists(file.path() + ".tmp"));
}
