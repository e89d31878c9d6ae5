#include "raves/bag/bag_reader.hpp"

#include <algorithm>

#include "raves/core/error.hpp"

namespace raves {

const TopicInfo* BagReader::findTopic(const std::string& name) const {
  const auto it = std::lower_bound(topics_.begin(), topics_.end(), name,
                                   [](const TopicInfo& t, const std::string& n) { return t.name < n; });
  return it != topics_.end() && it->name == name ? &*it : nullptr;
}

std::int64_t BagReader::startNs() const {
  std::int64_t first = INT64_MAX;
  for (const auto& t : topics_)
    if (t.count > 0) first = std::min(first, t.first_ns);
  return first == INT64_MAX ? 0 : first;
}

std::int64_t BagReader::endNs() const {
  std::int64_t last = INT64_MIN;
  for (const auto& t : topics_)
    if (t.count > 0) last = std::max(last, t.last_ns);
  return last == INT64_MIN ? 0 : last;
}

TopicInfo& BagReader::topicEntry(const std::string& name, const std::string& type, WireFormat wire) {
  for (auto& t : topics_)
    if (t.name == name) {
      if (t.type != type) throw InputError(source_, "topic " + name + " is recorded as both " + t.type + " and " + type);
      return t;
    }
  topics_.push_back({name, type, wire, 0, 0, 0});
  return topics_.back();
}

void BagReader::count(TopicInfo& topic, std::int64_t time_ns) {
  topic.first_ns = topic.count == 0 ? time_ns : std::min(topic.first_ns, time_ns);
  topic.last_ns = topic.count == 0 ? time_ns : std::max(topic.last_ns, time_ns);
  ++topic.count;
}

void BagReader::finishTopics() {
  std::sort(topics_.begin(), topics_.end(), [](const TopicInfo& a, const TopicInfo& b) { return a.name < b.name; });
}

}  // namespace raves
