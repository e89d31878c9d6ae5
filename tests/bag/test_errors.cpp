// Bad recordings: truncated, corrupt, unknown types, absent topics; each an InputError naming the file, and a
// seeded fuzz run over the ROS 1 and MCAP readers that must end in InputError or success, never a crash.
#include <gtest/gtest.h>

#include <random>

#include "raves/bag/bag_messages.hpp"
#include "raves/bag/bag_reader.hpp"
#include "raves/bag/extract.hpp"
#include "raves/core/error.hpp"
#include "sample_recording.hpp"

using namespace raves;
using test::Format;

namespace {

std::string fileBytes(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}
void writeBytes(const std::filesystem::path& p, const std::string& bytes) { std::ofstream(p, std::ios::binary) << bytes; }

/// Opens the recording and decodes every supported message; InputError passes through.
void readEverything(const std::filesystem::path& path) {
  const auto bag = openBag(path);
  bag->read({}, [&](const BagMessage& m) {
    switch (messageKind(m.topic->type)) {
      case MessageKind::Cloud: decodeCloud(*bag, m); break;
      case MessageKind::Image: decodeImage(*bag, m); break;
      case MessageKind::CameraInfo: decodeCamera(*bag, m); break;
      case MessageKind::Unsupported: break;
    }
    return true;
  });
}

/// The InputError's message, or a failure when `f` does not throw one.
template <typename F>
std::string inputError(F f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError";
  return {};
}

class Truncated : public ::testing::TestWithParam<Format> {};

TEST_P(Truncated, AtEveryTenthOfTheFileIsAnInputErrorNamingIt) {
  const auto dir = test::scratchDir();
  const auto whole = test::writeSample(GetParam(), dir);
  const std::string bytes = fileBytes(whole);
  auto cut = dir / "cut";
  cut += whole.extension();
  for (int tenth = 0; tenth < 10; ++tenth) {
    writeBytes(cut, bytes.substr(0, bytes.size() * tenth / 10));
    const std::string what = inputError([&] { readEverything(cut); });
    EXPECT_EQ(what.rfind(cut.string() + ": ", 0), 0u) << what;
  }
}

INSTANTIATE_TEST_SUITE_P(Bags, Truncated, ::testing::Values(Format::Ros1None, Format::Ros1Lz4, Format::McapZstd, Format::McapNoSummary),
                         [](const auto& info) { return std::string(test::formatName(info.param)); });

TEST(BagErrors, CorruptAndForeignFiles) {
  const auto dir = test::scratchDir();
  writeBytes(dir / "a.bag", "#ROSBAG V1.2\nold");
  EXPECT_TRUE(test::contains(inputError([&] { openBag(dir / "a.bag"); }), "only ROS 1 bag format 2.0"));
  writeBytes(dir / "b.mcap", "not a recording at all");
  EXPECT_TRUE(test::contains(inputError([&] { openBag(dir / "b.mcap"); }), (dir / "b.mcap").string() + ": not a recording"));
  EXPECT_TRUE(test::contains(inputError([&] { openBag(dir / "missing.bag"); }), "no such file"));
  std::filesystem::create_directories(dir / "empty_dir");
  EXPECT_TRUE(test::contains(inputError([&] { openBag(dir / "empty_dir"); }), "without metadata.yaml"));

  // A corrupt lz4 chunk: the frame's bytes are overwritten after the index was read.
  const auto lz4 = test::writeSample(Format::Ros1Lz4, dir);
  std::string bytes = fileBytes(lz4);
  const auto chunk = bytes.find("compression=lz4");
  ASSERT_NE(chunk, std::string::npos);
  for (std::size_t i = chunk + 40; i < chunk + 60; ++i) bytes[i] = char(0xA5);
  writeBytes(lz4, bytes);
  const std::string corrupt = inputError([&] { readEverything(lz4); });
  EXPECT_EQ(corrupt.rfind(lz4.string() + ": ", 0), 0u) << corrupt;

  // A ROS 2 database without the bag tables.
  std::filesystem::create_directories(dir / "r2");
  writeBytes(dir / "r2" / "metadata.yaml",
             "rosbag2_bagfile_information:\n  storage_identifier: sqlite3\n  relative_file_paths: [x.db3]\n");
  writeBytes(dir / "r2" / "x.db3", "SQLite format 3");
  EXPECT_TRUE(test::contains(inputError([&] { openBag(dir / "r2"); }), (dir / "r2" / "x.db3").string()));
}

TEST(BagErrors, UnknownTypesAndAbsentTopics) {
  const auto dir = test::scratchDir();
  const auto path = test::writeSample(Format::McapLz4, dir);
  auto bag = openBag(path);
  ExtractOptions options;
  options.out = dir / "out";
  options.topics = {"/nope"};
  const std::string absent = inputError([&] { extractBag(*bag, options); });
  EXPECT_TRUE(test::contains(absent, path.string() + ": has no topic /nope (topics: /camera/camera_info")) << absent;
  options.topics = {"/rosout"};
  const std::string unknown = inputError([&] { extractBag(*bag, options); });
  EXPECT_TRUE(test::contains(unknown, "topic /rosout has message type rosgraph_msgs/msg/Log, which cannot be extracted")) << unknown;
  EXPECT_FALSE(std::filesystem::exists(dir / "out" / "manifest.json"));
}

/// Random byte changes, insertions and cuts of a small valid recording.
std::string mutate(std::string bytes, std::mt19937& rng) {
  const int edits = 1 + int(rng() % 4);
  for (int e = 0; e < edits && !bytes.empty(); ++e) {
    const std::size_t at = rng() % bytes.size();
    switch (rng() % 4) {
      case 0: bytes[at] = char(rng()); break;
      case 1: bytes[at] ^= char(1u << (rng() % 8)); break;
      case 2: bytes.insert(at, std::string(1 + rng() % 8, char(rng()))); break;
      case 3: bytes.resize(at); break;
    }
  }
  return bytes;
}

TEST(BagFuzz, MutatedRos1AndMcapNeverCrash) {
  const auto dir = test::scratchDir();
  std::mt19937 rng(20261215);
  int rejected = 0, accepted = 0;
  for (const Format format : {Format::Ros1None, Format::Ros1Lz4, Format::Ros1Bz2, Format::McapZstd, Format::McapLz4, Format::McapNoSummary}) {
    const auto original = test::writeSample(format, dir);
    const std::string bytes = fileBytes(original);
    auto mutated = dir / "mutated";
    mutated += original.extension();
    for (int i = 0; i < 60; ++i) {
      writeBytes(mutated, mutate(bytes, rng));
      try {
        readEverything(mutated);
        ++accepted;
      } catch (const InputError&) {
        ++rejected;
      }
    }
  }
  EXPECT_GT(rejected, 100);  // most mutations are caught...
  EXPECT_GT(accepted, 0);    // ...but not all of them touch anything that matters
}

}  // namespace
