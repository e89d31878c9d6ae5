#include "raves/bag/calibration_input.hpp"

#include <cstdlib>

#include "raves/bag/bag_messages.hpp"
#include "raves/core/error.hpp"

namespace raves {

namespace {

std::string chooseOne(const BagReader& bag, const std::string& given, MessageKind kind, const char* option) {
  if (!given.empty()) {
    const TopicInfo* topic = bag.findTopic(given);
    if (!topic) throw InputError(bag.source(), "has no topic " + given + " (" + option + ")");
    if (messageKind(topic->type) != kind)
      throw InputError(bag.source(), "topic " + given + " has type " + topic->type + ", not a " + kindName(kind) + " type");
    return given;
  }
  std::vector<std::string> candidates;
  for (const TopicInfo& t : bag.topics())
    if (messageKind(t.type) == kind && t.count > 0) candidates.push_back(t.name);
  if (candidates.size() == 1) return candidates.front();
  if (candidates.empty()) throw InputError(bag.source(), std::string("has no ") + kindName(kind) + " topic");
  std::string list;
  for (const auto& c : candidates) list += (list.empty() ? "" : ", ") + c;
  throw InputError(bag.source(), std::string("has several ") + kindName(kind) + " topics (" + list + "); choose one with " + option);
}

}  // namespace

BagTopics chooseTopics(const BagReader& bag, const BagTopics& given, bool with_camera_info) {
  BagTopics chosen;
  chosen.lidar = chooseOne(bag, given.lidar, MessageKind::Cloud, "--lidar-topic");
  chosen.image = chooseOne(bag, given.image, MessageKind::Image, "--image-topic");
  if (with_camera_info) chosen.camera_info = chooseOne(bag, given.camera_info, MessageKind::CameraInfo, "--camera-info-topic");
  return chosen;
}

BagCalibrationInput loadCalibrationInput(BagReader& bag, const BagTopics& given, const BagWindow& window,
                                         bool with_camera_info) {
  BagCalibrationInput input;
  input.topics = chooseTopics(bag, given, with_camera_info);

  MessageFilter clouds = windowFilter(bag, window);
  clouds.topics = {input.topics.lidar};
  std::vector<std::int64_t>& stamps = input.sweep_stamps_ns;
  bag.read(clouds, [&](const BagMessage& m) {
    DecodedCloud decoded = decodeCloud(bag, m);
    input.sweeps.push_back(std::move(decoded.cloud));
    stamps.push_back(decoded.stamp_ns);
    return window.duration_s.has_value();  // without a duration, the first cloud alone
  });
  if (stamps.empty())
    throw InputError(bag.source(), "topic " + input.topics.lidar + " has no message in the chosen time window");
  input.lidar_stamp_ns = stamps[stamps.size() / 2];

  // The nearest image by header stamp over the whole recording; only the best candidate's bytes are kept.
  MessageFilter images;
  images.topics = {input.topics.image};
  std::string best_bytes;
  std::optional<BagMessage> best;
  bag.read(images, [&](const BagMessage& m) {
    const std::int64_t stamp = headerStampNs(bag, m);
    if (!best || std::llabs(stamp - input.lidar_stamp_ns) < std::llabs(input.image_stamp_ns - input.lidar_stamp_ns)) {
      best_bytes.assign(m.data);
      best = BagMessage{m.topic, m.time_ns, {}};
      input.image_stamp_ns = stamp;
    }
    return true;
  });
  if (!best) throw InputError(bag.source(), "topic " + input.topics.image + " has no message");
  best->data = best_bytes;
  input.image = decodeImage(bag, *best).image;
  for (std::size_t k = 0; k < stamps.size(); ++k)
    if (std::llabs(stamps[k] - input.image_stamp_ns) < std::llabs(stamps[input.image_sweep] - input.image_stamp_ns))
      input.image_sweep = k;
  input.lidar_stamp_ns = stamps[input.image_sweep];

  if (with_camera_info) {
    MessageFilter info;
    info.topics = {input.topics.camera_info};
    bag.read(info, [&](const BagMessage& m) {
      input.camera = decodeCamera(bag, m).camera;
      return false;
    });
    if (!input.camera) throw InputError(bag.source(), "topic " + input.topics.camera_info + " has no message");
  }
  return input;
}

}  // namespace raves
