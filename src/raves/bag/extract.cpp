#include "raves/bag/extract.hpp"

#include <nlohmann/json.hpp>
#include <tbb/task_arena.h>
#include <tbb/task_group.h>

#include <cstdio>
#include <fstream>
#include <map>

#include "raves/bag/bag_messages.hpp"
#include "raves/bag/cloud_pcd.hpp"
#include "raves/core/error.hpp"
#include "raves/io/camera_io.hpp"
#include "raves/io/image_io.hpp"

namespace raves {

namespace {

struct TopicOutput {
  const TopicInfo* topic = nullptr;
  MessageKind kind = MessageKind::Unsupported;
  std::filesystem::path directory;
  nlohmann::json messages = nlohmann::json::array();
  bool camera_written = false;
};

/// File writes beside the reading, on the other cores: encoding a PNG costs more than everything else
/// extraction does. Each write owns its data; at most a few per core are pending, which bounds the memory.
class BackgroundWrites {
 public:
  BackgroundWrites() : limit_(2 * tbb::this_task_arena::max_concurrency()) {}
  ~BackgroundWrites() {
    try {
      group_.wait();
    } catch (...) {  // only reached while another exception unwinds; finish() reports failures
    }
  }
  template <typename Write>
  void run(Write&& write) {
    if (pending_ >= limit_) finish();
    group_.run(std::forward<Write>(write));
    ++pending_;
  }
  /// Waits for every pending write; rethrows the first failure.
  void finish() {
    group_.wait();
    pending_ = 0;
  }

 private:
  tbb::task_group group_;
  int limit_, pending_ = 0;
};

std::map<std::string, TopicOutput> plan(const BagReader& bag, const ExtractOptions& options) {
  std::map<std::string, TopicOutput> outputs;
  auto add = [&](const TopicInfo& t) {
    outputs[t.name] = TopicOutput{&t, messageKind(t.type), options.out / topicDirectory(t.name)};
  };
  if (options.topics.empty()) {
    for (const TopicInfo& t : bag.topics())
      if (messageKind(t.type) != MessageKind::Unsupported) add(t);
    return outputs;
  }
  for (const std::string& name : options.topics) {
    const TopicInfo* t = bag.findTopic(name);
    if (!t) {
      std::string list;
      for (const TopicInfo& known : bag.topics()) list += (list.empty() ? "" : ", ") + known.name;
      throw InputError(bag.source(), "has no topic " + name + " (topics: " + (list.empty() ? "none" : list) + ")");
    }
    if (messageKind(t->type) == MessageKind::Unsupported)
      throw InputError(bag.source(), "topic " + name + " has message type " + t->type +
                                         ", which cannot be extracted (PointCloud2, Livox CustomMsg, Image, "
                                         "CompressedImage, CameraInfo)");
    add(*t);
  }
  return outputs;
}

std::string numbered(std::size_t index, std::int64_t stamp_ns, const char* extension) {
  char name[64];
  std::snprintf(name, sizeof name, "%06zu_%lld%s", index, static_cast<long long>(stamp_ns), extension);
  return name;
}

/// Writes one message's file and returns its manifest entry (null for a repeated camera_info).
nlohmann::json writeMessage(const BagReader& bag, const BagMessage& m, TopicOutput& out, BackgroundWrites& writes) {
  const std::size_t index = out.messages.size();
  nlohmann::json entry = {{"time_ns", m.time_ns}};
  switch (out.kind) {
    case MessageKind::Cloud: {
      const std::int64_t stamp_ns = headerStampNs(bag, m);
      entry["file"] = numbered(index, stamp_ns, ".pcd");
      entry["stamp_ns"] = stamp_ns;
      CloudPcd pcd = cloudPcd(bag, m);
      entry["points"] = pcd.points;
      writes.run([path = out.directory / entry["file"].get<std::string>(), pcd = std::move(pcd)] { pcd.write(path); });
      break;
    }
    case MessageKind::Image: {
      DecodedImage image = decodeImage(bag, m);
      entry["file"] = numbered(index, image.stamp_ns, ".png");
      entry["stamp_ns"] = image.stamp_ns;
      writes.run([path = out.directory / entry["file"].get<std::string>(), image = std::move(image.image)] {
        writeImage(path, image);
      });
      break;
    }
    case MessageKind::CameraInfo: {
      if (out.camera_written) return nullptr;  // intrinsics repeat; the first message stands for them
      const DecodedCamera camera = decodeCamera(bag, m);
      entry["file"] = "camera.yaml";
      entry["stamp_ns"] = camera.stamp_ns;
      writeCameraInfoYaml(out.directory / "camera.yaml", *camera.camera);
      out.camera_written = true;
      break;
    }
    case MessageKind::Unsupported: return nullptr;
  }
  return entry;
}

}  // namespace

std::string topicDirectory(const std::string& topic) {
  std::string dir;
  for (char c : topic) {
    if (c == '/') {
      if (!dir.empty()) dir += '_';
    } else {
      dir += std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '.' ? c : '_';
    }
  }
  return dir.empty() ? "topic" : dir;
}

ExtractSummary extractBag(BagReader& bag, const ExtractOptions& options) {
  MessageFilter filter = windowFilter(bag, options.window);
  std::map<std::string, TopicOutput> outputs = plan(bag, options);
  for (auto& [name, out] : outputs) {
    filter.topics.insert(name);
    std::error_code ec;
    std::filesystem::create_directories(out.directory, ec);
    if (ec) throw InputError(out.directory.string(), "cannot create the directory: " + ec.message());
  }
  ExtractSummary summary;
  BackgroundWrites writes;
  if (!outputs.empty())
    bag.read(filter, [&](const BagMessage& m) {
      TopicOutput& out = outputs.at(m.topic->name);
      nlohmann::json entry = writeMessage(bag, m, out, writes);
      if (!entry.is_null()) {
        out.messages.push_back(std::move(entry));
        ++summary.messages;
        summary.message_bytes += m.data.size();
      }
      return true;
    });
  writes.finish();

  nlohmann::json manifest = {{"bag", bag.source()}, {"format", bag.format()},
                             {"window", {{"start_s", options.window.start_s},
                                         {"duration_s", options.window.duration_s ? nlohmann::json(*options.window.duration_s) : nlohmann::json()},
                                         {"start_ns", filter.start_ns}, {"end_ns", std::min(filter.end_ns, bag.endNs())}}}};
  nlohmann::json topics = nlohmann::json::array(), skipped = nlohmann::json::array();
  for (const TopicInfo& t : bag.topics()) {
    const auto it = outputs.find(t.name);
    if (it == outputs.end()) {
      skipped.push_back({{"topic", t.name}, {"type", t.type}, {"count", t.count}});
      continue;
    }
    topics.push_back({{"topic", t.name}, {"type", t.type}, {"kind", kindName(it->second.kind)},
                      {"directory", topicDirectory(t.name)}, {"count_in_bag", t.count},
                      {"written", it->second.messages.size()}, {"messages", std::move(it->second.messages)}});
  }
  manifest["topics"] = std::move(topics);
  manifest["not_extracted"] = std::move(skipped);
  const std::filesystem::path manifest_path = options.out / "manifest.json";
  std::ofstream file(manifest_path);
  file << manifest.dump(2) << "\n";
  if (!file) throw InputError(manifest_path.string(), "cannot write the manifest");
  return summary;
}

}  // namespace raves
