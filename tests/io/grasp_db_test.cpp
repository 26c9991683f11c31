// The HDF5 database: lossless round trip, byte-identical rewrites, and clear errors for damaged files.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "pinch/core/error.h"
#include "pinch/core/atomic_file.h"
#include "pinch/io/grasp_db.h"
#include "pinch/io/json_files.h"
#include "pinch/io/sha256.h"
#include "support/test_paths.h"

using namespace pinch;

namespace {
core::GraspSet small_set() {
  core::GraspSet s;
  s.part_file = "p.stl";
  s.part_sha256 = "abc";
  s.part_units = "mm";
  s.skeleton_json = "{}";
  s.gripper_json = "{}";
  s.params_json = "{}";
  s.max_radius = 12.0;
  s.centre_of_mass = {1, 2, 3};
  s.grid.delta_d = 3;
  s.grid.delta_theta = s.grid.delta_phi = 1.0;
  s.grid.average_radius = 3;
  s.grid.n_theta = 2;
  s.grid.n_phi = 2;
  s.grid.n_d = {2};
  s.grid.first = {0};
  s.grid.total = 8;
  for (std::size_t i = 0; i < 8; ++i) {
    core::GraspSample g;
    g.index = s.grid.index(i);
    g.d = g.index.i_d * 3.0;
    g.pose = Eigen::Isometry3d(Eigen::AngleAxisd(0.1 * i, Eigen::Vector3d::UnitZ()));
    g.pose.translation() = Eigen::Vector3d(i, 0, 0);
    g.status = i % 2 ? core::GraspStatus::kCollision : core::GraspStatus::kContacts;
    if (g.status == core::GraspStatus::kContacts) {
      g.contact_begin = static_cast<std::uint32_t>(s.contacts.size());
      g.contact_count = 2;
      s.contacts.push_back({{double(i), 1, 0}, {1, 0, 0}, 1});
      s.contacts.push_back({{double(i), -1, 0}, {-1, 0, 0}, 2});
    }
    s.samples.push_back(g);
  }
  return s;
}
}  // namespace

TEST(GraspDb, RoundTripIsLossless) {
  const std::string path = test::temp_dir() + "/db.h5";
  const core::GraspSet a = small_set();
  io::write_grasp_db(path, a);
  const core::GraspSet b = io::read_grasp_db(path);
  ASSERT_EQ(b.samples.size(), a.samples.size());
  ASSERT_EQ(b.contacts.size(), a.contacts.size());
  for (std::size_t i = 0; i < a.samples.size(); ++i) {
    EXPECT_EQ(b.samples[i].index, a.samples[i].index);
    EXPECT_EQ(b.samples[i].status, a.samples[i].status);
    EXPECT_TRUE(b.samples[i].pose.matrix() == a.samples[i].pose.matrix());
  }
  EXPECT_TRUE(b.contacts[3].point == a.contacts[3].point);
  EXPECT_EQ(b.part_sha256, "abc");
  EXPECT_FALSE(b.scores.present());
}

TEST(GraspDb, ScoresRoundTrip) {
  const std::string path = test::temp_dir() + "/db.h5";
  core::GraspSet a = small_set();
  const std::size_t n = a.samples.size();
  a.scores.q.assign(n, 0.0);
  a.scores.r.assign(n, 0.0);
  a.scores.Q.assign(n, 0.0);
  a.scores.reason.assign(n, 1);
  a.scores.flags.assign(n, 0);
  a.scores.q[2] = 0.25;
  a.scores.r[2] = 40.0;
  a.scores.Q[2] = 1.0;
  a.scores.flags[2] = core::GraspScores::kStable | core::GraspScores::kRobust;
  a.scores.reason[2] = 0;
  a.scores.mu = 0.4;
  a.scores.rho = {3, 5, 3};
  io::write_grasp_db(path, a);
  const core::GraspSet b = io::read_grasp_db(path);
  ASSERT_TRUE(b.scores.present());
  EXPECT_EQ(b.scores.q, a.scores.q);
  EXPECT_EQ(b.scores.flags, a.scores.flags);
  EXPECT_DOUBLE_EQ(b.scores.mu, 0.4);
  EXPECT_EQ(b.scores.rho[1], 5);
  EXPECT_EQ(b.grid.total, 8u);
}

TEST(GraspDb, RewriteIsByteIdentical) {
  const std::string dir = test::temp_dir();
  io::write_grasp_db(dir + "/a.h5", small_set());
  io::write_grasp_db(dir + "/b.h5", small_set());
  EXPECT_EQ(core::read_file(dir + "/a.h5"), core::read_file(dir + "/b.h5"));
}

TEST(GraspDb, DamagedFilesAreRefused) {
  const std::string dir = test::temp_dir();
  io::write_grasp_db(dir + "/good.h5", small_set());
  const std::string bytes = core::read_file(dir + "/good.h5");
  std::ofstream(dir + "/truncated.h5", std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  std::ofstream(dir + "/garbage.h5", std::ios::binary) << "not hdf5 at all";
  std::ofstream(dir + "/empty.h5", std::ios::binary);
  for (const std::string name : {"truncated.h5", "garbage.h5", "empty.h5", "missing.h5"}) {
    SCOPED_TRACE(name);
    try {
      io::read_grasp_db(dir + "/" + name);
      ADD_FAILURE() << "accepted";
    } catch (const core::InputError& e) {
      EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
    }
  }
}

TEST(GraspDb, FailedWriteLeavesThePreviousFile) {
  const std::string dir = test::temp_dir();
  io::write_grasp_db(dir + "/db.h5", small_set());
  const std::string before = core::read_file(dir + "/db.h5");
  core::GraspSet bad = small_set();
  EXPECT_THROW(io::write_grasp_db(dir + "/no-such-folder/db.h5", bad), core::InputError);
  EXPECT_EQ(core::read_file(dir + "/db.h5"), before);
  for (const auto& e : std::filesystem::directory_iterator(dir)) EXPECT_EQ(e.path().filename(), "db.h5") << "no temporaries left";
}

TEST(GraspDb, ASetThatRecordsNoInputsIsRefusedAndRecordInputsResolvesTheGrid) {
  const std::string dir = test::temp_dir();
  core::GraspSet bare = small_set();
  bare.gripper_json.clear(), bare.params_json.clear(), bare.skeleton_json.clear();
  EXPECT_THROW(io::write_grasp_db(dir + "/bare.h5", bare), std::logic_error);
  EXPECT_FALSE(std::filesystem::exists(dir + "/bare.h5"));
  // recorded: the parameters as the grid used them, whatever the caller's said
  bare.pad_radius = 4.5;
  core::Params asked;  // R, Δθ and Δφ derived (NaN), the pad radius too
  core::Skeleton skeleton;
  skeleton.nodes = {{0, 0, 0}, {6, 0, 0}};
  skeleton.segments = {{0, 1}};
  io::record_inputs(bare, "in", skeleton, core::GripperSpec{}, asked);
  EXPECT_EQ(bare.part_units, "in");
  const core::Params used = io::parse_params(bare.params_json, "params");
  EXPECT_EQ(used.average_radius, 3.0);
  EXPECT_EQ(used.delta_theta, 1.0);
  EXPECT_EQ(used.delta_phi, 1.0);
  EXPECT_EQ(used.pad_radius, 4.5);
  EXPECT_EQ(io::parse_skeleton(bare.skeleton_json, "skeleton").nodes.size(), 2u);
  io::write_grasp_db(dir + "/recorded.h5", bare);
  EXPECT_EQ(io::read_grasp_db(dir + "/recorded.h5").params_json, bare.params_json);
}

// The streamed hash (databases are hashed from their user block on, without being held in memory) against the
// whole-string hash of the same bytes, across the 1 MB pieces it reads in, and against the FIPS 180-2 "abc" value
TEST(Sha256, StreamedFromAnOffsetEqualsTheHashOfTheTail) {
  EXPECT_EQ(io::sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  std::string bytes(3 * (1 << 20) + 12345, '\0');
  std::uint32_t x = 12345;
  for (char& c : bytes) c = static_cast<char>((x = x * 1664525u + 1013904223u) >> 24);
  const std::string path = test::temp_dir() + "/bytes.bin";
  std::ofstream(path, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  for (std::size_t from : {std::size_t{0}, std::size_t{1}, std::size_t{512}, std::size_t{1} << 20, bytes.size() - 1, bytes.size()})
    EXPECT_EQ(io::sha256_file(path, from), io::sha256_hex(bytes.substr(from))) << "from " << from;
  EXPECT_EQ(core::read_file(path), bytes);
  EXPECT_THROW(io::sha256_file(path + ".missing"), core::InputError);
}
